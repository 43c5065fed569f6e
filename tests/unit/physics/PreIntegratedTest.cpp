// Pre-integrated skin's ring integral against what it must be: an independent brute-force
// integral over the whole ring (no fold, no truncation), the limits of a huge and a tiny
// sphere, the conservation of the ring's light, and the LUT at its texel centres.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dermis/physics/PreIntegrated.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::physics;

namespace {

constexpr double kPi = std::numbers::pi;

// D by the midpoint rule over x ∈ [−π, π] with n nodes, each Gaussian normalised in 1D.
glm::dvec3 bruteForce(const GaussianSum& p, double cosTheta, double radiusMm, int n) {
    const double theta = std::acos(cosTheta);
    glm::dvec3 num(0.0), den(0.0);
    for (int k = 0; k < n; ++k) {
        const double x = -kPi + 2.0 * kPi * (k + 0.5) / n;
        const double d = 2.0 * radiusMm * std::sin(std::abs(x) / 2.0);
        glm::dvec3 r(0.0);
        for (const GaussianTerm& t : p.terms)
            r += t.weightsRgb * std::exp(-d * d / (2.0 * t.varianceMm2)) /
                 std::sqrt(2.0 * kPi * t.varianceMm2);
        num += r * std::max(std::cos(theta + x), 0.0);
        den += r;
    }
    return num / den;
}

GaussianSum twoTerms() {
    // Unlike weights per channel: a 2D normalisation would weigh the narrow term ~7× more
    // against the wide one than the ring's 1D normalisation does.
    GaussianSum p;
    p.terms = {{0.05, {0.2, 0.6, 0.9}}, {2.5, {0.8, 0.4, 0.1}}};
    return p;
}

}  // namespace

TEST(PreIntegrated, MatchesABruteForceRingIntegral) {
    const GaussianSum p = twoTerms();
    for (double r : {1.0, 4.0, 40.0})
        for (double c : {-0.3, 0.0, 0.2, 0.7}) {
            const glm::dvec3 got = preIntegratedDiffuse(p, c, r);
            const glm::dvec3 want = bruteForce(p, c, r, 400'000);
            for (int ch = 0; ch < 3; ++ch)
                EXPECT_NEAR(got[ch], want[ch], 2e-5) << "r " << r << " cos " << c << " ch " << ch;
        }
}

TEST(PreIntegrated, HugeSphereIsNDotLTinySphereIsOneOverPi) {
    const GaussianSum p = gpuGems3SkinProfile();
    for (double c : {-0.5, 0.0, 0.3, 1.0}) {
        const glm::dvec3 huge = preIntegratedDiffuse(p, c, 500.0);
        const glm::dvec3 tiny = preIntegratedDiffuse(p, c, 1e-3);
        for (int ch = 0; ch < 3; ++ch) {
            // The widest term (σ 2.7 mm) spreads light ~0.3° past the terminator at 500 mm.
            EXPECT_NEAR(huge[ch], std::max(c, 0.0), 0.01) << c << " " << ch;
            EXPECT_NEAR(tiny[ch], 1.0 / kPi, 1e-4) << c << " " << ch;
        }
    }
    // Near the terminator the spread light shows: on a 5 mm sphere the red channel (the
    // widest terms) lights past N·L = 0 more than blue.
    const glm::dvec3 past = preIntegratedDiffuse(p, -0.2, 5.0);
    EXPECT_GT(past.r, past.b);
    EXPECT_GT(past.b, 0.0);
}

TEST(PreIntegrated, ScatteringMovesTheRingsLightButKeepsIt) {
    // The ring's light is a convolution on the circle with a normalised kernel, so its
    // integral over θ stays ∫ cos⁺ dθ = 2 for every radius.
    const GaussianSum p = twoTerms();
    for (double r : {0.5, 3.0, 30.0}) {
        glm::dvec3 sum(0.0);
        const int n = 2000;
        for (int k = 0; k < n; ++k) {
            const double theta = kPi * (k + 0.5) / n;  // [0, π]; D is even in θ
            sum += preIntegratedDiffuse(p, std::cos(theta), r) * (2.0 * kPi / n);
        }
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(sum[ch], 2.0, 2e-4) << r << " " << ch;
    }
}

TEST(PreIntegrated, LutHoldsTheIntegralAtItsTexelCentres) {
    const GaussianSum p = gpuGems3SkinProfile();
    const PreIntegratedLut lut = bakePreIntegratedLut(p, 16, 8, 0.5);
    ASSERT_EQ(lut.rgb.size(), size_t(16 * 8 * 3));
    // Texel (3, 5): cos θ = −1 + 2·3.5/16, κ = 0.5·5.5/8 /mm.
    const glm::dvec3 want = preIntegratedDiffuse(p, -1.0 + 7.0 / 16.0, 8.0 / (0.5 * 5.5));
    for (int c = 0; c < 3; ++c)
        EXPECT_FLOAT_EQ(lut.rgb[(size_t(5) * 16 + 3) * 3 + c], float(want[c]));
    EXPECT_NE(test::thrownMessage([&] { bakePreIntegratedLut(p, 1, 8, 0.5); }).find("2 to 4096"),
              std::string::npos);
    EXPECT_NE(test::thrownMessage([&] { bakePreIntegratedLut(p, 16, 8, 0.0); }).find("> 0"),
              std::string::npos);
}
