// The output colour contract: a flat, fully lit surface of linear albedo a, lit
// head-on by a directional light of intensity I, specular off: EXR pixel = a·I, PNG pixel
// = sRGB(a·I). Checked for the dry baseline and through the whole diffusion chain (whose
// weights are normalised to white, so a uniform field must come back unchanged).
#include <algorithm>

#include "dermis/physics/Srgb.h"
#include "gpu/CentreProbe.h"
#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;

using dermis::test::renderCentre;

class ColourContract : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(ColourContract, FlatLitSurfaceGivesAlbedoTimesIntensity) {
    const std::string profile = GetParam();
    for (const auto& [a, intensity] : std::vector<std::pair<glm::vec3, float>>{
             {{0.5f, 0.5f, 0.5f}, 1.0f}, {{0.8f, 0.4f, 0.2f}, 0.75f}, {{0.1f, 0.3f, 0.9f}, 2.0f}}) {
        auto doc = test::flatPlaneScene(32, 64);
        doc["materials"]["skin"]["albedo"] = {a.r, a.g, a.b};
        doc["materials"]["skin"]["profile"] = profile;
        doc["lights"][0]["intensity"] = intensity;
        const auto p = renderCentre(doc, library());
        for (int c = 0; c < 3; ++c) {
            const float expected = a[c] * intensity;
            // RGBA16F holds 11 significant bits: relative error ≤ 2^-11 ≈ 5e-4, plus the
            // diffusion chain's fp16 sums (≤ 6 levels).
            EXPECT_NEAR(p.radiance[c], expected, 2e-3f * std::max(expected, 1.0f))
                << profile << " channel " << c;
            // PNG: the sRGB encoding of a·I, clamped to [0, 1]; ±1 code for GPU rounding.
            EXPECT_NEAR(p.png[c], physics::encodeSrgb8(expected), 1) << profile << " channel " << c;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Profiles, ColourContract,
                         ::testing::Values("none", "gpu-gems-3", "gdc-2007"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                             std::string n = param.param;
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });
