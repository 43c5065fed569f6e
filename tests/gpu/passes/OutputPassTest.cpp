// The output pass's encoding: sRGB of known linear values, and linear values written as is
// with render.gamma off.

#include <algorithm>

#include "dermis/physics/Srgb.h"
#include "gpu/CentreProbe.h"
#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using OutputEncoding = GpuTest;

using dermis::test::renderCentre;

TEST_F(OutputEncoding, SrgbEncodeOfKnownValues) {
    // Linear 0.5 → 188, 0.2140 → 128, 0.0031308 → 0.04045·255 ≈ 10 (IEC 61966-2-1).
    for (const auto& [linear, code] : std::vector<std::pair<float, int>>{
             {0.5f, 188}, {0.214041f, 128}, {0.0031308f, 10}, {1.0f, 255}}) {
        auto doc = test::flatPlaneScene(8, 64);
        doc["materials"]["skin"]["albedo"] = {linear, linear, linear};
        const auto p = renderCentre(doc, library());
        EXPECT_NEAR(p.png.x, code, 1) << "linear " << linear;
    }
}

TEST_F(OutputEncoding, GammaOffWritesLinearValuesUnencoded) {
    auto doc = test::flatPlaneScene(8, 64);
    doc["render"]["gamma"] = false;
    const auto p = renderCentre(doc, library());
    EXPECT_NEAR(p.png.x, 128, 1);  // 0.5 written as is (the talk's "no gamma" look)
}
