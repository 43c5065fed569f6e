// Which profile terms carry light through thin parts, and how much (technique §6.2).
#include <gtest/gtest.h>

#include <cmath>

#include "dermis/physics/GaussianSum.h"
#include "dermis/physics/Transmission.h"

using namespace dermis::physics;

// technique §6.2's reference table: exp(−d²/(2v)) for the three widest book terms.
TEST(Transmission, FactorMatchesTheChaptersTable) {
    const double v[3] = {0.567, 1.99, 7.41};
    const double table[3][3] = {{0.414, 0.778, 0.935}, {0.0004, 0.104, 0.545}, {0.0, 0.002, 0.185}};
    const double d[3] = {1.0, 3.0, 5.0};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            EXPECT_NEAR(transmittedFactor(d[row], v[col]), table[row][col], 0.0006)
                << "d = " << d[row] << " mm, v = " << v[col];
    // The /2v form, not the transcription's /v: at d = 1 mm, v = 1.99 the latter is 0.605.
    EXPECT_NEAR(transmittedFactor(1.0, 1.99), std::exp(-1.0 / (2.0 * 1.99)), 1e-12);
}

// For the chapter's profile the rule picks exactly its three widest terms (i = 4, 5, 6).
TEST(Transmission, RuleSelectsTheChaptersTermsForTheBookProfile) {
    EXPECT_EQ(transmittingTerms(gpuGems3SkinProfile()), (std::vector<int>{3, 4, 5}));
}

TEST(Transmission, ThresholdSitsAtATenthThroughOneMillimetre) {
    const double vMin = 1.0 / (2.0 * std::log(10.0));  // 0.2171 mm²
    EXPECT_TRUE(carriesTransmission(vMin * 1.001));
    EXPECT_FALSE(carriesTransmission(vMin * 0.999));
    EXPECT_FALSE(carriesTransmission(0.0));
    // Any profile: a single wide term carries it, a single narrow one does not.
    GaussianSum wide{{{4.0, {1, 1, 1}}}}, narrow{{{0.05, {1, 1, 1}}}};
    EXPECT_EQ(transmittingTerms(wide), (std::vector<int>{0}));
    EXPECT_TRUE(transmittingTerms(narrow).empty());
}
