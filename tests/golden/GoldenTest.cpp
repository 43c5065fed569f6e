// Golden renders (docs/architecture.md §Tests): small renders of real scenes compared with stored
// references under the tolerances in tolerances.json, each with its reason. On failure
// the actual and the diff images are written and their paths printed.
// Regenerate with scripts/update-goldens (DERMIS_UPDATE_GOLDENS=1).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "dermis/io/image/ImageFile.h"
#include "dermis/platform/GlContext.h"
#include "dermis/render/Renderer.h"
#include "dermis/scene/SceneLoader.h"
#include "support/TestSupport.h"

using namespace dermis;

namespace {

const std::filesystem::path kGoldenDir =
    std::filesystem::path(DERMIS_SOURCE_DIR) / "tests" / "golden";

struct GoldenCase {
    const char* name;
    const char* scene;  // relative to the source tree
    std::vector<std::string> overrides;
    bool needsAssets = true;  // false: renders on a clone without the demo assets
};

struct Comparison {
    int maxAbs = 0;
    double failFraction = 0.0;
    Image8 diff;
};

Comparison compare(const Image8& actual, const Image8& expected, int tolerance) {
    Comparison c;
    c.diff = {actual.width, actual.height, 3,
              std::vector<uint8_t>(size_t(actual.width) * actual.height * 3, 0)};
    size_t failing = 0;
    const size_t n = size_t(actual.width) * actual.height;
    for (size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (int ch = 0; ch < 3; ++ch)
            worst = std::max(
                worst, std::abs(int(actual.pixels[i * 4 + ch]) - int(expected.pixels[i * 4 + ch])));
        c.maxAbs = std::max(c.maxAbs, worst);
        if (worst > tolerance) ++failing;
        // Diff image: grey where equal, red scaled ×16 where different, full red beyond tolerance.
        const uint8_t v = static_cast<uint8_t>(std::min(255, worst * 16));
        c.diff.pixels[i * 3 + 0] = worst > tolerance ? 255 : v;
        c.diff.pixels[i * 3 + 1] = static_cast<uint8_t>(expected.pixels[i * 4 + 1] / 4);
        c.diff.pixels[i * 3 + 2] = static_cast<uint8_t>(expected.pixels[i * 4 + 2] / 4);
    }
    c.failFraction = double(failing) / double(n);
    return c;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {
protected:
    static void SetUpTestSuite() {
        if (!sContext) sContext = platform::createHeadlessContext();
    }
    static inline std::unique_ptr<platform::GlContext> sContext;
};

}  // namespace

TEST_P(Golden, MatchesReference) {
    const GoldenCase& c = GetParam();
    if (c.needsAssets && !test::findAssetDir("lee-perry-smith/LeePerrySmith.glb"))
        GTEST_SKIP() << "demo assets not found on DERMIS_ASSET_PATH (set it to ../shared/assets or "
                        "run scripts/fetch-assets)";
    sContext->makeCurrent();
    Scene scene = loadScene(std::filesystem::path(DERMIS_SOURCE_DIR) / c.scene, c.overrides);
    gl::ShaderLibrary library;
    Renderer renderer(scene, library);
    renderer.render();
    const Image8 actual = renderer.readOutput8();

    const auto reference = kGoldenDir / "references" / (std::string(c.name) + ".png");
    if (std::getenv("DERMIS_UPDATE_GOLDENS")) {
        io::writePng(reference, actual);
        GTEST_SKIP() << "reference written: " << reference;
    }
    ASSERT_TRUE(std::filesystem::exists(reference))
        << reference << " is missing; run scripts/update-goldens";
    const Image8 expected = io::loadImage8(reference, 4);
    ASSERT_EQ(expected.width, actual.width);
    ASSERT_EQ(expected.height, actual.height);

    std::ifstream tolIn(kGoldenDir / "tolerances.json");
    const nlohmann::json tolerances = nlohmann::json::parse(tolIn);
    ASSERT_TRUE(tolerances.contains(c.name))
        << "no tolerance for " << c.name << " in tolerances.json";
    const auto& tol = tolerances[c.name];
    const Comparison cmp = compare(actual, expected, tol["max_abs"].get<int>());
    std::printf("[ measure  ] %s: max |Δ| = %d codes, %.4f %% of pixels beyond %d\n", c.name,
                cmp.maxAbs, 100.0 * cmp.failFraction, tol["max_abs"].get<int>());
    if (cmp.failFraction > tol["fail_fraction"].get<double>()) {
        const auto out = test::scratchDir(std::string("golden_") + c.name);
        io::writePng(out / "actual.png", actual);
        io::writePng(out / "diff.png", cmp.diff);
        ADD_FAILURE() << c.name << ": " << 100.0 * cmp.failFraction
                      << " % of pixels differ by more than " << tol["max_abs"] << " codes (allowed "
                      << 100.0 * tol["fail_fraction"].get<double>() << " %; "
                      << tol["why"].get<std::string>() << ")\n  reference: " << reference
                      << "\n  actual:    " << (out / "actual.png")
                      << "\n  diff:      " << (out / "diff.png");
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Golden,
    ::testing::Values(
        GoldenCase{"head_default",
                   "scenes/head.json",
                   {"render.width=256", "render.height=256", "render.irradiance_size=512",
                    "render.shadow_size=512"}},
        GoldenCase{"head_profile_none",
                   "scenes/head.json",
                   {"render.width=256", "render.height=256", "render.irradiance_size=512",
                    "render.shadow_size=512", "materials.skin.profile=none"}},
        GoldenCase{"head_irradiance",
                   "scenes/head.json",
                   {"render.width=256", "render.height=256", "render.irradiance_size=256",
                    "render.shadow_size=512", "render.view=irradiance"}},
        // The whole pipeline (shadows, stretch, the blur chain, KSK, output) on the built-in
        // procedural scene, which needs no assets: the end-to-end check of a bare clone.
        GoldenCase{"procedural_default",
                   "scenes/procedural.json",
                   {"render.width=192", "render.height=192", "render.irradiance_size=256",
                    "render.shadow_size=512"},
                   false}),
    [](const auto& param) { return std::string(param.param.name); });
