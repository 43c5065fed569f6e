#include <gtest/gtest.h>

#include "dermis/base/Error.h"
#include "dermis/physics/Dipole.h"
#include "dermis/physics/Layered.h"
#include "dermis/physics/MaterialPresets.h"

using namespace dermis::physics;

TEST(MaterialPresets, JensenValuesAsPublished) {
    // Jensen et al. 2001 table, as quoted in the issue.
    const MaterialPreset* skin1 = findMaterialPreset("skin1");
    ASSERT_NE(skin1, nullptr);
    EXPECT_EQ(skin1->medium.sigmaSPrimePerMm, glm::dvec3(0.74, 0.88, 1.01));
    EXPECT_EQ(skin1->medium.sigmaAPerMm, glm::dvec3(0.032, 0.17, 0.48));
    EXPECT_EQ(skin1->medium.eta, 1.3);
    const MaterialPreset* skin2 = findMaterialPreset("SKIN2");  // case-insensitive
    ASSERT_NE(skin2, nullptr);
    EXPECT_EQ(skin2->medium.sigmaSPrimePerMm, glm::dvec3(1.09, 1.59, 1.79));
    EXPECT_EQ(skin2->medium.sigmaAPerMm, glm::dvec3(0.013, 0.070, 0.145));
    const MaterialPreset* marble = findMaterialPreset("marble");
    ASSERT_NE(marble, nullptr);
    EXPECT_EQ(marble->medium.sigmaSPrimePerMm, glm::dvec3(2.19, 2.62, 3.00));
    EXPECT_EQ(marble->medium.sigmaAPerMm, glm::dvec3(0.0021, 0.0041, 0.0071));
    EXPECT_EQ(findMaterialPreset("marble-notebook")->medium.eta, 1.5);
    EXPECT_EQ(findMaterialPreset("velvet"), nullptr);
}

TEST(MaterialPresets, EveryPresetBuildsAPlausibleProfile) {
    for (const MaterialPreset& p : materialPresets()) {
        glm::dvec3 rd;
        if (p.model == ProfileModel::Layers)
            rd = LayeredProfile(p.layers, {}, p.name).totalReflectance();
        else
            rd = DipoleRgb(p.medium, p.name).totalReflectance();
        for (int c = 0; c < 3; ++c) {
            EXPECT_GT(rd[c], 0.0) << p.name;
            EXPECT_LT(rd[c], 1.0) << p.name;
        }
        EXPECT_FALSE(p.source.empty()) << p.name;
    }
    // Jensen's skin1 R_d = (0.44, 0.22, 0.13) in his table; the corrected dipole with
    // η = 1.3 gives close values.
    const glm::dvec3 skin1 = DipoleRgb(findMaterialPreset("skin1")->medium).totalReflectance();
    EXPECT_NEAR(skin1.x, 0.44, 0.03);
    EXPECT_NEAR(skin1.y, 0.22, 0.03);
    EXPECT_NEAR(skin1.z, 0.13, 0.03);
}

TEST(MaterialPresets, SkinEpidermisMatchesTheTalksScatteringDistance) {
    // technique §1.1: the talk quotes a red distance between scattering events of 0.02083 mm.
    // With Henyey–Greenstein g ≈ 0.9 for skin, σs = σs′/(1 − g): the preset's epidermis
    // red σs′ gives 1/σs within 1 %.
    const std::vector<Layer> skin = threeLayerSkin();
    ASSERT_EQ(skin.size(), 3u);
    const double sigmaS = skin[0].medium.sigmaSPrimePerMm.x / (1.0 - 0.9);
    EXPECT_NEAR(1.0 / sigmaS, 0.02083, 0.01 * 0.02083);
    EXPECT_EQ(skin[0].thicknessMm, 0.25);
    EXPECT_EQ(skin[2].thicknessMm, kSemiInfinite);
    // More blood in the deep dermis: it absorbs more green than the upper dermis.
    EXPECT_GT(skin[2].medium.sigmaAPerMm.y, skin[1].medium.sigmaAPerMm.y);
    EXPECT_THROW(threeLayerSkin(SkinChromophores{.melaninFraction = 1.5}), dermis::Error);
}
