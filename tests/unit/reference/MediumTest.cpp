// The volume medium: the measured presets as σa, σs with g = 0, and its refusals.
#include <gtest/gtest.h>

#include "dermis/base/Error.h"
#include "dermis/reference/Medium.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::reference;

TEST(VolumeMedium, PresetsKeepTheirReducedCoefficientsAndEta) {
    const VolumeMedium skin1 = mediumFromPreset("skin1");
    EXPECT_DOUBLE_EQ(skin1.sigmaAPerMm.r, 0.032);
    EXPECT_DOUBLE_EQ(skin1.sigmaSPerMm.b, 1.01);
    EXPECT_DOUBLE_EQ(skin1.g, 0.0);
    EXPECT_DOUBLE_EQ(skin1.ior, 1.3);
    const ChannelMedium red = skin1.channel(0);
    EXPECT_DOUBLE_EQ(red.sigmaTPerMm, 0.032 + 0.74);
    EXPECT_DOUBLE_EQ(red.albedo, 0.74 / (0.032 + 0.74));
    EXPECT_DOUBLE_EQ(mediumFromPreset("MARBLE-notebook").ior, 1.5);
    EXPECT_NO_THROW(skin1.validate("skin1"));
}

TEST(VolumeMedium, RefusesWhatAWalkCannotTake) {
    const auto message = [](auto&& f) { return test::thrownMessage(f); };
    EXPECT_NE(message([] { mediumFromPreset("skin9"); }).find("skin1"), std::string::npos);
    EXPECT_NE(message([] { mediumFromPreset("skin3"); }).find("layered"), std::string::npos);
    VolumeMedium m = mediumFromPreset("skin2");
    m.g = 1.0;
    EXPECT_NE(
        message([&] { m.validate("materials.face.medium"); }).find("materials.face.medium: g"),
        std::string::npos);
    m.g = 0.0;
    m.ior = 0.9;
    EXPECT_NE(message([&] { m.validate("x"); }).find("ior"), std::string::npos);
    m.ior = 1.4;
    m.sigmaAPerMm = {0.0, 0.1, 0.1};
    m.sigmaSPerMm = {0.0, 1.0, 1.0};
    EXPECT_NE(message([&] { m.validate("x"); }).find("red"), std::string::npos);
    m.sigmaSPerMm.r = -1.0;
    EXPECT_NE(message([&] { m.validate("x"); }).find("sigma_s_per_mm (red)"), std::string::npos);
}
