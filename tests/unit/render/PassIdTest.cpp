// The frame's pass identities: every pass once, in the frame's order, under the names that
// `dermis bench` JSON, the viewer's stats and the debug groups use (a renamed pass would
// break every bench file and plot that names it).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "dermis/render/PassId.h"

using namespace dermis;

TEST(PassId, EveryPassOnceUnderItsBenchName) {
    std::vector<std::string> names;
    for (const PassId pass : kPassIds) names.emplace_back(passName(pass));
    EXPECT_EQ(names, (std::vector<std::string>{"deform", "stretch", "shadow", "visibility",
                                               "irradiance", "blur chain", "composite", "output"}));
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
    // Listed only when they ran: the passes some frames skip outright.
    std::vector<std::string> occasional;
    for (const PassId pass : kPassIds)
        if (passIsOccasional(pass)) occasional.emplace_back(passName(pass));
    EXPECT_EQ(occasional, (std::vector<std::string>{"deform", "stretch", "visibility"}));
}
