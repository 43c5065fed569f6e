#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "dermis/base/Error.h"
#include "dermis/physics/Dipole.h"
#include "dermis/physics/Layered.h"
#include "dermis/physics/MaterialPresets.h"

using namespace dermis::physics;

namespace {
ScatteringMedium grey(double sigmaA, double sigmaSPrime, double eta) {
    return {glm::dvec3(sigmaA), glm::dvec3(sigmaSPrime), eta};
}
// Simpson's rule for ∫ 2πr R_c(r) dr of a layered profile on [0, rMax].
glm::dvec3 radialIntegral(const LayeredProfile& p, double rMax, int intervals) {
    std::vector<double> radii;
    for (int i = 0; i <= intervals; ++i) radii.push_back(rMax * i / intervals);
    const auto values = p.reflectance(radii);
    glm::dvec3 sum{0.0};
    const double h = rMax / intervals;
    for (int i = 0; i <= intervals; ++i) {
        const double w = (i == 0 || i == intervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * h / 3.0 * 2.0 * std::numbers::pi * radii[i] * values[i];
    }
    return sum;
}
}  // namespace

TEST(Bessel, J0MatchesTheStandardLibrary) {
    for (double x = 0.0; x < 400.0; x += x < 20.0 ? 0.0137 : 0.731)
        EXPECT_NEAR(besselJ0(x), std::cyl_bessel_j(0.0, x), 1e-10) << "x = " << x;
}

TEST(Hankel, DipoleSpectrumIsItsTransform) {
    // The closed-form R̂(k) (Sommerfeld's identity, Dipole.h) against a numerical forward
    // transform of R(r).
    const Dipole d(0.032, 0.74, 1.3);
    for (double k : {0.0, 0.3, 1.0, 3.0, 10.0}) {
        const double numeric =
            hankelTransform([&](double r) { return d.reflectance(r); }, k, 300.0, 0.01);
        EXPECT_NEAR(numeric, d.reflectanceSpectrum(k), 1e-7) << "k = " << k;
    }
}

TEST(Hankel, InverseOfTheDipoleSpectrumIsTheDipole) {
    const Dipole d(0.0041, 2.62, 1.5);  // marble green: z_r = 0.38 mm, R̂ ~ e^(−0.38 k)
    const std::vector<double> radii = {0.0, 0.02, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0};
    const auto values = inverseHankelTransform([&](double k) { return d.reflectanceSpectrum(k); },
                                               radii, 120.0, 1e-3);
    for (size_t i = 0; i < radii.size(); ++i)
        EXPECT_NEAR(values[i], d.reflectance(radii[i]), 1e-6 * d.reflectance(radii[i]) + 1e-12)
            << "r = " << radii[i];
}

TEST(Hankel, InverseOfAGaussianSpectrum) {
    // G(v, r) has spectrum e^(−v k²/2) in this convention (unit integral at k = 0).
    const double v = 0.3;
    const std::vector<double> radii = {0.0, 0.2, 0.7, 1.5, 3.0};
    const auto values = inverseHankelTransform([&](double k) { return std::exp(-0.5 * v * k * k); },
                                               radii, 20.0, 1e-2);
    for (size_t i = 0; i < radii.size(); ++i) {
        const double g = std::exp(-radii[i] * radii[i] / (2 * v)) / (2 * std::numbers::pi * v);
        EXPECT_NEAR(values[i], g, 1e-9) << "r = " << radii[i];
    }
}

TEST(Layered, OneLayerIsItsMultipole) {
    const ScatteringMedium m = grey(0.05, 1.5, 1.4);
    const LayeredProfile semi({Layer{m, kSemiInfinite}});
    const DipoleRgb dipole(m);
    const LayeredProfile slab({Layer{m, 2.0}});
    const MultipoleRgb multipole(m, 2.0, 1.4);
    for (double r : {0.0, 0.4, 3.0}) {
        EXPECT_DOUBLE_EQ(semi.reflectance(r).x, dipole.reflectance(r).x);
        EXPECT_DOUBLE_EQ(slab.reflectance(r).y, multipole.reflectance(r).y);
    }
    EXPECT_DOUBLE_EQ(slab.totalTransmittance().z, multipole.totalTransmittance().z);
}

TEST(Layered, DarkBaseGivesBackTheTopLayer) {
    // A second layer that reflects (almost) nothing: σa = 10⁴ mm⁻¹, α′ ≈ 1e-4.
    const Layer top{grey(0.05, 1.5, 1.4), 1.5};
    const Layer black{grey(1e4, 1.0, 1.4), kSemiInfinite};
    const LayeredProfile stack({top, black});
    const MultipoleRgb alone(top.medium, 1.5, 1.0);  // index-matched to the black base
    EXPECT_LT(stack.reflectanceSpectrum(0.0).x - alone.totalReflectance().x, 1e-4);
    EXPECT_GE(stack.reflectanceSpectrum(0.0).x, alone.totalReflectance().x);
    const std::vector<double> radii = {0.0, 0.3, 1.0, 3.0};
    const auto values = stack.reflectance(radii);
    for (size_t i = 0; i < radii.size(); ++i)
        EXPECT_NEAR(values[i].x, alone.reflectance(radii[i]).x, 2e-4 * alone.reflectance(0.0).x)
            << "r = " << radii[i];
}

TEST(Layered, SlabOnItsOwnMaterialIsCloseToTheHalfSpace) {
    // Splitting a half space into a 2 mm slab over the same material with an
    // index-matched interface is not exact in Kubelka–Munk (the interface becomes an
    // extrapolated boundary), but it should stay close: 0.2 % in R_d measured.
    const ScatteringMedium m = grey(0.04, 2.4, 1.4);
    const LayeredProfile split({Layer{m, 2.0}, Layer{m, kSemiInfinite}});
    const DipoleRgb whole(m);
    EXPECT_NEAR(split.totalReflectance().x, whole.totalReflectance().x,
                0.005 * whole.totalReflectance().x);
    for (double r : {0.0, 0.5, 1.0})
        EXPECT_NEAR(split.reflectance(r).x, whole.reflectance(r).x, 0.005 * whole.reflectance(r).x);
}

TEST(Layered, ProfileIntegratesToTheSpectrumAtZero) {
    // End-to-end check of the inverse transform: ∫ 2πr R(r) dr of the numerically
    // inverted skin profile against the closed-form R̂(0).
    const LayeredProfile skin(threeLayerSkin());
    const glm::dvec3 numeric = radialIntegral(skin, 30.0, 1500);
    const glm::dvec3 exact = skin.totalReflectance();
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(numeric[c], exact[c], 1e-3 * exact[c]) << "channel " << c;
}

TEST(Layered, SkinEnergyIsSensible) {
    const LayeredProfile skin(threeLayerSkin());
    const glm::dvec3 rd = skin.totalReflectance();
    const LayeredProfile epidermisOnly({threeLayerSkin()[0]});
    for (int c = 0; c < 3; ++c) {
        EXPECT_GT(rd[c], 0.0);
        EXPECT_LT(rd[c], 1.0);
        // The dermis sends light back: more than the epidermis slab alone reflects.
        EXPECT_GT(rd[c], epidermisOnly.totalReflectance()[c]);
    }
    // Red scatters farthest and is absorbed least: the reddest diffuse colour.
    EXPECT_GT(rd.x, rd.y);
    EXPECT_GT(rd.y, rd.z);
    EXPECT_EQ(skin.totalTransmittance(), glm::dvec3(0.0));
    EXPECT_EQ(skin.rollOffVarianceMm2(), 0.0);  // the band limit was reached
}

TEST(Layered, RejectsBadStacks) {
    const Layer ok{grey(0.05, 1.5, 1.4), 1.5};
    EXPECT_THROW(LayeredProfile({}), dermis::Error);
    EXPECT_THROW(LayeredProfile({Layer{ok.medium, kSemiInfinite}, ok}), dermis::Error);
    EXPECT_THROW(LayeredProfile({Layer{ok.medium, 0.1}, ok}), dermis::Error);  // < 1/σt′
    EXPECT_THROW(LayeredProfile({Layer{grey(0.05, 1.5, 0.8), 1.5}}), dermis::Error);
    EXPECT_THROW(LayeredProfile(std::vector<Layer>(kMaxLayers + 1, ok)), dermis::Error);
    try {
        LayeredProfile({ok, Layer{grey(-1.0, 1.5, 1.4), 1.0}}, {}, "skin");
        FAIL();
    } catch (const dermis::Error& e) {
        EXPECT_NE(std::string(e.what()).find("skin[1]: sigma_a[red]"), std::string::npos)
            << e.what();
    }
}
