// The volume medium: the measured presets as σa, σs with g = 0, a scene's medium key, the
// boundary's diffuse transmittance, and the refusals.
#include <gtest/gtest.h>

#include "dermis/base/Error.h"
#include "dermis/physics/Dipole.h"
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

TEST(VolumeMedium, SceneMediumReadsItsPresetOrItsCoefficients) {
    MediumDesc preset;
    preset.preset = "skin1";
    EXPECT_DOUBLE_EQ(volumeMedium(preset, "m").sigmaSPerMm.g, 0.88);
    MediumDesc own;
    own.sigmaAPerMm = {0.1f, 0.2f, 0.3f};
    own.sigmaSPerMm = {2.0f, 3.0f, 4.0f};
    own.g = 0.8f;
    own.ior = 1.0f;
    const VolumeMedium m = volumeMedium(own, "m");
    EXPECT_DOUBLE_EQ(m.sigmaAPerMm.b, double(0.3f));
    EXPECT_DOUBLE_EQ(m.g, double(0.8f));
    EXPECT_DOUBLE_EQ(m.ior, 1.0);
    own.g = 1.0f;
    EXPECT_NE(test::thrownMessage([&] {
                  volumeMedium(own, "materials.skin.medium");
              }).find("materials.skin.medium: g"),
              std::string::npos);
}

// c = 2∫(1 − F)μ dμ from inside is the share of diffuse light that leaves: by reciprocity
// (1 − F_dr,outside)/η² = 1 − F_dr,inside, which Jensen et al. 2001's fit of the diffuse
// Fresnel reflectance approximates within 0.01.
TEST(VolumeMedium, DiffuseTransmittanceFromInsideIsOneMinusTheDiffuseFresnel) {
    EXPECT_DOUBLE_EQ(diffuseTransmittanceFromInside(1.0), 1.0);
    for (double eta : {1.2, 1.3, 1.4, 1.5}) {
        const double c = diffuseTransmittanceFromInside(eta);
        EXPECT_NEAR(c, 1.0 - physics::diffuseFresnelReflectance(eta), 0.01) << eta;
        EXPECT_LT(c, 1.0 / (eta * eta)) << eta;  // no more than what refraction lets out
    }
    EXPECT_NEAR(diffuseTransmittanceFromInside(1.4), 0.471015, 1e-5);
}
