// Renderer::render re-runs the view-independent passes (shadow, irradiance, blur chain)
// only when the scene changed in something they read: a view-only change (camera, view,
// exposure, tone curve, output size, background) runs composite and output alone, and the
// image is still exactly what a fresh renderer of the edited scene renders.
#include <gtest/gtest.h>

#include "gpu/GpuFixture.h"

namespace dermis {
namespace {

using test::GpuTest;
using Invalidation = GpuTest;

nlohmann::json shadowedScene() {
    auto doc = test::flatPlaneScene(16, 32);
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    doc["lights"][0]["shadow"] = true;
    doc["lights"][0]["to_light"] = {0.3, 0.2, 1.0};
    doc["render"]["shadow_size"] = 64;
    return doc;
}

struct ViewEdit {
    const char* name;
    const char* key;  // JSON pointer
    nlohmann::json value;
    bool viewOnly;
};

class RenderInvalidation : public GpuTest, public ::testing::WithParamInterface<ViewEdit> {};

TEST_P(RenderInvalidation, RunsOnlyWhatTheEditNeeds) {
    const ViewEdit& e = GetParam();
    auto doc = shadowedScene();
    Renderer r(parseScene(doc, {}), library());
    PassTimer timer;
    r.render(&timer);
    EXPECT_EQ(timer.ran(),
              (std::vector<PassId>{PassId::Shadow, PassId::Irradiance, PassId::BlurChain,
                                   PassId::Composite, PassId::Output}));
    r.render(&timer);  // nothing changed
    EXPECT_EQ(timer.ran(), (std::vector<PassId>{PassId::Composite, PassId::Output}));

    doc[nlohmann::json::json_pointer(e.key)] = e.value;
    const Scene scene = parseScene(doc, {});
    const Scene before = r.scene();
    EXPECT_EQ(Renderer::isViewOnlyChange(before, scene), e.viewOnly);
    r.setScene(scene);
    r.render(&timer);
    EXPECT_EQ(timer.ran(PassId::Irradiance), !e.viewOnly);
    EXPECT_EQ(timer.ran(PassId::BlurChain), !e.viewOnly);
    EXPECT_EQ(timer.ran(PassId::Shadow), !e.viewOnly);
    EXPECT_TRUE(timer.ran(PassId::Output));

    Renderer fresh(scene, library());
    fresh.render();
    const Image8 a = r.readOutput8(), b = fresh.readOutput8();
    EXPECT_EQ(a.pixels, b.pixels) << "cached passes must give the fresh renderer's image";
    const ImageF ra = r.readRadiance(), rb = fresh.readRadiance();
    ASSERT_EQ(ra.pixels.size(), rb.pixels.size());
    for (size_t i = 0; i < ra.pixels.size(); ++i) ASSERT_FLOAT_EQ(ra.pixels[i], rb.pixels[i]) << i;
}

INSTANTIATE_TEST_SUITE_P(
    Edits, RenderInvalidation,
    ::testing::Values(ViewEdit{"camera_eye", "/camera/eye", {20, -10, 100}, true},
                      ViewEdit{"camera_target", "/camera/target", {5, 5, 0}, true},
                      ViewEdit{"ortho_height", "/camera/ortho_height", 80.0, true},
                      ViewEdit{"view_diffuse", "/render/view", "diffuse", true},
                      ViewEdit{"view_blur", "/render/view", "blur:1", true},
                      ViewEdit{"exposure", "/render/exposure", 1.0, true},
                      ViewEdit{"tonemap", "/render/tonemap", "aces", true},
                      ViewEdit{"size", "/render/width", 24, true},
                      ViewEdit{"light_direction", "/lights/0/to_light", {0, 0.3, 1}, false},
                      ViewEdit{"mix", "/materials/skin/mix", 0.8, false},
                      ViewEdit{"stretch_correction", "/render/stretch_correction", false, false},
                      ViewEdit{"ambient", "/ambient", {0.1, 0.1, 0.1}, false}),
    [](const auto& param) { return std::string(param.param.name); });

TEST_F(Invalidation, InvalidateForcesAFullFrame) {
    Renderer r(parseScene(shadowedScene(), {}), library());
    PassTimer timer;
    r.render(&timer);
    r.render(&timer);
    EXPECT_FALSE(timer.ran(PassId::Irradiance));
    r.invalidate();
    r.render(&timer);
    EXPECT_TRUE(timer.ran(PassId::Irradiance));
    EXPECT_TRUE(timer.ran(PassId::Shadow));
}

}  // namespace
}  // namespace dermis

namespace dermis {
namespace {

// The viewer's ring mode: times come back a few frames later without a wait (or, where
// timer queries read 0, from the CPU fallback), while ran() is always this frame's.
TEST_F(Invalidation, RingTimerReportsEveryPassOfAnEarlierFrame) {
    Renderer r(parseScene(shadowedScene(), {}), library());
    PassTimer timer(PassTimer::Mode::Ring);
    for (int i = 0; i < 2 * PassTimer::kRingFrames; ++i) {
        r.invalidate();
        r.render(&timer);
        EXPECT_EQ(timer.ran().size(), 5u) << "frame " << i;
    }
    glFinish();
    r.invalidate();
    r.render(&timer);
    ASSERT_EQ(timer.frame().size(), 5u);
    for (const auto& s : timer.frame()) EXPECT_GT(s.ms(), 0.0) << passName(s.pass);
    r.render(&timer);  // camera-only from here: the record says so at once
    EXPECT_EQ(timer.ran(), (std::vector<PassId>{PassId::Composite, PassId::Output}));
}

}  // namespace
}  // namespace dermis
