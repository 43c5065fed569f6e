#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/physics/BlurKernel.h"

using namespace dermis::physics;

namespace {

struct Moments {
    double mass = 0.0, mean = 0.0, variance = 0.0;
};

Moments moments(const std::vector<double>& signal) {
    Moments m;
    for (size_t i = 0; i < signal.size(); ++i) {
        m.mass += signal[i];
        m.mean += i * signal[i];
    }
    m.mean /= m.mass;
    for (size_t i = 0; i < signal.size(); ++i)
        m.variance += (i - m.mean) * (i - m.mean) * signal[i];
    m.variance /= m.mass;
    return m;
}

}  // namespace

TEST(SevenTap, WeightsAreBinnedGaussianSummingToOne) {
    const auto w = sevenTapWeights();
    EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-15);
    // Symmetric, and the printed weights rounded (technique §3.1), whose sum is 1.001.
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(w[i], w[6 - i]);
    for (int i = 0; i < kTapCount; ++i) EXPECT_NEAR(w[i], kSevenTapWeights[i], 6e-4) << i;
    EXPECT_NEAR(std::accumulate(kSevenTapWeights.begin(), kSevenTapWeights.end(), 0.0), 1.001,
                1e-6);
    // Φ(0.5) − Φ(−0.5) = 0.382925, renormalised by Φ(3.5) − Φ(−3.5) = 0.999535.
    EXPECT_NEAR(w[3], 0.3829249 / 0.9995347, 1e-6);
}

TEST(SevenTap, VarianceAndCompensation) {
    // ≈ 1.08 spacing² (technique §3.1); exactly Σ w i².
    EXPECT_NEAR(sevenTapVarianceSpacing2(), 1.07633, 1e-5);
    EXPECT_NEAR(kSpacingCompensation, 1.0 / std::sqrt(sevenTapVarianceSpacing2()), 1e-12);
    // With the spacing scaled by the compensation, the kernel's variance is the target.
    const auto w = sevenTapWeights();
    for (double sigma : {0.3, 1.0, 2.5}) {
        const double spacing = sigma * kSpacingCompensation;
        double variance = 0.0;
        for (int i = -3; i <= 3; ++i) variance += w[i + 3] * (i * spacing) * (i * spacing);
        EXPECT_NEAR(variance, sigma * sigma, 1e-9);
    }
}

TEST(BlurLevels, BookTableIncrements) {
    // technique §2.8, book column: irradiance → 1 is 0.080, then 0.2049 … 2.3281 mm.
    const auto steps = computeBlurSteps(gpuGems3SkinProfile());
    ASSERT_EQ(steps.size(), 7u);
    const double expected[7] = {0.0, 0.0800, 0.2049, 0.3723, 0.6164, 1.1929, 2.3281};
    for (int i = 0; i < 7; ++i) {
        EXPECT_EQ(steps[i].level, i);
        EXPECT_NEAR(steps[i].deltaSigmaMm, expected[i], 1e-4) << "level " << i;
        EXPECT_NEAR(steps[i].deltaSigmaMm * steps[i].deltaSigmaMm, steps[i].deltaVarianceMm2,
                    1e-15);
        EXPECT_NEAR(steps[i].tapSpacingMm, steps[i].deltaSigmaMm * kSpacingCompensation, 1e-15);
    }
    EXPECT_DOUBLE_EQ(steps[6].varianceMm2, 7.41);
}

TEST(BlurLevels, NarrowTermServedByRawIrradiance) {
    // σ₁ = 0.08 mm is below a texel at 1024² (technique §2.8): term 1 uses level 0.
    const auto plan = planLevels(gpuGems3SkinProfile(), 0.01);
    ASSERT_EQ(plan.steps.size(), 6u);
    EXPECT_EQ(plan.termLevel, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    EXPECT_DOUBLE_EQ(plan.steps[0].varianceMm2, 0.0064);
    const double expected[6] = {0.0, 0.2049, 0.3723, 0.6164, 1.1929, 2.3281};
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(plan.steps[i].deltaSigmaMm, expected[i], 1e-4);
    // The talk's table with its sub-texel first level (technique §2.8, talk column).
    const auto talk = planLevels(gdc2007SkinProfile(), 0.002);
    const double talkExpected[6] = {0.0, 0.2160, 0.3729, 0.6161, 1.1945, 2.3271};
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(talk.steps[i].deltaSigmaMm, talkExpected[i], 1e-4);
    // Nothing below the threshold: every term blurred, level 0 unblurred.
    const auto all = planLevels(gpuGems3SkinProfile(), 0.0);
    EXPECT_EQ(all.steps.size(), 7u);
    EXPECT_EQ(all.termLevel.front(), 1);
}

TEST(BlurLevels, DuplicateVariancesShareALevel) {
    GaussianSum profile{{{0.1, {1, 0, 0}}, {0.5, {0, 1, 0}}, {0.5, {0, 0, 1}}, {2.0, {1, 1, 1}}}};
    const auto plan = planLevels(profile, 0.0);
    EXPECT_EQ(plan.termLevel, (std::vector<int>{1, 2, 2, 3}));
    ASSERT_EQ(plan.steps.size(), 4u);
    EXPECT_NEAR(plan.steps[3].deltaSigmaMm, std::sqrt(1.5), 1e-12);
}

TEST(BlurLevels, RejectsUnsortedOrTooNarrowInput) {
    GaussianSum unsorted{{{0.5, {1, 1, 1}}, {0.1, {1, 1, 1}}}};
    EXPECT_THROW(planLevels(unsorted, 0.0), dermis::Error);
    EXPECT_THROW(computeBlurSteps(unsorted), dermis::Error);
    EXPECT_THROW(computeBlurSteps(gpuGems3SkinProfile(), 0.01), dermis::Error);  // > v₁
    EXPECT_THROW(computeBlurSteps(GaussianSum{}), dermis::Error);
}

TEST(StretchUnits, TexelsPerMmAndSpacing) {
    // A head in metres (1 unit = 1000 mm) with 0.25 mm between texels: 4 texels/mm.
    EXPECT_NEAR(stretchTexelsPerMm(0.00025, 1000.0), 4.0, 1e-12);
    // The talk's stored form, 0.001 · texels per world unit, in a model of 1 unit = 10 mm.
    // S_world = 40 texels/unit → stored 0.04 → 4 texels/mm.
    EXPECT_NEAR(stretchTexelsPerMmFromStored(0.04, 0.001, 10.0), 4.0, 1e-12);
    // technique §3.2: Δu = Δσ · S / W. 0.6164 mm at 4 texels/mm in 1024² → 2.4656 texels.
    EXPECT_NEAR(tapSpacingTexels(0.6164, 4.0), 2.4656, 1e-12);
    EXPECT_NEAR(tapSpacingUv(0.6164, 4.0, 1024), 2.4656 / 1024, 1e-15);
}

TEST(BlurPass, IntegerSpacingImpulseVarianceIsKernelVariance) {
    const double spacings[1] = {3.0};
    const auto response = blurImpulseResponse1D(101, spacings);
    const Moments m = moments(response);
    EXPECT_NEAR(m.mass, 1.0, 1e-12);
    EXPECT_NEAR(m.mean, 50.0, 1e-12);
    EXPECT_NEAR(m.variance, 9.0 * sevenTapVarianceSpacing2(), 1e-9);
    EXPECT_NEAR(m.variance, passVarianceTexels2(3.0), 1e-9);
}

TEST(BlurPass, ChainVariancesAdd) {
    // Two passes with compensated, fractional spacings: the second moment of the delta's
    // response is the sum of the passes' variances, interpolation spread included.
    const double sigmaA = 1.7, sigmaB = 3.2;  // texels
    const double spacings[2] = {sigmaA * kSpacingCompensation, sigmaB * kSpacingCompensation};
    const Moments m = moments(blurImpulseResponse1D(201, spacings));
    EXPECT_NEAR(m.mass, 1.0, 1e-12);
    EXPECT_NEAR(m.mean, 100.0, 1e-9);
    EXPECT_NEAR(m.variance, passVarianceTexels2(spacings[0]) + passVarianceTexels2(spacings[1]),
                1e-9);
    // The compensated taps alone give σ² exactly; linear interpolation adds ≤ ¼ texel² a pass.
    const double taps = sigmaA * sigmaA + sigmaB * sigmaB;
    EXPECT_GT(m.variance, taps);
    EXPECT_LT(m.variance, taps + 0.5);
}

TEST(BlurPass, SeparableImageMatchesLinePasses) {
    // A 2D delta through blurSeparable has the same U and V moments as the 1D chain, and
    // the U and V directions use their own spacing.
    const int w = 41, h = 33;
    std::vector<glm::vec4> image(static_cast<size_t>(w) * h, glm::vec4(0.0f));
    image[static_cast<size_t>(16) * w + 20] = glm::vec4(1.0f, 2.0f, 3.0f, 4.0f);
    const auto out = blurSeparable(image, w, h, 1.5, 2.25);
    double sum = 0.0, varU = 0.0, varV = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double v = out[static_cast<size_t>(y) * w + x].x;
            sum += v;
            varU += (x - 20.0) * (x - 20.0) * v;
            varV += (y - 16.0) * (y - 16.0) * v;
        }
    EXPECT_NEAR(sum, 1.0, 1e-5);
    EXPECT_NEAR(varU / sum, passVarianceTexels2(1.5), 1e-4);
    EXPECT_NEAR(varV / sum, passVarianceTexels2(2.25), 1e-4);
    // Channels are blurred alike.
    const auto& texel = out[static_cast<size_t>(17) * w + 21];
    EXPECT_NEAR(texel.w, 4.0f * texel.x, 1e-6f);
}

TEST(BlurPass, FlatFieldStaysFlatAndEdgesClamp) {
    const int w = 16, h = 8;
    const std::vector<glm::vec4> flat(static_cast<size_t>(w) * h, glm::vec4(0.7f));
    for (const auto& t : blurSeparable(flat, w, h, 2.6, 4.1)) EXPECT_NEAR(t.x, 0.7f, 1e-6f);
}

TEST(BlurPass, MaskKeepsConstantFieldConstantNextToEmptyTexels) {
    // Left half a chart of constant 0.8, right half empty (0) with mask 0: without the mask
    // the border darkens (the dark seam of technique §3.5); with it the chart stays 0.8.
    const int w = 32, h = 4;
    std::vector<glm::vec4> image(static_cast<size_t>(w) * h, glm::vec4(0.0f));
    std::vector<float> mask(image.size(), 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < 16; ++x) {
            image[static_cast<size_t>(y) * w + x] = glm::vec4(0.8f);
            mask[static_cast<size_t>(y) * w + x] = 1.0f;
        }
    const auto unmasked = blurPass(image, w, h, BlurAxis::U, 2.3);
    EXPECT_LT(unmasked[15].x, 0.6f);  // darkened seam
    const auto masked = blurPass(image, w, h, BlurAxis::U, 2.3, &mask);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float expected = x < 16 ? 0.8f : 0.0f;  // outside: copied
            EXPECT_NEAR(masked[static_cast<size_t>(y) * w + x].x, expected, 1e-6f) << x;
        }
    // Same through the 1D reference, with a non-zero value in the empty texels, which the
    // mask must ignore.
    std::vector<double> line(32, 5.0), lineMask(32, 0.0);
    for (int x = 0; x < 16; ++x) line[x] = 0.8, lineMask[x] = 1.0;
    const auto out = blurLine(line, 1.7, lineMask);
    for (int x = 0; x < 16; ++x) EXPECT_NEAR(out[x], 0.8, 1e-12) << x;
}

TEST(BlurPass, PerTexelSpacingFollowsStretch) {
    // Spacing 0 (stretch painted black, technique §3.3) leaves a texel unblurred; elsewhere the
    // per-texel form equals the uniform one.
    const int w = 24, h = 1;
    std::vector<glm::vec4> image(w, glm::vec4(0.0f));
    image[12] = glm::vec4(1.0f);
    std::vector<float> spacing(w, 1.5f);
    spacing[12] = 0.0f;
    const auto out = blurPass(image, w, h, BlurAxis::U, spacing);
    const auto uniform = blurPass(image, w, h, BlurAxis::U, 1.5);
    EXPECT_NEAR(out[12].x, 1.0f, 1e-6f);
    EXPECT_NEAR(out[10].x, uniform[10].x, 1e-7f);
    EXPECT_NEAR(out[15].x, uniform[15].x, 1e-7f);
}
