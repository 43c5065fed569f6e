// Pre-integrated skin's ring integral against what it must be: an independent brute-force
// integral over the whole ring (no fold, no truncation), the limits of a huge and a tiny
// sphere, the conservation of the ring's light, and the LUT at its texels. The penumbra
// against a brute-force half-plane integral of the radial profile, its ends and limits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "dermis/physics/PreIntegrated.h"
#include "support/RingIntegral.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::physics;

namespace {

constexpr double kPi = std::numbers::pi;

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
            const glm::dvec3 want = test::ringIntegralBruteForce(p, c, r, 400'000);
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

TEST(PreIntegrated, LutHoldsTheIntegralAtItsTexelsWithBothEnds) {
    const GaussianSum p = gpuGems3SkinProfile();
    const PreIntegratedLut lut = bakePreIntegratedLut(p, 16, 8, 0.5);
    ASSERT_EQ(lut.rgb.size(), size_t(16 * 8 * 3));
    auto at = [&](int i, int j, int c) { return lut.rgb[(size_t(j) * 16 + i) * 3 + c]; };
    // Texel (3, 5): cos θ = −1 + 2·3/15, κ = 0.5·5/7 /mm.
    const glm::dvec3 want = preIntegratedDiffuse(p, -1.0 + 6.0 / 15.0, 7.0 / (0.5 * 5.0));
    for (int c = 0; c < 3; ++c) {
        EXPECT_FLOAT_EQ(at(3, 5, c), float(want[c]));
        // Row 0 is the flat surface, max(cos θ, 0), at both ends of the cos axis too.
        EXPECT_FLOAT_EQ(at(0, 0, c), 0.0f);
        EXPECT_FLOAT_EQ(at(15, 0, c), 1.0f);
        EXPECT_FLOAT_EQ(at(12, 0, c), float(-1.0 + 24.0 / 15.0));
        // The last row is the maximum curvature, r = 2 mm.
        EXPECT_FLOAT_EQ(at(7, 7, c), float(preIntegratedDiffuse(p, -1.0 + 14.0 / 15.0, 2.0)[c]));
    }
    EXPECT_NE(test::thrownMessage([&] { bakePreIntegratedLut(p, 1, 8, 0.5); }).find("2 to 4096"),
              std::string::npos);
    EXPECT_NE(test::thrownMessage([&] { bakePreIntegratedLut(p, 16, 8, 0.0); }).find("> 0"),
              std::string::npos);
}

namespace {

// The share of the radial profile (2-D, per channel, normalised to white) on the side
// x' < x of a straight edge, by brute force over the plane: the hard shadow edge the
// profile spreads, which the penumbra's Σ w_i Φ(x/σ_i) must equal.
glm::dvec3 halfPlaneShare(const GaussianSum& p, double xMm) {
    // Columns of cells whose boundaries fall on the edge (u = x), so no cell straddles it.
    glm::dvec3 inside(0.0), total(0.0);
    const double reach = 12.0 * widestSigmaMm(p) + std::abs(xMm);
    const int n = 800;
    const double h = reach / n;
    for (int k = -n; k < n; ++k) {
        const double u = xMm + (k + 0.5) * h;
        for (int l = -n; l < n; ++l) {
            const double v = (l + 0.5) * h;
            glm::dvec3 r(0.0);
            for (const GaussianTerm& t : p.terms)
                r += t.weightsRgb * GaussianSum::gaussian(t.varianceMm2, std::hypot(u, v));
            total += r;
            if (k < 0) inside += r;
        }
    }
    return inside / total;
}

}  // namespace

TEST(PreIntegrated, PenumbraIsTheProfilesHardEdgeRenormalisedToTheRamp) {
    GaussianSum p;  // two terms, narrow and wide (σ 0.3 and 1.2 mm), unlike per channel
    p.terms = {{0.09, {0.2, 0.6, 0.9}}, {1.44, {0.8, 0.4, 0.1}}};
    const double w = 4.0;  // a 4 mm ramp
    // Ends: fully lit is 1 and fully shadowed 0, whatever the width.
    for (double width : {0.0, 0.1, 4.0, 50.0}) {
        EXPECT_EQ(preIntegratedPenumbra(p, 1.0, width), glm::dvec3(1.0)) << width;
        EXPECT_EQ(preIntegratedPenumbra(p, 0.0, width), glm::dvec3(0.0)) << width;
    }
    const glm::dvec3 lo = halfPlaneShare(p, -0.5 * w), hi = halfPlaneShare(p, 0.5 * w);
    for (double s : {0.2, 0.45, 0.7}) {
        const glm::dvec3 edge = halfPlaneShare(p, (s - 0.5) * w);
        const glm::dvec3 got = preIntegratedPenumbra(p, s, w);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(got[c], (edge[c] - lo[c]) / (hi[c] - lo[c]), 2e-4) << s << " " << c;
    }
    // Red holds the wide term: its edge is the softest, so at s = 0.7 it reads less light
    // than blue (and more at s = 0.3, by symmetry).
    EXPECT_LT(preIntegratedPenumbra(p, 0.7, w).r, preIntegratedPenumbra(p, 0.7, w).b);
    EXPECT_GT(preIntegratedPenumbra(p, 0.3, w).r, preIntegratedPenumbra(p, 0.3, w).b);
    // A filter far narrower than the profile carries no position: the ramp itself. A
    // filter far wider than it: each channel's hard edge, at s = ½ ± ε almost a step.
    for (double s : {0.1, 0.5, 0.8}) EXPECT_NEAR(preIntegratedPenumbra(p, s, 1e-4).g, s, 1e-6) << s;
    EXPECT_NEAR(preIntegratedPenumbra(p, 0.6, 1e4).g, 1.0, 1e-6);
    EXPECT_EQ(preIntegratedPenumbra(p, 0.6, std::numeric_limits<double>::infinity()),
              glm::dvec3(1.0));
}

TEST(PreIntegrated, PenumbraLutRunsFromTheRampToTheStep) {
    const GaussianSum p = gpuGems3SkinProfile();
    const double scale = widestSigmaMm(p);
    EXPECT_NEAR(scale, std::sqrt(7.41), 1e-12);
    const PenumbraLut lut = bakePenumbraLut(p, 9, 5, scale);
    auto at = [&](int i, int j, int c) { return lut.rgb[(size_t(j) * 9 + i) * 3 + c]; };
    for (int c = 0; c < 3; ++c) {
        EXPECT_FLOAT_EQ(at(2, 0, c), 0.25f);  // w = 0: the ramp
        EXPECT_FLOAT_EQ(at(2, 4, c), 0.0f);   // w = ∞: the step at ½
        EXPECT_FLOAT_EQ(at(6, 4, c), 1.0f);
        // Row 2: u = ½, w = scale.
        EXPECT_FLOAT_EQ(at(6, 2, c), float(preIntegratedPenumbra(p, 0.75, scale)[c]));
    }
    EXPECT_NE(test::thrownMessage([&] { bakePenumbraLut(p, 9, 5, 0.0); }).find("> 0"),
              std::string::npos);
}
