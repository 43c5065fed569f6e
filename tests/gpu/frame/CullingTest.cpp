// Texture-space culling and LOD (docs/architecture.md "Culling and LOD"):
//  - culled and LOD renders of the head stay within the golden tolerance of the full
//    render, from the default view and from the side at a quarter of the screen height,
//    while shading a fraction of the texels at a fraction of the resolution;
//  - a camera-only frame runs no UV-space pass while the levels hold what it reads, and
//    computes the union when it does not.
// The diffusion physics at every LOD is EdgeResponse (gpu/passes/BlurChainPassTest.cpp); the
// culling's reach and tile radii (CPU) are unit/render/UvLayoutTest.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "dermis/scene/SceneLoader.h"
#include "gpu/GpuFixture.h"

namespace dermis {
namespace {

using test::GpuTest;
using Culling = GpuTest;

// ---- renders ----------------------------------------------------------------------

struct Comparison {
    int maxAbs = 0;
    double beyond6 = 0.0;  // fraction of pixels with a channel more than 6 codes off
};

Comparison compare(const Image8& a, const Image8& b) {
    Comparison c;
    EXPECT_EQ(a.pixels.size(), b.pixels.size());
    const size_t n = size_t(a.width) * a.height;
    size_t beyond = 0;
    for (size_t i = 0; i < n && i * a.channels < b.pixels.size(); ++i) {
        int worst = 0;
        for (int ch = 0; ch < 3; ++ch)
            worst = std::max(worst, std::abs(int(a.pixels[i * a.channels + ch]) -
                                             int(b.pixels[i * b.channels + ch])));
        c.maxAbs = std::max(c.maxAbs, worst);
        beyond += worst > 6;
    }
    c.beyond6 = double(beyond) / double(n);
    return c;
}

class CullingHead : public GpuTest {
protected:
    void SetUp() override {
        if (!test::findAssetDir("lee-perry-smith/LeePerrySmith.glb"))
            GTEST_SKIP() << "demo assets not found on DERMIS_ASSET_PATH";
    }
    static Scene head(std::vector<std::string> overrides) {
        // The golden test's sizes (tests/golden: head_default).
        std::vector<std::string> all = {"render.width=256", "render.height=256",
                                        "render.irradiance_size=512", "render.shadow_size=512"};
        all.insert(all.end(), overrides.begin(), overrides.end());
        return loadScene(std::filesystem::path(DERMIS_SOURCE_DIR) / "scenes/head.json", all);
    }
    struct Result {
        Image8 image;
        Renderer::CullStats stats;
    };
    Result render(const Scene& scene) {
        Renderer r(scene, library());
        r.render();
        return {r.readOutput8(), r.cullStats(0)};
    }
    // The head with culling and LOD on against the same view with both off, measured with
    // the golden metric and printed under `what`.
    struct Against {
        Comparison diff;
        Renderer::CullStats culled, full;
    };
    Against againstFullRender(const std::vector<std::string>& view, const char* what) {
        std::vector<std::string> off = view;
        off.insert(off.end(), {"render.culling=false", "render.lod=false"});
        const Result full = render(head(off));
        const Result culled = render(head(view));
        const Against a{compare(culled.image, full.image), culled.stats, full.stats};
        std::printf(
            "[ measure  ] head %s: LOD %d², %.1f %% of the covered texels shaded; max |Δ| %d "
            "codes, %.4f %% of pixels beyond 6\n",
            what, a.culled.lodSizeTexels, 100.0 * a.culled.shadedFraction, a.diff.maxAbs,
            100.0 * a.diff.beyond6);
        return a;
    }
};

TEST_F(CullingHead, DefaultViewMatchesTheFullRender) {
    const Against a = againstFullRender({}, "default view");
    EXPECT_EQ(a.full.shadedFraction, 1.0);
    EXPECT_LT(a.culled.shadedFraction, 0.9) << "the back of the head is not shaded";
    EXPECT_LE(a.diff.beyond6, 0.002) << "the golden tolerance (tests/golden/tolerances.json)";
}

// The case culling and LOD are for: the head from the side at a quarter of the screen height
// (bench/run's side-far view).
TEST_F(CullingHead, SmallSideViewMatchesTheFullRender) {
    const Against a =
        againstFullRender({"camera.eye=[60.58, -0.15, -0.37]"}, "side view, quarter height");
    EXPECT_LE(a.culled.lodSizeTexels, 256) << "a quarter of the screen needs ≤ half the texels";
    // The texels shaded and blurred, against the full render's 512².
    const double work =
        a.culled.shadedFraction * a.culled.lodSizeTexels * a.culled.lodSizeTexels / (512.0 * 512.0);
    EXPECT_LT(work, 0.25);
    EXPECT_LE(a.diff.beyond6, 0.002) << "the golden tolerance (tests/golden/tolerances.json)";
}

// The sphere (its UV seam runs along a meridian and its poles pinch the charts) culled
// against unculled, in every seam mode: "mask" takes the blur chain's interior split, the
// others the unmasked kernel, "dilate" also pushes the irradiance past the charts. At 600
// texels in 128 tiles of 5 (the last 8 tiles lie past the edge) the marks, the dilation and
// the stencil must number the tiles alike, or visible texels go unshaded.
class CulledSphere : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(CulledSphere, MatchesTheFullRenderAtAnUnevenTileSize) {
    auto sphere = [&](bool cull) {
        Scene scene =
            loadScene(std::filesystem::path(DERMIS_SOURCE_DIR) / "scenes/procedural.json",
                      {"render.width=96", "render.height=96", "render.irradiance_size=600",
                       "render.lod=false", std::string("render.seams=\"") + GetParam() + "\"",
                       cull ? "render.culling=true" : "render.culling=false"});
        Renderer r(scene, library());
        r.render();
        EXPECT_EQ(r.uvTargets(0)->cull.tilesPerSide, 128);
        EXPECT_EQ(r.uvTargets(0)->cull.tileTexels, 5);
        return std::make_pair(r.readOutput8(), r.cullStats(0).shadedFraction);
    };
    const auto [culled, shaded] = sphere(true);
    const auto [full, all] = sphere(false);
    const Comparison c = compare(culled, full);
    std::printf("[ measure  ] sphere, seams %s: %.1f %% shaded, max |Δ| %d codes\n", GetParam(),
                100.0 * shaded, c.maxAbs);
    EXPECT_LT(shaded, 0.9);
    EXPECT_EQ(all, 1.0);
    EXPECT_LE(c.maxAbs, 2) << "culling leaves every texel the view reads as it was";
}

INSTANTIATE_TEST_SUITE_P(Seams, CulledSphere,
                         ::testing::Values("mask", "dilate", "clear-color", "none"),
                         [](const auto& p) {
                             std::string n = p.param;
                             for (char& ch : n)
                                 if (ch == '-') ch = '_';
                             return n;
                         });

// The LOD's edges: a camera inside the bounds and an orthographic camera far out; an
// irradiance size whose halving falls below 128 has one level only.
TEST_F(Culling, LodChoiceAtItsEdges) {
    const auto scenes = std::filesystem::path(DERMIS_SOURCE_DIR) / "scenes/procedural.json";
    Scene scene = loadScene(scenes, {"render.width=64", "render.height=64",
                                     "render.irradiance_size=1024", "render.culling=false"});
    Renderer r(scene, library());
    ASSERT_EQ(r.uvLods(0).size(), 4u) << "1024², 512², 256², 128²";
    auto lodFor = [&](const CameraDesc& cam) { return r.chooseLod(0, cam); };
    CameraDesc inside = scene.camera;
    inside.eye = {0.0f, 0.0f, 10.0f};  // within the sphere's 50-unit radius
    EXPECT_EQ(lodFor(inside), 0);
    CameraDesc far = scene.camera;
    far.eye = {0.0f, 0.0f, 50000.0f};
    EXPECT_EQ(lodFor(far), 3) << "a speck on screen takes the coarsest level";
    CameraDesc ortho = scene.camera;
    ortho.projection = Projection::Orthographic;
    ortho.orthoHeight = 1e-3f;  // a few texels of the sphere fill the view
    EXPECT_EQ(lodFor(ortho), 0);
    ortho.orthoHeight = 1e6f;
    EXPECT_EQ(lodFor(ortho), 3);

    Scene small =
        loadScene(scenes, {"render.width=64", "render.height=64", "render.irradiance_size=255"});
    Renderer one(small, library());
    EXPECT_EQ(one.uvLods(0).size(), 1u) << "255 / 2 < 128: no halving";
    one.render();
    EXPECT_EQ(one.cullStats(0).lodSizeTexels, 255);
}

TEST_F(Culling, CameraOnlyFramesRunUvPassesOnlyForTilesNotYetComputed) {
    Scene scene = loadScene(
        std::filesystem::path(DERMIS_SOURCE_DIR) / "scenes/procedural.json",
        {"render.width=64", "render.height=64", "render.irradiance_size=128", "render.lod=false"});
    Renderer r(scene, library());
    PassTimer timer;
    r.render(&timer);
    EXPECT_TRUE(timer.ran(PassId::Irradiance));
    const double first = r.cullStats(0).shadedFraction;
    EXPECT_LT(first, 0.9) << "the far side of the sphere is culled";
    auto orbit = [&](double degrees) {
        Scene s = r.scene();
        const double a = glm::radians(degrees);
        const glm::vec3 e = s.camera.eye;
        s.camera.eye = {float(e.x * std::cos(a) + e.z * std::sin(a)), e.y,
                        float(-e.x * std::sin(a) + e.z * std::cos(a))};
        r.setScene(s);
        r.render(&timer);
    };
    orbit(1.0);  // within the margin: nothing new to compute
    EXPECT_FALSE(timer.ran(PassId::Irradiance));
    EXPECT_FALSE(timer.ran(PassId::BlurChain));
    EXPECT_TRUE(timer.ran(PassId::Visibility));
    EXPECT_TRUE(timer.ran(PassId::Composite));
    orbit(150.0);  // the far side comes into view: the union is computed
    EXPECT_TRUE(timer.ran(PassId::Irradiance));
    EXPECT_GT(r.cullStats(0).shadedFraction, first);
    orbit(-151.0);  // back where it started: every tile it reads is computed
    EXPECT_FALSE(timer.ran(PassId::Irradiance));
    // And the image is the fresh renderer's, within the golden tolerance.
    Renderer fresh(r.scene(), library());
    fresh.render();
    const Comparison c = compare(r.readOutput8(), fresh.readOutput8());
    EXPECT_LE(c.beyond6, 0.002);
    EXPECT_LE(c.maxAbs, 6);
}

}  // namespace
}  // namespace dermis
