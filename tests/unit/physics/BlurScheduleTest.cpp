#include <gtest/gtest.h>

#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/physics/BlurSchedule.h"

using namespace dermis::physics;

TEST(BlurSchedule, BookLadderNeedsOnePassPerLevel) {
    // 512 texels over 100 mm: the book's ladder already stays within 2× per step.
    const auto plan = planLevels(gpuGems3SkinProfile(), 0.0064);
    const auto passes = scheduleBlurPasses(plan, 5.12);
    ASSERT_EQ(passes.size(), plan.steps.size() - 1);
    for (size_t i = 0; i < passes.size(); ++i) {
        EXPECT_TRUE(passes[i].firstOfLevel);
        EXPECT_NEAR(passes[i].deltaSigmaMm, plan.steps[i + 1].deltaSigmaMm, 1e-12);
    }
}

TEST(BlurSchedule, WideSingleGaussianIsSplitAndVariancesAdd) {
    GaussianSum single{{{4.0, {1.0, 1.0, 1.0}}}};
    const auto plan = planLevels(single, 0.0);
    const auto passes = scheduleBlurPasses(plan, 5.0);
    ASSERT_GT(passes.size(), 2u);
    double variance = 0.0;
    double reached = 1.0 / (12.0 * 25.0);
    for (size_t i = 0; i < passes.size(); ++i) {
        EXPECT_EQ(passes[i].level, 1);
        EXPECT_EQ(passes[i].firstOfLevel, i == 0);
        // Each pass at most 2× the width reached so far (or 1.5 texels).
        EXPECT_LE(passes[i].deltaSigmaMm, std::max(1.5 / 5.0, 2.0 * std::sqrt(reached)) + 1e-12);
        variance += passes[i].deltaSigmaMm * passes[i].deltaSigmaMm;
        reached += passes[i].deltaSigmaMm * passes[i].deltaSigmaMm;
    }
    EXPECT_NEAR(variance, 4.0, 1e-9);
}

TEST(BlurSchedule, RejectsNonPositiveDensity) {
    EXPECT_THROW(scheduleBlurPasses(planLevels(gpuGems3SkinProfile(), 0.0), 0.0), dermis::Error);
}
