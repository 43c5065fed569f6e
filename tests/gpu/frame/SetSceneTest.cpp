// Renderer::setScene: each of its paths renders what a fresh renderer of the edited scene
// renders, a failed setScene keeps the previous scene, and what a frame would find wrong
// (views beyond the profile's levels, a mesh covering no texel, UV targets beyond the
// memory budget) is refused when the scene is set, never mid-frame.

#include <fstream>

#include "dermis/base/Error.h"
#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using SetScene = GpuTest;

// Renderer::setScene re-uploads or reallocates only what changed; each path must render
// what a renderer built from the edited scene renders, and must not rebuild more than it needs.
struct SceneEdit {
    const char* name;
    const char* key;  // JSON pointer into the scene document
    nlohmann::json value;
    bool keepsUvTargets;  // the UV targets (and so the stretch chain) survive the edit
    bool keepsScreenTargets;
};

class SetScenePath : public GpuTest, public ::testing::WithParamInterface<SceneEdit> {};

TEST_P(SetScenePath, MatchesAFreshRenderer) {
    const SceneEdit& e = GetParam();
    auto doc = test::flatPlaneScene(16, 32);
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    Renderer edited(parseScene(doc, {}), library());
    edited.render();
    const uint64_t uvBefore = edited.uvTargets(0)->generation;
    const uint64_t screenBefore = edited.screen().generation;
    doc[nlohmann::json::json_pointer(e.key)] = e.value;
    const Scene scene = parseScene(doc, {});
    edited.setScene(scene);
    edited.render();
    EXPECT_EQ(edited.uvTargets(0)->generation == uvBefore, e.keepsUvTargets);
    EXPECT_EQ(edited.screen().generation == screenBefore, e.keepsScreenTargets);
    Renderer fresh(scene, library());
    fresh.render();
    const ImageF a = edited.readRadiance(), b = fresh.readRadiance();
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_FLOAT_EQ(a.pixels[i], b.pixels[i]) << i;
}

INSTANTIATE_TEST_SUITE_P(
    Edits, SetScenePath,
    ::testing::Values(
        SceneEdit{"light_intensity", "/lights/0/intensity", 1.5, true, true},
        SceneEdit{"mix", "/materials/skin/mix", 0.9, true, true},
        // The shadow pass then allocates the shadow and translucent shadow maps per frame.
        SceneEdit{"light_shadow", "/lights/0/shadow", true, true, true},
        SceneEdit{"transmission_off", "/render/transmission", false, true, true},
        SceneEdit{"material_transmission", "/materials/skin/transmission", 0.0, true, true},
        SceneEdit{"output_width", "/render/width", 24, true, false},
        SceneEdit{"irradiance_size", "/render/irradiance_size", 64, false, true},
        SceneEdit{"profile", "/materials/skin/profile", "gdc-2007", false, true},
        SceneEdit{"seams", "/render/seams", "dilate", false, true},
        SceneEdit{"albedo_reupload", "/materials/skin/albedo", {0.2, 0.7, 0.4}, false, false}),
    [](const auto& param) { return std::string(param.param.name); });

TEST_F(SetScene, FailedSetSceneKeepsThePreviousScene) {
    auto doc = test::flatPlaneScene(16, 32);
    doc["materials"]["skin"]["profile"] = {
        {"gaussians", {{{"variance_mm2", 1.0}, {"weights", {1, 1, 1}}}}}};
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const ImageF before = r.readRadiance();
    auto bad = doc;
    bad["render"]["view"] = "blur:5";  // the profile has one blurred level
    EXPECT_THROW(r.setScene(parseScene(bad, {})), Error);
    EXPECT_EQ(r.scene().render.view, "final");
    r.render();
    const ImageF after = r.readRadiance();
    for (size_t i = 0; i < before.pixels.size(); ++i)
        ASSERT_FLOAT_EQ(before.pixels[i], after.pixels[i]) << i;
}

// ---- 5. views and coverage checked when the scene is set -----------------------------

TEST_F(SetScene, ViewBeyondProfileLevelsIsRefusedWhenSceneIsSet) {
    auto doc = test::flatPlaneScene(16, 64);
    doc["materials"]["skin"]["profile"] = {
        {"gaussians", {{{"variance_mm2", 1.0}, {"weights", {1, 1, 1}}}}}};
    doc["render"]["view"] = "blur:3";
    try {
        Renderer r(parseScene(doc, {}), library());
        FAIL() << "constructed a renderer for a level the profile does not have";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("render.view"), std::string::npos) << e.what();
    }
    doc["render"]["view"] = "blur:1";
    Renderer r(parseScene(doc, {}), library());
    EXPECT_NO_THROW(r.render());
    doc["render"]["view"] = "blur:2";
    EXPECT_THROW(r.setScene(parseScene(doc, {})), Error);
}

TEST_F(SetScene, MeshCoveringNoTexelIsRefusedWhenSceneIsSet) {
    const auto dir = test::scratchDir("NoCoverage");
    auto p = dir / "outside.obj";
    std::ofstream(p)
        << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 2 2\nvt 3 2\nvt 2 3\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n";
    auto doc = test::flatPlaneScene(16, 64);
    doc["objects"][0] = {{"mesh", p.string()}, {"material", "skin"}};
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    EXPECT_THROW(Renderer(parseScene(doc, {}), library()), Error);
}

// ---- hostile sizes: UV targets beyond the memory budget --------------------------------

// 200 diffusing objects at 1024² would take about 20 GiB of UV-space targets: refused
// when the scene is set, naming the key, before any of it is allocated.
TEST_F(SetScene, UvTargetsBeyondTheBudgetAreRefusedBeforeAllocation) {
    auto doc = test::flatPlaneScene(16, 1024);
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    nlohmann::json objects = nlohmann::json::array();
    for (int i = 0; i < 200; ++i)
        objects.push_back(
            {{"mesh", "builtin:plane"},
             {"transform", {{"scale", 10}, {"translate", {i % 10 * 10 - 45, i / 10 * 5 - 45, 0}}}},
             {"material", "skin"}});
    doc["objects"] = objects;
    try {
        Renderer r(parseScene(doc, {}), library());
        FAIL() << "200 objects at 1024² were allocated";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("render.irradiance_size"), std::string::npos) << msg;
        EXPECT_NE(msg.find("200 diffusing objects"), std::string::npos) << msg;
        EXPECT_NE(msg.find("GiB"), std::string::npos) << msg;
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
