#include <gtest/gtest.h>

#include "dermis/scene/Suggest.h"

using dermis::closestMatch;
using dermis::editDistance;

TEST(EditDistance, CountsEditsAndAdjacentSwaps) {
    EXPECT_EQ(editDistance("", ""), 0u);
    EXPECT_EQ(editDistance("abc", ""), 3u);
    EXPECT_EQ(editDistance("irradiance_sise", "irradiance_size"), 1u);  // substitution
    EXPECT_EQ(editDistance("albdeo", "albedo"), 1u);                    // adjacent swap
    EXPECT_EQ(editDistance("colour", "color"), 1u);                     // deletion
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

TEST(ClosestMatch, SuggestsOnlyWhenClose) {
    const std::vector<std::string> keys{"width", "height", "irradiance_size", "shadow_size"};
    EXPECT_EQ(closestMatch("irradiance_sise", keys), "irradiance_size");
    EXPECT_EQ(closestMatch("Width", keys), "width");  // case-insensitive
    EXPECT_EQ(closestMatch("hieght", keys), "height");
    EXPECT_EQ(closestMatch("banana", keys), "");
    EXPECT_EQ(closestMatch("x", {"r", "g", "b"}), "");  // a one-letter replacement is no typo
    EXPECT_EQ(closestMatch(std::string(200, 'a'), keys), "");
}

TEST(ClosestMatch, FallsBackToPrefix) {
    EXPECT_EQ(closestMatch("fov", {"eye", "fov_y_deg", "up"}), "fov_y_deg");
    EXPECT_EQ(closestMatch("rotate", {"translate", "rotate_deg", "scale"}), "rotate_deg");
    EXPECT_EQ(closestMatch("fo", {"fov_y_deg"}), "");  // too short to be a prefix guess
}
