// The output pass's encoding: sRGB of known linear values, and linear values written as is
// with render.gamma off.

#include <algorithm>

#include "dermis/physics/Srgb.h"
#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using OutputEncoding = GpuTest;

namespace {
struct Probe {
    glm::vec3 radiance;
    glm::ivec3 png;
};
Probe renderCentre(const nlohmann::json& doc, gl::ShaderLibrary& lib) {
    Scene scene = parseScene(doc, {});
    Renderer r(scene, lib);
    r.render();
    const ImageF hdr = r.readRadiance();
    const Image8 png = r.readOutput8();
    const size_t i = (size_t(hdr.height / 2) * hdr.width + hdr.width / 2) * 4;
    return {{hdr.pixels[i], hdr.pixels[i + 1], hdr.pixels[i + 2]},
            {png.pixels[i], png.pixels[i + 1], png.pixels[i + 2]}};
}
}  // namespace

TEST_F(OutputEncoding, SrgbEncodeOfKnownValues) {
    // Linear 0.5 → 188, 0.2140 → 128, 0.0031308 → 0.04045·255 ≈ 10 (IEC 61966-2-1).
    for (const auto& [linear, code] : std::vector<std::pair<float, int>>{
             {0.5f, 188}, {0.214041f, 128}, {0.0031308f, 10}, {1.0f, 255}}) {
        auto doc = test::flatPlaneScene(8, 64);
        doc["materials"]["skin"]["albedo"] = {linear, linear, linear};
        const Probe p = renderCentre(doc, library());
        EXPECT_NEAR(p.png.x, code, 1) << "linear " << linear;
    }
}

TEST_F(OutputEncoding, GammaOffWritesLinearValuesUnencoded) {
    auto doc = test::flatPlaneScene(8, 64);
    doc["render"]["gamma"] = false;
    const Probe p = renderCentre(doc, library());
    EXPECT_NEAR(p.png.x, 128, 1);  // 0.5 written as is (the talk's "no gamma" look)
}
