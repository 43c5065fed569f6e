#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dermis/physics/GaussianSum.h"

using namespace dermis::physics;

TEST(GaussianSum, BookTableChannelsSumToOne) {
    const auto rd = gpuGems3SkinProfile().totalReflectance();
    EXPECT_NEAR(rd.x, 1.0, 1e-9);
    EXPECT_NEAR(rd.y, 1.0, 1e-9);
    EXPECT_NEAR(rd.z, 1.0, 1e-9);
}

TEST(GaussianSum, GaussianHasUnitRadialIntegral) {
    // ∫ 2πr G(v, r) dr = 1 (technique §2.5), by the midpoint rule out to 12σ.
    for (double v : {0.0064, 0.187, 7.41}) {
        const double sigma = std::sqrt(v), dr = sigma / 2000.0;
        double sum = 0.0;
        for (double r = dr / 2; r < 12 * sigma; r += dr)
            sum += 2 * std::numbers::pi * r * GaussianSum::gaussian(v, r) * dr;
        EXPECT_NEAR(sum, 1.0, 1e-6) << "v = " << v;
    }
}

TEST(GaussianSum, TalkWidthsAreStandardDeviations) {
    const auto talk = gdc2007SkinProfile();
    const auto book = gpuGems3SkinProfile();
    for (size_t i = 1; i < 6; ++i)
        EXPECT_NEAR(std::sqrt(talk.terms[i].varianceMm2), std::sqrt(book.terms[i].varianceMm2),
                    0.002);
}

TEST(GaussianSum, NormalizeToWhiteKeepsZeroChannels) {
    GaussianSum s{{{1.0, {2.0, 0.0, 1.0}}, {2.0, {2.0, 0.0, 3.0}}}};
    auto n = s.normalizedToWhite();
    EXPECT_DOUBLE_EQ(n.terms[0].weightsRgb.x, 0.5);
    EXPECT_DOUBLE_EQ(n.terms[1].weightsRgb.y, 0.0);
    EXPECT_DOUBLE_EQ(n.terms[1].weightsRgb.z, 0.75);
}
