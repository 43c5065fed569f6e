#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "dermis/base/Error.h"
#include "dermis/physics/Fit.h"
#include "dermis/physics/MaterialPresets.h"

using namespace dermis::physics;

namespace {
// The notebook's worked example (technique §2.6): marble green, η = 1.5, σa = 0.0041,
// σs′ = 2.62 mm⁻¹. The other channels carry the same values so a grey target fits the
// green channel alone.
ScatteringMedium marbleGreen() {
    return {glm::dvec3(0.0041), glm::dvec3(2.62), 1.5};
}
FitOptions greenOnly(int count) {
    FitOptions o;
    o.count = count;
    o.fitChannel[0] = o.fitChannel[2] = false;
    return o;
}
}  // namespace

TEST(GaussianSumEnergy, TotalReflectanceIsTheSumOfWeights) {
    // R_d = ∫ 2πr Σ w G dr = Σ w (technique §2.5), numerically.
    const GaussianSum s{{{0.01, {0.2, 0.1, 0.0}}, {0.3, {0.3, 0.2, 0.1}}, {4.0, {0.1, 0.0, 0.05}}}};
    glm::dvec3 sum{0.0};
    const double dr = 0.0005;
    for (double r = 0.5 * dr; r < 40.0; r += dr)
        sum += 2.0 * std::numbers::pi * r * dr * s.evaluate(r);
    const glm::dvec3 rd = s.totalReflectance();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], rd[c], 1e-6);  // midpoint rule error ~2e-7
    EXPECT_DOUBLE_EQ(rd.x, 0.6);
}

TEST(Nnls, MatchesKnownSolutions) {
    // min ||Ax − b||² with A = I (G = I): x = max(h, 0).
    const std::vector<double> eye = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    auto x = solveNonNegativeLeastSquares(eye, {0.5, -1.0, 2.0});
    EXPECT_NEAR(x[0], 0.5, 1e-12);
    EXPECT_EQ(x[1], 0.0);
    EXPECT_NEAR(x[2], 2.0, 1e-12);
    // With Σx = 1: the projection of (0.5, −1, 2) onto the simplex is (0, 0, 1).
    x = solveNonNegativeLeastSquares(eye, {0.5, -1.0, 2.0}, 1.0);
    EXPECT_NEAR(x[0], 0.0, 1e-12);
    EXPECT_NEAR(x[1], 0.0, 1e-12);
    EXPECT_NEAR(x[2], 1.0, 1e-12);
    // Projection of (0.6, 0.5, −1) onto {Σx = 1, x ≥ 0}: (0.55, 0.45, 0).
    x = solveNonNegativeLeastSquares(eye, {0.6, 0.5, -1.0}, 1.0);
    EXPECT_NEAR(x[0], 0.55, 1e-12);
    EXPECT_NEAR(x[1], 0.45, 1e-12);
    EXPECT_NEAR(x[2], 0.0, 1e-12);
    // A correlated 2×2 problem whose unconstrained optimum has a negative entry:
    // G = [[2, 1.9], [1.9, 2]], h = [1, 2] → unconstrained x = (−2.05, 2.95); NNLS gives
    // x = (0, 1).
    x = solveNonNegativeLeastSquares({2.0, 1.9, 1.9, 2.0}, {1.0, 2.0});
    EXPECT_NEAR(x[0], 0.0, 1e-12);
    EXPECT_NEAR(x[1], 1.0, 1e-9);
}

TEST(Fit, NotebookMarbleFourGaussians) {
    const FitResult r = fitGaussians(dipoleTarget(marbleGreen(), "marble"), greenOnly(4));
    // technique §2.6: 1.25 % (notebook), 1.2535 % (re-computed); required ≤ 1.3 %.
    EXPECT_LE(r.relativeRmsError.y, 0.013);
    EXPECT_NEAR(r.relativeRmsError.y, 0.012535, 0.0001);
    // The notebook's fit: (0.0703, 0.0363), (0.1838, 0.1460), (0.2058, 0.9090), (0.2883, 6.9868).
    const double w[4] = {0.0703, 0.1838, 0.2058, 0.2883}, v[4] = {0.0363, 0.1460, 0.9090, 6.9868};
    ASSERT_EQ(r.gaussians.terms.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(r.gaussians.terms[i].varianceMm2, v[i], 0.002 * v[i]) << "term " << i;
        EXPECT_NEAR(r.gaussians.terms[i].weightsRgb.y, w[i], 0.002 * w[i]) << "term " << i;
    }
    // technique §2.6 caution: unconstrained Σw = 0.748 < R_d = 0.791.
    EXPECT_NEAR(r.fitTotalReflectance.y, 0.748, 0.001);
    EXPECT_NEAR(r.targetTotalReflectance.y, 0.791, 0.001);
}

TEST(Fit, NotebookMarbleTwoGaussians) {
    const FitResult r = fitGaussians(dipoleTarget(marbleGreen(), "marble"), greenOnly(2));
    EXPECT_LE(r.relativeRmsError.y, 0.096);  // notebook 9.56 %, re-computed 9.556 %
    EXPECT_NEAR(r.relativeRmsError.y, 0.09556, 0.0002);
    EXPECT_NEAR(r.gaussians.terms[0].varianceMm2, 0.0722, 0.0005);
    EXPECT_NEAR(r.gaussians.terms[1].varianceMm2, 1.0595, 0.005);
    EXPECT_NEAR(r.gaussians.terms[0].weightsRgb.y, 0.2034, 0.0005);
    EXPECT_NEAR(r.gaussians.terms[1].weightsRgb.y, 0.3756, 0.0005);
}

TEST(Fit, ErrorMeasureReproducesTheNotebookNumbers) {
    // The technique §2.6 quality measure of the notebook's own printed fits.
    const FitTarget t = dipoleTarget(marbleGreen());
    const GaussianSum two{{{0.0722, glm::dvec3(0.2034)}, {1.0595, glm::dvec3(0.3756)}}};
    const GaussianSum four{{{0.0363, glm::dvec3(0.0703)},
                            {0.1460, glm::dvec3(0.1838)},
                            {0.9090, glm::dvec3(0.2058)},
                            {6.9868, glm::dvec3(0.2883)}}};
    EXPECT_NEAR(relativeRmsError(t, two).y, 0.09556, 0.00005);
    EXPECT_NEAR(relativeRmsError(t, four).y, 0.012535, 0.00002);
}

TEST(Fit, RecoversAKnownGaussianSum) {
    // Shared variances, different non-negative weights per channel (one zero).
    const GaussianSum truth{
        {{0.02, {0.10, 0.30, 0.50}}, {0.25, {0.20, 0.25, 0.0}}, {2.0, {0.35, 0.05, 0.02}}}};
    FitOptions o;
    o.count = 3;
    const FitResult r = fitGaussians(gaussianSumTarget(truth), o);
    ASSERT_EQ(r.gaussians.terms.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(r.gaussians.terms[i].varianceMm2, truth.terms[i].varianceMm2,
                    1e-4 * truth.terms[i].varianceMm2);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(r.gaussians.terms[i].weightsRgb[c], truth.terms[i].weightsRgb[c], 1e-5)
                << "term " << i << " channel " << c;
    }
    for (int c = 0; c < 3; ++c) EXPECT_LT(r.relativeRmsError[c], 1e-5);
}

TEST(Fit, MatchTotalReflectanceConstrainsTheWeights) {
    FitOptions o = greenOnly(4);
    o.matchTotalReflectance = true;
    const FitResult r = fitGaussians(dipoleTarget(marbleGreen()), o);
    EXPECT_NEAR(r.fitTotalReflectance.y, r.targetTotalReflectance.y, 1e-9);
    EXPECT_NEAR(r.fitTotalReflectance.x, r.targetTotalReflectance.x, 1e-9);
    // The constraint costs accuracy inside the range but not much.
    EXPECT_LT(r.relativeRmsError.y, 0.05);
    for (const auto& t : r.gaussians.terms) EXPECT_GE(t.weightsRgb.y, 0.0);
}

TEST(Fit, SharedVariancesForRgbSkin) {
    // skin1 with 4 Gaussians: variances shared by all channels, weights ≥ 0, sorted,
    // and every channel within a few percent.
    const FitResult r =
        fitGaussians(dipoleTarget(findMaterialPreset("skin1")->medium, "skin1"), {});
    ASSERT_EQ(r.gaussians.terms.size(), 4u);
    for (size_t i = 1; i < 4; ++i)
        EXPECT_LT(r.gaussians.terms[i - 1].varianceMm2, r.gaussians.terms[i].varianceMm2);
    for (const auto& t : r.gaussians.terms)
        for (int c = 0; c < 3; ++c) EXPECT_GE(t.weightsRgb[c], 0.0);
    for (int c = 0; c < 3; ++c) EXPECT_LT(r.relativeRmsError[c], 0.05) << "channel " << c;
    EXPECT_EQ(r.radiiMm.size(), 501u);
    EXPECT_DOUBLE_EQ(r.radiiMm.back(), 10.0);
}

TEST(Fit, RedDrivenVariancesStillFitOtherChannelsByNnls) {
    FitOptions red;
    red.count = 3;
    red.fitChannel[1] = red.fitChannel[2] = false;
    const FitTarget t = dipoleTarget(findMaterialPreset("skin2")->medium);
    const FitResult r = fitGaussians(t, red);
    const FitResult all = fitGaussians(t, FitOptions{.count = 3});
    // Red is fitted at least as well as in the joint fit; green and blue get weights.
    EXPECT_LE(r.relativeRmsError.x, all.relativeRmsError.x + 1e-6);
    EXPECT_GT(r.fitTotalReflectance.y, 0.0);
    EXPECT_GT(r.fitTotalReflectance.z, 0.0);
}

TEST(Fit, LayeredSkinFits) {
    auto skin = std::make_shared<const LayeredProfile>(threeLayerSkin());
    const FitResult r = fitGaussians(layeredTarget(skin, "skin3"), FitOptions{.count = 6});
    for (int c = 0; c < 3; ++c) EXPECT_LT(r.relativeRmsError[c], 0.01) << "channel " << c;
}

TEST(Fit, RejectsBadOptionsAndTargets) {
    const FitTarget t = dipoleTarget(marbleGreen());
    EXPECT_THROW(fitGaussians(t, FitOptions{.count = 0}), dermis::Error);
    EXPECT_THROW(fitGaussians(t, FitOptions{.count = kMaxGaussians + 1}), dermis::Error);
    EXPECT_THROW(fitGaussians(t, FitOptions{.rangeMm = -1.0}), dermis::Error);
    EXPECT_THROW(fitGaussians(t, FitOptions{.rangeMm = std::nan("")}), dermis::Error);
    EXPECT_THROW(fitGaussians(t, FitOptions{.stepMm = 0.0}), dermis::Error);
    EXPECT_THROW(fitGaussians(t, FitOptions{.stepMm = 5.0}), dermis::Error);  // < 5 samples
    FitOptions none;
    none.fitChannel[0] = none.fitChannel[1] = none.fitChannel[2] = false;
    EXPECT_THROW(fitGaussians(t, none), dermis::Error);

    FitTarget nan = t;
    nan.profile = [](const std::vector<double>& radii) {
        return std::vector<glm::dvec3>(radii.size(), glm::dvec3(std::nan("")));
    };
    EXPECT_THROW(fitGaussians(nan, {}), dermis::Error);
    FitTarget zero = t;
    zero.profile = [](const std::vector<double>& radii) {
        return std::vector<glm::dvec3>(radii.size(), glm::dvec3(0.0));
    };
    EXPECT_THROW(fitGaussians(zero, {}), dermis::Error);
    try {
        fitGaussians(t, FitOptions{.count = 13});
        FAIL();
    } catch (const dermis::Error& e) {
        EXPECT_NE(std::string(e.what()).find("count"), std::string::npos) << e.what();
    }
}
