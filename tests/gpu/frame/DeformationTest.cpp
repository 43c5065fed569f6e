// Deforming skin over frames: the stretch map follows the deformation every frame
// (technique §1.2) — with the stretch frozen it does not —, the bent cylinder's lighting
// matches its analytic normal, pose edits in setScene match a fresh renderer, and the
// deformation keys fail in setScene with one-line errors.

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/render/PassTimer.h"
#include "gpu/DeformSupport.h"
#include "gpu/GpuFixture.h"
#include "support/RigFixtures.h"

using namespace dermis;
using namespace dermis::test::deform;
using dermis::test::GpuTest;
using Deformation = GpuTest;

namespace {

// Albedo: a vertical step at u = 0.5 (black left, white right).
std::filesystem::path writeStep(const std::filesystem::path& dir, int size) {
    Image8 img{size, size, 3, std::vector<uint8_t>(size_t(size) * size * 3, 0)};
    for (int y = 0; y < size; ++y)
        for (int x = size / 2; x < size; ++x)
            for (int c = 0; c < 3; ++c) img.pixels[(size_t(y) * size + x) * 3 + c] = 255;
    auto p = dir / "step.png";
    io::writePng(p, img);
    return p;
}

// σ in world mm of the step's response across u = 0.5: the second moment of its derivative
// (a line response), with world x = (u − 0.5) · 100 mm · (1 + weight).
double stepSigmaMm(const Renderer& r, int size, double weight) {
    const UvTargets* uv = r.uvTargets(0);
    const auto level = uv->levels.irradiance.back().readFloat(4);
    const int row = size / 2, x0 = size / 2;
    const double mmPerU = 100.0 * (1.0 + weight);
    double sum = 0, mean = 0, m2 = 0;
    std::vector<std::pair<double, double>> d;
    for (int x = x0 - 48; x < x0 + 48; ++x) {
        const double f0 = level[(size_t(row) * size + x) * 4];
        const double f1 = level[(size_t(row) * size + x + 1) * 4];
        const double xMm = ((x + 1.0) / size - 0.5) * mmPerU;  // between texels x and x + 1
        d.push_back({xMm, f1 - f0});
        sum += f1 - f0;
        mean += (f1 - f0) * xMm;
    }
    mean /= sum;
    for (auto [xMm, w] : d) m2 += w * (xMm - mean) * (xMm - mean);
    return std::sqrt(m2 / sum);
}

}  // namespace

TEST_F(Deformation, StretchFollowsDeformation) {
    const int size = 512;
    const auto dir = test::scratchDir("DeformStretchFollows");
    auto doc = test::flatPlaneScene(8, size);
    doc["objects"][0] = {{"mesh", test::writeMorphPlane(dir / "plane.gltf").string()},
                         {"material", "skin"},
                         {"animation", {{"clip", "stretch"}, {"speed", 1}, {"loop", false}}}};
    doc["materials"]["skin"]["albedo"] = writeStep(dir, size).string();
    doc["materials"]["skin"]["mix"] = 1.0;
    doc["materials"]["skin"]["profile"] = {
        {"gaussians", {{{"variance_mm2", 4.0}, {"weights", {1, 1, 1}}}}}};  // σ = 2 mm
    Renderer r(parseScene(doc, {}), library());
    PassTimer timer;
    std::vector<double> follows;
    for (double w : {0.0, 0.5, 1.0}) {  // the morph weight is the clip time
        r.setTime(w);
        r.render(&timer);
        follows.push_back(stepSigmaMm(r, size, w));
    }
    bool timedStretch = false, timedDeform = false;
    for (const auto& s : timer.frame()) {
        timedStretch |= s.pass == PassId::Stretch;
        timedDeform |= s.pass == PassId::Deform;
    }
    EXPECT_TRUE(timedStretch && timedDeform) << "the per-frame stretch and deform are timed";
    // Frozen: the stretch chain stays the flat (weight 0) one while the mesh stretches.
    r.setTime(0.0);
    r.render();
    r.setStretchFrozen(true);
    std::vector<double> frozen{stepSigmaMm(r, size, 0.0)};
    for (double w : {0.5, 1.0}) {
        r.setTime(w);
        r.render();
        frozen.push_back(stepSigmaMm(r, size, w));
    }
    std::printf(
        "[ measure  ] step response σ (world mm) at morph weight 0, 0.5, 1: per-frame "
        "stretch %.3f %.3f %.3f; frozen %.3f %.3f %.3f\n",
        follows[0], follows[1], follows[2], frozen[0], frozen[1], frozen[2]);
    EXPECT_NEAR(follows[0], 2.0, 0.2);  // the profile's σ on the flat plane
    for (size_t i = 1; i < 3; ++i) EXPECT_NEAR(follows[i] / follows[0], 1.0, 0.05) << i;
    // Frozen, the UV-space blur keeps its width, so in the world it widens with the mesh:
    // 1.5× and 2× the flat width.
    EXPECT_NEAR(frozen[1] / follows[0], 1.5, 0.1);
    EXPECT_NEAR(frozen[2] / follows[0], 2.0, 0.15);
}

TEST_F(Deformation, DeformationKeysFailInSetSceneWithOneLineErrors) {
    const auto dir = test::scratchDir("DeformBadKeys");
    auto doc = cylinderScene(test::writeBentCylinder(dir / "cyl.gltf"));
    auto errorFor = [&](const nlohmann::json& object) {
        auto d = doc;
        for (auto it = object.begin(); it != object.end(); ++it) d["objects"][0][it.key()] = *it;
        return test::thrownMessage([&] { Renderer r(parseScene(d, {}), library()); });
    };
    EXPECT_NE(errorFor({{"animation", {{"clip", "walk"}}}})
                  .find("objects[0].animation.clip: 'walk' is not an animation"),
              std::string::npos);
    EXPECT_NE(
        errorFor({{"pose", {{{"joint", "elbow"}}}}}).find("objects[0].pose[0].joint: 'elbow'"),
        std::string::npos);
    EXPECT_NE(errorFor({{"morph_weights", {1.0}}}).find("1 weights, but"), std::string::npos);
    auto rigid = test::flatPlaneScene(8, 16);
    rigid["objects"][0]["pose"] = {{{"joint", "j0"}}};
    EXPECT_NE(test::thrownMessage([&] {
                  Renderer r(parseScene(rigid, {}), library());
              }).find("need a glTF mesh with skins"),
              std::string::npos);
}

// A rig or morph that wrecks the mesh is named as such, in setScene: zero inverse-bind
// matrices used to be reported as "the mesh covers no texel of its UV space" (blaming the
// UVs), a morph weight of 3e38 rendered a black image with no error.
TEST_F(Deformation, CollapsedOrBlownUpPosesAreReportedAsSuch) {
    const auto dir = test::scratchDir("DeformWrecked");
    const auto collapsed =
        cylinderScene(test::writeBentCylinder(dir / "zero-ibm.gltf", {.zeroInverseBind = true}));
    const std::string c =
        test::thrownMessage([&] { Renderer r(parseScene(collapsed, {}), library()); });
    EXPECT_NE(c.find("objects[0]"), std::string::npos) << c;
    EXPECT_NE(c.find("collapses to a point"), std::string::npos) << c;
    EXPECT_EQ(c.find("covers no texel"), std::string::npos) << c;

    auto blown = test::flatPlaneScene(8, 64);
    blown["objects"][0] = {
        {"mesh", test::writeMorphPlane(dir / "huge-weight.gltf", 4, 3e38f).string()},
        {"material", "skin"},
        {"animation", {{"clip", "stretch"}, {"speed", 1}, {"loop", false}}}};
    const std::string b =
        test::thrownMessage([&] { Renderer r(parseScene(blown, {}), library()); });
    EXPECT_NE(b.find("objects[0]"), std::string::npos) << b;
    EXPECT_NE(b.find("beyond float range"), std::string::npos) << b;
}

// Lighting of the bent cylinder against its analytic normal: bent 90° about +Z at y = 1, the
// upper part lies along −X, and seen head-on (orthographic, from +Z) a pixel at height Y over
// it sees the normal (0, s, √(1 − s²)) with s = (Y − 1)/r, the lower part at X the normal
// (X/r, 0, √(1 − (X/r)²)). Lit from to_light = (0, 1, 1)/√2 with the dry baseline
// (profile none, no specular: radiance = albedo · max(N·L, 0)), unskinned normals would
// light the upper part like the lower one (n·L = cos a/√2); skinned ones give (s + c)/√2.
TEST_F(Deformation, BentCylinderLightingMatchesItsAnalyticNormal) {
    const auto dir = test::scratchDir("DeformBentLighting");
    auto doc = cylinderScene(test::writeBentCylinder(dir / "cyl.gltf", {.around = 96, .rows = 64}));
    const int size = 96;
    doc["render"]["width"] = size;
    doc["render"]["height"] = size;
    doc["lights"][0]["to_light"] = {0, 1, 1};
    doc["objects"][0]["animation"] = {
        {"clip", "bend"}, {"time", 1.0}, {"speed", 0}, {"loop", false}};
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const ImageF img = r.readRadiance();
    const float radius = 0.25f, albedo = 0.5f, k = 1.0f / std::sqrt(2.0f);
    double worstUpper = 0, worstLower = 0;
    int upper = 0, lower = 0;
    for (int py = 0; py < size; ++py)
        for (int px = 0; px < size; ++px) {
            const float X = (px + 0.5f) / size * 3.0f - 1.5f;
            const float Y = 1.0f + 1.5f - (py + 0.5f) / size * 3.0f;
            const float got = img.pixels[(size_t(py) * size + px) * 4];
            if (X > -0.9f && X < -0.4f && std::abs(Y - 1.0f) < 0.8f * radius) {
                const float s = (Y - 1.0f) / radius, c = std::sqrt(1 - s * s);
                worstUpper = std::max<double>(worstUpper, std::abs(got - albedo * k * (s + c)));
                ++upper;
            } else if (Y > 0.1f && Y < 0.6f && std::abs(X) < 0.8f * radius) {
                const float c = std::sqrt(1 - (X / radius) * (X / radius));
                worstLower = std::max<double>(worstLower, std::abs(got - albedo * k * c));
                ++lower;
            }
        }
    std::printf(
        "[ measure  ] bent cylinder radiance vs albedo·N·L (analytic N): max error upper "
        "(skinned) %.4f over %d px, lower %.4f over %d px (of up to %.3f)\n",
        worstUpper, upper, worstLower, lower, albedo * k * std::sqrt(2.0f));
    EXPECT_GT(upper, 50);
    EXPECT_GT(lower, 50);
    // 2 % of the brightest value: faceting of the 96-sided cylinder and 16-bit radiance.
    EXPECT_LE(worstUpper, 0.02 * albedo);
    EXPECT_LE(worstLower, 0.02 * albedo);
}

// setScene's path for a changed pose (no re-upload: objects[].morph_weights edited) gives
// the deformed mesh and stretch chain a fresh renderer builds for the same scene.
TEST_F(Deformation, PoseEditsInSetSceneMatchAFreshRenderer) {
    const auto dir = test::scratchDir("DeformSetScenePath");
    auto doc = test::flatPlaneScene(8, 64);
    doc["objects"][0] = {{"mesh", test::writeMorphPlane(dir / "plane.gltf").string()},
                         {"material", "skin"},
                         {"morph_weights", {0.0}}};
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    Renderer edited(parseScene(doc, {}), library());
    edited.render();
    doc["objects"][0]["morph_weights"] = {0.8};
    edited.setScene(parseScene(doc, {}));
    edited.render();
    Renderer fresh(parseScene(doc, {}), library());
    fresh.render();
    const Errors e = compare(readDeformed(edited, 0), cpuReference(fresh, 0));
    EXPECT_LE(e.position, 1e-4 * e.diagonal);
    const UvTargets* a = edited.uvTargets(0);
    const UvTargets* b = fresh.uvTargets(0);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->layout.stretch.size(), b->layout.stretch.size());
    for (size_t k = 0; k < a->layout.stretch.size(); ++k)
        EXPECT_EQ(a->layout.stretch[k].readFloat(2), b->layout.stretch[k].readFloat(2))
            << "stretch level " << k;
}
