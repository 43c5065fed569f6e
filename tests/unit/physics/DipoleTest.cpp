#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dermis/base/Error.h"
#include "dermis/physics/Dipole.h"

using namespace dermis::physics;

namespace {
// Midpoint rule for ∫ 2πr f(r) dr on [0, rMax].
template <typename F>
double radialIntegral(F f, double rMax, double dr) {
    double sum = 0.0;
    for (double r = 0.5 * dr; r < rMax; r += dr) sum += 2.0 * std::numbers::pi * r * f(r) * dr;
    return sum;
}
}  // namespace

TEST(Dipole, BoundaryMismatchMatchesSpec) {
    // technique §2.2: A ≈ 3.25 for η = 1.4 and ≈ 2.60 for η = 1.3.
    EXPECT_NEAR(boundaryMismatch(1.4), 3.25, 0.005);
    EXPECT_NEAR(boundaryMismatch(1.3), 2.60, 0.005);
    // Index-matched: F_dr ≈ 0 from either side, A ≈ 1.
    EXPECT_NEAR(diffuseFresnelReflectance(1.0), 0.0, 0.002);
    EXPECT_NEAR(diffuseFresnelReflectance(0.999999), 0.0, 0.002);
    EXPECT_NEAR(boundaryMismatch(1.0), 1.0, 0.005);
}

TEST(Dipole, MatchesIndependentValues) {
    // Computed with an independent Python implementation of technique §2.2 (plain floats,
    // F_dr constants 1.440/0.710/0.668/0.0636): marble green (η 1.5, σa 0.0041,
    // σs′ 2.62) and skin1 red (η 1.3, σa 0.032, σs′ 0.74).
    const Dipole marble(0.0041, 2.62, 1.5);
    const Dipole skin(0.032, 0.74, 1.3);
    const struct {
        double r, marble, skin;
    } expected[] = {
        {0.0, 0.5587888671333686, 0.0444310597404005},
        {0.1, 0.5067872047466274, 0.04403510759555527},
        {0.5, 0.13321222502262764, 0.03604819057848044},
        {1.0, 0.03433002694713737, 0.022019030510090028},
        {2.0, 0.008983614406564625, 0.007261361496970057},
        {5.0, 0.0010084474265994099, 0.000801834793249332},
        {10.0, 9.251443213061096e-05, 7.425800952037667e-05},
    };
    for (const auto& e : expected) {
        EXPECT_NEAR(marble.reflectance(e.r), e.marble, 1e-12 * e.marble) << "r = " << e.r;
        EXPECT_NEAR(skin.reflectance(e.r), e.skin, 1e-12 * e.skin) << "r = " << e.r;
    }
}

TEST(Dipole, TotalReflectanceIsTheIntegralOfTheProfile) {
    const Dipole marble(0.0041, 2.62, 1.5);
    // technique §2.6: the marble green dipole's R_d is 0.791.
    EXPECT_NEAR(marble.totalReflectance(), 0.791, 0.0005);
    // Jensen 2001's closed form in α′ and A.
    const double alpha = marble.albedo(), a = boundaryMismatch(1.5);
    const double s = std::sqrt(3.0 * (1.0 - alpha));
    EXPECT_NEAR(marble.totalReflectance(),
                0.5 * alpha * (1.0 + std::exp(-4.0 / 3.0 * a * s)) * std::exp(-s), 1e-12);
    // Numerically (the tail beyond 400 mm is < 1e-12 for skin1's σtr ≈ 0.27 mm⁻¹).
    const Dipole skin(0.032, 0.74, 1.3);
    EXPECT_NEAR(radialIntegral([&](double r) { return skin.reflectance(r); }, 200.0, 0.002),
                skin.totalReflectance(), 2e-6);
    EXPECT_NEAR(skin.reflectanceSpectrum(0.0), skin.totalReflectance(), 1e-14);
}

TEST(Dipole, RejectsBadParameters) {
    EXPECT_THROW(Dipole(-0.1, 1.0, 1.3), dermis::Error);
    EXPECT_THROW(Dipole(0.0, 1.0, 1.3), dermis::Error);
    EXPECT_THROW(Dipole(0.1, 0.0, 1.3), dermis::Error);
    EXPECT_THROW(Dipole(0.1, 1.0, 1.0), dermis::Error);
    EXPECT_THROW(Dipole(0.1, 1.0, 0.9), dermis::Error);
    EXPECT_THROW(Dipole(std::nan(""), 1.0, 1.3), dermis::Error);
    EXPECT_THROW(Dipole(0.1, INFINITY, 1.3), dermis::Error);
    try {
        Dipole(0.1, 1.0, 1.0, "skin");
        FAIL();
    } catch (const dermis::Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("skin"), std::string::npos) << m;
        EXPECT_NE(m.find("eta"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
    ScatteringMedium bad{{0.1, -1.0, 0.1}, {1.0, 1.0, 1.0}, 1.3};
    try {
        bad.validate("m");
        FAIL();
    } catch (const dermis::Error& e) {
        EXPECT_NE(std::string(e.what()).find("sigma_a[green]"), std::string::npos) << e.what();
    }
}
