// The separable SSS kernel against the profile it stands for: every channel sums to 1, it
// is symmetric with its centre at 0, its variance is the profile's 1-D variance, and a step
// convolved with it follows the profile's step response (the marginal integrated here by
// the midpoint rule) at the three preset sizes, at the taps' midpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dermis/physics/SeparableKernel.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::physics;

namespace {

// A step at 0 convolved with the kernel, at x: the taps whose offset puts them on the lit
// side, Σ_k w_k [x − x_k ≥ 0] (x_k < x, ties half).
glm::dvec3 stepThroughKernel(const SeparableKernel& k, double x) {
    glm::dvec3 sum(0.0);
    for (size_t i = 0; i < k.offsetsMm.size(); ++i)
        sum += k.weightsRgb[i] * (k.offsetsMm[i] < x ? 1.0 : k.offsetsMm[i] == x ? 0.5 : 0.0);
    return sum;
}

// The share of the profile's 1-D marginal below x by the midpoint rule over the density
// Σ w_i exp(−u²/2v_i)/√(2πv_i) (per channel, normalised to white), independent of the
// kernel's own CDF.
glm::dvec3 marginalBelow(const GaussianSum& p, double x) {
    glm::dvec3 below(0.0), sum(0.0);
    for (const auto& t : p.terms) sum += t.weightsRgb;
    const double lo = -12.0 * std::sqrt(p.terms.back().varianceMm2);
    const int n = 200'000;
    const double h = (x - lo) / n;
    for (int k = 0; k < n; ++k) {
        const double u = lo + (k + 0.5) * h;
        for (const auto& t : p.terms)
            below += t.weightsRgb * (std::exp(-u * u / (2.0 * t.varianceMm2)) /
                                     std::sqrt(2.0 * std::numbers::pi * t.varianceMm2) * h);
    }
    return below / sum;
}

}  // namespace

TEST(SeparableKernel, SumsToOneIsSymmetricAndCentred) {
    const GaussianSum p = gpuGems3SkinProfile();
    for (int taps : kSeparableKernelPresets) {
        const SeparableKernel k = buildSeparableKernel(p, taps);
        ASSERT_EQ(k.offsetsMm.size(), size_t(taps));
        ASSERT_EQ(k.weightsRgb.size(), size_t(taps));
        EXPECT_EQ(k.offsetsMm[size_t(taps / 2)], 0.0);
        EXPECT_NEAR(k.rangeMm, 3.0 * std::sqrt(7.41), 1e-12);
        EXPECT_DOUBLE_EQ(k.offsetsMm.back(), k.rangeMm);
        glm::dvec3 sum(0.0);
        for (int i = 0; i < taps; ++i) {
            sum += k.weightsRgb[size_t(i)];
            EXPECT_DOUBLE_EQ(k.offsetsMm[size_t(i)], -k.offsetsMm[size_t(taps - 1 - i)]);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(k.weightsRgb[size_t(i)][c], k.weightsRgb[size_t(taps - 1 - i)][c],
                            1e-12);
            if (i > 0) {
                EXPECT_LT(k.offsetsMm[size_t(i) - 1], k.offsetsMm[size_t(i)]);
            }
        }
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], 1.0, 1e-12) << taps << " " << c;
    }
}

TEST(SeparableKernel, StepResponseIsTheProfilesAtEveryMidpointAndCloseBetween) {
    const GaussianSum p = gpuGems3SkinProfile();
    for (int taps : kSeparableKernelPresets) {
        const SeparableKernel k = buildSeparableKernel(p, taps);
        // At the midpoints between taps, against the marginal integrated here.
        for (size_t i = 0; i + 1 < k.offsetsMm.size(); ++i) {
            const double m = 0.5 * (k.offsetsMm[i] + k.offsetsMm[i + 1]);
            const glm::dvec3 got = stepThroughKernel(k, m), want = marginalBelow(p, m);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-6) << taps << " " << i;
        }
        // Between them the staircase is off by at most one tap's weight; over the range, the
        // worst case per preset.
        double worst = 0.0;
        for (double x = -k.rangeMm; x <= k.rangeMm; x += k.rangeMm / 997.0) {
            const glm::dvec3 got = stepThroughKernel(k, x), want = profileStepResponse(p, x);
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - want[c]));
        }
        double heaviest = 0.0;
        for (const auto& w : k.weightsRgb) heaviest = std::max({heaviest, w.r, w.g, w.b});
        EXPECT_LE(worst, heaviest + 1e-12) << taps;
        std::printf(
            "[ measure  ] %d-tap kernel: staircase within %.4f of the profile's step "
            "response (heaviest tap %.4f)\n",
            taps, worst, heaviest);
    }
}

TEST(SeparableKernel, VarianceIsTheProfilesOneDimensionalVariance) {
    // Σ_k w_k x_k² → Σ_i w_i v_i / Σ_i w_i as the taps get denser (the 3σ range cuts the
    // widest term's tails; the masses beyond sit on the end taps).
    const GaussianSum p = gpuGems3SkinProfile();
    glm::dvec3 sum(0.0), moment(0.0);
    for (const auto& t : p.terms) {
        sum += t.weightsRgb;
        moment += t.weightsRgb * t.varianceMm2;
    }
    const SeparableKernel k = buildSeparableKernel(p, 101, 4.0);
    glm::dvec3 got(0.0);
    for (size_t i = 0; i < k.offsetsMm.size(); ++i)
        got += k.weightsRgb[i] * (k.offsetsMm[i] * k.offsetsMm[i]);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], moment[c] / sum[c], 0.03 * moment[c] / sum[c]) << c;
}

TEST(SeparableKernel, AChannelWithoutWeightKeepsTheCentreAndBadInputIsRefused) {
    GaussianSum p;
    p.terms = {{0.5, {1.0, 0.0, 0.3}}};
    const SeparableKernel k = buildSeparableKernel(p, 11);
    for (size_t i = 0; i < 11; ++i) EXPECT_EQ(k.weightsRgb[i].g, i == 5 ? 1.0 : 0.0);
    EXPECT_NEAR(k.weightsRgb[5].r, k.weightsRgb[5].b, 1e-12);  // same shape, one term
    EXPECT_NE(test::thrownMessage([&] { buildSeparableKernel(p, 10); }).find("odd, 3 to 101"),
              std::string::npos);
    EXPECT_NE(test::thrownMessage([&] { buildSeparableKernel(p, 11, 0.0); }).find("> 0"),
              std::string::npos);
    EXPECT_NE(test::thrownMessage([&] { buildSeparableKernel(GaussianSum{}, 11); }).find("no term"),
              std::string::npos);
}
