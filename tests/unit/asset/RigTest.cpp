// Deforming meshes on the CPU: the glTF 2.0 animation samplers (§3.11 and its
// appendix C), skins and morph targets as the loader flattens them (core/scene/Rig.h), the
// CPU deformation the GPU path is tested against, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/asset/Rig.h"
#include "dermis/io/mesh/MeshLoader.h"
#include "support/RigFixtures.h"
#include "support/TestSupport.h"

using namespace dermis;

namespace {

AnimSampler sampler(std::vector<float> input, std::vector<float> output, Interpolation i) {
    AnimSampler s;
    s.input = std::move(input);
    s.output = std::move(output);
    s.interpolation = i;
    return s;
}

float angleDeg(const glm::quat& q) {
    return glm::degrees(2.0f * std::acos(std::min(1.0f, std::abs(q.w))));
}

}  // namespace

TEST(AnimationSampling, LinearInterpolatesAndClampsOutsideTheKeys) {
    const AnimSampler s =
        sampler({0, 1, 3}, {0, 0, 0, 10, 20, 30, 30, 20, 10}, Interpolation::Linear);
    auto at = [&](float t) { return sampleAnimation(s, AnimPath::Translation, 3, t); };
    EXPECT_EQ(at(-1.0f), (std::vector<float>{0, 0, 0}));  // before the first key: its value
    EXPECT_EQ(at(0.0f), (std::vector<float>{0, 0, 0}));
    const auto a = at(0.25f);
    EXPECT_FLOAT_EQ(a[0], 2.5f);
    EXPECT_FLOAT_EQ(a[2], 7.5f);
    const auto b = at(2.0f);  // halfway between keys 1 and 2
    EXPECT_FLOAT_EQ(b[0], 20.0f);
    EXPECT_FLOAT_EQ(b[1], 20.0f);
    EXPECT_FLOAT_EQ(b[2], 20.0f);
    EXPECT_EQ(at(3.0f), (std::vector<float>{30, 20, 10}));
    EXPECT_EQ(at(9.0f), (std::vector<float>{30, 20, 10}));  // after the last: its value
}

TEST(AnimationSampling, StepHoldsEachKeyUntilTheNext) {
    const AnimSampler s = sampler({0, 1, 2}, {1, 2, 3}, Interpolation::Step);
    auto at = [&](float t) { return sampleAnimation(s, AnimPath::Weights, 1, t)[0]; };
    EXPECT_EQ(at(0.0f), 1.0f);
    EXPECT_EQ(at(0.999f), 1.0f);
    EXPECT_EQ(at(1.0f), 2.0f);
    EXPECT_EQ(at(1.5f), 2.0f);
    EXPECT_EQ(at(2.5f), 3.0f);
}

TEST(AnimationSampling, CubicSplineUsesTheScaledTangentsOfTheSpecification) {
    // f(t) = t³ sampled at t = 1 and 3 with its exact derivative as the tangents: the cubic
    // Hermite spline of appendix C reproduces a cubic exactly, but only if the tangents are
    // scaled by the key interval (t_{k+1} − t_k = 2 here) and the in/out elements are taken
    // in the order (in-tangent a_k, value v_k, out-tangent b_k).
    auto f = [](float t) { return t * t * t; };
    auto df = [](float t) { return 3 * t * t; };
    const AnimSampler s =
        sampler({1, 3}, {df(1), f(1), df(1), df(3), f(3), df(3)}, Interpolation::CubicSpline);
    for (float t : {1.0f, 1.5f, 2.0f, 2.5f, 2.9f, 3.0f})
        EXPECT_NEAR(sampleAnimation(s, AnimPath::Translation, 1, t)[0], f(t), 1e-4f) << t;
    // The in-tangent of the first key and the out-tangent of the last are not used.
    AnimSampler s2 = s;
    s2.output[0] = 1e6f;
    s2.output[5] = -1e6f;
    EXPECT_NEAR(sampleAnimation(s2, AnimPath::Translation, 1, 2.0f)[0], 8.0f, 1e-4f);
    // Before/after the keys: the values, not the tangents.
    EXPECT_FLOAT_EQ(sampleAnimation(s, AnimPath::Translation, 1, 0.0f)[0], 1.0f);
    EXPECT_FLOAT_EQ(sampleAnimation(s, AnimPath::Translation, 1, 4.0f)[0], 27.0f);
}

TEST(AnimationSampling, CubicSplineRotationsAreNormalised) {
    const float h = std::sqrt(0.5f);
    // Zero tangents: a smooth ease from identity to 90° about Z; the raw spline leaves the
    // unit sphere between the keys, the sampler normalises.
    const AnimSampler s = sampler({0, 1}, {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,  //
                                           0, 0, 0, 0, 0, 0, h, h, 0, 0, 0, 0},
                                  Interpolation::CubicSpline);
    const auto v = sampleAnimation(s, AnimPath::Rotation, 4, 0.5f);
    const glm::quat q(v[3], v[0], v[1], v[2]);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
    EXPECT_NEAR(angleDeg(q), 45.0f, 0.01f);  // symmetric ease: halfway at t = 0.5
}

TEST(AnimationSampling, LinearRotationTakesTheShortestPath) {
    // Key 1 is −(90° about Z): the same rotation as +(90° about Z). Interpolating the raw
    // components would swing through 135°/270°; the shortest path is 45° at t = 0.5.
    const float h = std::sqrt(0.5f);
    const AnimSampler s = sampler({0, 1}, {0, 0, 0, 1, 0, 0, -h, -h}, Interpolation::Linear);
    for (float t : {0.25f, 0.5f, 0.75f}) {
        const auto v = sampleAnimation(s, AnimPath::Rotation, 4, t);
        const glm::quat q(v[3], v[0], v[1], v[2]);
        EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
        EXPECT_NEAR(angleDeg(q), 90.0f * t, 0.01f) << t;
        EXPECT_GT(q.z * q.w, 0.0f);  // about +Z
    }
    // And slerp, not nlerp: constant angular speed (nlerp gives 26.6° at t = 0.25 of 90°...
    // only for wide arcs; check a 170° arc where they differ by degrees).
    const glm::quat a(1, 0, 0, 0);
    const glm::quat b = glm::angleAxis(glm::radians(170.0f), glm::vec3(0, 0, 1));
    EXPECT_NEAR(angleDeg(slerpShortest(a, b, 0.25f)), 42.5f, 0.01f);
}

TEST(AnimationSampling, WeightsChannelsInterpolateEveryTarget) {
    const AnimSampler s = sampler({0, 2}, {0, 1, 1, 0}, Interpolation::Linear);
    const auto w = sampleAnimation(s, AnimPath::Weights, 2, 0.5f);
    EXPECT_FLOAT_EQ(w[0], 0.25f);
    EXPECT_FLOAT_EQ(w[1], 0.75f);
}

TEST(AnimationSampling, ClipTimeLoopsOrClamps) {
    EXPECT_FLOAT_EQ(clipTime(2.0f, 5.0, true), 1.0f);
    EXPECT_FLOAT_EQ(clipTime(2.0f, -0.5, true), 1.5f);
    EXPECT_FLOAT_EQ(clipTime(2.0f, 5.0, false), 2.0f);
    EXPECT_FLOAT_EQ(clipTime(2.0f, -1.0, false), 0.0f);
}

TEST(RigLoading, SkinnedCylinderLoadsWithItsJointsAndAnimation) {
    const auto dir = test::scratchDir("RigLoadingCylinder");
    const Mesh mesh = io::loadMesh(test::writeBentCylinder(dir / "cyl.gltf", {.secondSkin = true}));
    ASSERT_TRUE(mesh.rig);
    const Rig& rig = *mesh.rig;
    EXPECT_EQ(rig.skinCount, 2);
    EXPECT_EQ(rig.palette.size(), 4u);  // two skins of two joints
    ASSERT_EQ(rig.animations.size(), 1u);
    EXPECT_EQ(rig.animations[0].name, "bend");
    EXPECT_FLOAT_EQ(rig.animations[0].duration, 1.0f);
    EXPECT_EQ(rig.joints.size(), mesh.vertices.size());
    // At rest the deformation is the identity: the loader's mesh is the bind pose.
    const Mesh rest = deformCpu(mesh, rig, evaluateRig(rig, restPose(rig)));
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        ASSERT_LT(glm::length(rest.vertices[i].posObject - mesh.vertices[i].posObject), 1e-5f);
}

TEST(RigLoading, AnimatedBendRotatesTheUpperHalfAboutTheJoint) {
    const auto dir = test::scratchDir("RigLoadingBend");
    const Mesh mesh = io::loadMesh(test::writeBentCylinder(dir / "cyl.gltf"));
    const Rig& rig = *mesh.rig;
    RigPose pose = restPose(rig);
    applyAnimation(rig, 0, 1.0f, pose);  // 90° about +Z at the joint (0, 1, 0)
    const Mesh bent = deformCpu(mesh, rig, evaluateRig(rig, pose));
    const glm::mat4 expected = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) *
                               glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1}) *
                               glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0));
    int checked = 0;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        if (v.posObject.y < 1.2f && v.posObject.y > 0.8f) continue;  // the blend zone
        const bool upper = v.posObject.y >= 1.2f;
        const glm::vec3 p = upper ? glm::vec3(expected * glm::vec4(v.posObject, 1)) : v.posObject;
        const glm::vec3 n =
            upper ? glm::vec3(expected * glm::vec4(v.normalObject, 0)) : v.normalObject;
        EXPECT_LT(glm::length(bent.vertices[i].posObject - p), 1e-5f);
        EXPECT_LT(glm::length(bent.vertices[i].normalObject - n), 1e-5f);
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

TEST(RigLoading, MorphTargetsAndWeightChannelsLoad) {
    const auto dir = test::scratchDir("RigLoadingMorph");
    const Mesh mesh = io::loadMesh(test::writeMorphPlane(dir / "plane.gltf"));
    ASSERT_TRUE(mesh.rig);
    const Rig& rig = *mesh.rig;
    ASSERT_EQ(rig.morphs.size(), 1u);
    RigPose pose = restPose(rig);
    applyAnimation(rig, 0, 0.5f, pose);
    const RigFrame f = evaluateRig(rig, pose);
    ASSERT_EQ(f.morphWeights.size(), 1u);
    EXPECT_FLOAT_EQ(f.morphWeights[0], 0.5f);
    const Mesh m = deformCpu(mesh, rig, f);
    EXPECT_NEAR(m.boundsMax.x - m.boundsMin.x, 150.0f, 1e-3f);
    EXPECT_NEAR(m.boundsMax.y - m.boundsMin.y, 40.0f, 1e-3f);
}

TEST(RigLoading, RigidFilesHaveNoRig) {
    const auto dir = test::scratchDir("RigLoadingRigid");
    test::GltfBuilder b;
    const test::GridData g = test::makeGrid(1, 1, 1, 1);
    const int mesh = b.addMesh({{"primitives",
                                 {{{"attributes",
                                    {{"POSITION", b.floats(g.positions, "VEC3")},
                                     {"NORMAL", b.floats(g.normals, "VEC3")},
                                     {"TEXCOORD_0", b.floats(g.uvs, "VEC2")}}},
                                   {"indices", b.indices(g.indices)}}}}});
    const int node = b.addNode({{"mesh", mesh}});
    EXPECT_FALSE(io::loadMesh(b.write(dir / "rigid.gltf", {node})).rig);
}

// Bad input: one-line errors naming the file and the problem, never a crash.
TEST(RigLoading, BadSkinsAreOneLineErrors) {
    const auto dir = test::scratchDir("RigLoadingBad");
    struct Case {
        const char* name;
        test::CylinderOptions options;
        const char* expected;
    };
    const Case cases[] = {
        {"joint-index", {.badJointIndex = 7}, "uses joint 7, but skin 0 has 2 joints"},
        {"zero-weights", {.zeroWeights = true}, "has skin weights summing to 0"},
        {"inverse-bind", {.inverseBindAccessor = 99}, "inverseBindMatrices refers to accessor 99"},
        {"too-many-joints", {.extraJoints = kMaxJoints}, "more than the GPU deformation supports"},
    };
    for (const Case& c : cases) {
        const auto path = test::writeBentCylinder(dir / (std::string(c.name) + ".gltf"), c.options);
        const std::string msg = test::thrownMessage([&] { io::loadMesh(path); });
        EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
        EXPECT_NE(msg.find(std::string(c.name) + ".gltf"), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    // No inverseBindMatrices at all is valid glTF: identity matrices.
    const auto identity = test::writeBentCylinder(dir / "no-ibm.gltf", {.inverseBindAccessor = -1});
    EXPECT_EQ(test::thrownMessage([&] { io::loadMesh(identity); }), "");
}

// The fuzz seeds for skinned and morphed files (tests/fuzz/corpus/gltf/skinned-*.gltf,
// morph-*.gltf) are these fixtures at their smallest; this test keeps them loadable and,
// with DERMIS_WRITE_FUZZ_SEEDS=DIR, writes them there.
TEST(RigLoading, FuzzSeedFixturesLoad) {
    const char* out = std::getenv("DERMIS_WRITE_FUZZ_SEEDS");
    const std::filesystem::path dir =
        out ? std::filesystem::path(out) : test::scratchDir("RigSeeds");
    const auto skinned = test::writeBentCylinder(dir / "skinned-two-skins.gltf",
                                                 {.secondSkin = true, .around = 3, .rows = 2});
    const auto morph = test::writeMorphPlane(dir / "morph-weights-animation.gltf", 2);
    EXPECT_TRUE(io::loadMesh(skinned).rig);
    EXPECT_TRUE(io::loadMesh(morph).rig);
}

// Morph deltas are dense (targets × vertices): a small file that claims many of both (zero
// accessors without buffer views cost no bytes) is refused before anything is allocated.
TEST(RigLoading, HugeMorphTargetCountsAreRefusedBeforeAllocation) {
    const auto dir = test::scratchDir("RigLoadingHugeMorph");
    test::GltfBuilder b;
    b.floats({0, 0, 0}, "VEC3");  // a buffer with bytes (an empty data: URI does not parse)
    auto zeros = [&b](const char* type) {
        b.doc["accessors"].push_back({{"componentType", 5126}, {"count", 1 << 20}, {"type", type}});
        return int(b.doc["accessors"].size()) - 1;
    };
    nlohmann::json targets = nlohmann::json::array();
    for (int t = 0; t < 17; ++t) targets.push_back({{"POSITION", zeros("VEC3")}});
    const int mesh = b.addMesh({{"primitives",
                                 {{{"attributes",
                                    {{"POSITION", zeros("VEC3")},
                                     {"NORMAL", zeros("VEC3")},
                                     {"TEXCOORD_0", zeros("VEC2")}}},
                                   {"targets", targets}}}}});
    const auto path = b.write(dir / "huge-morph.gltf", {b.addNode({{"mesh", mesh}})});
    const std::string msg = test::thrownMessage([&] { io::loadMesh(path); });
    EXPECT_NE(msg.find("17 morph targets over 1048576 vertices"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}
