#pragma once
// The deforming-mesh fixtures, written as small .gltf files by the tests that use them
// (unit/scene/RigTest.cpp, gpu/passes/DeformPassTest.cpp, gpu/frame/DeformationTest.cpp):
//   bent cylinder  radius 0.25, y in [0, 2], skinned to joints j0 (origin) and j1 (y = 1,
//                  child of j0); j1's weight rises smoothly from 0 at y = 0.8 to 1 at y = 1.2.
//                  Animation "bend": j1 rotates 0 → 90° about +Z over 1 s (LINEAR).
//   morph plane    100 × 40 units in XY, one morph target whose POSITION delta is (x, 0, 0):
//                  weight w stretches it (1 + w)× along X. Animation "stretch": the weight
//                  goes 0 → 1 over 1 s (LINEAR).
// The options break them on purpose for the bad-input tests.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "support/GltfBuilder.h"

namespace dermis::test {

struct CylinderOptions {
    int badJointIndex = -1;        // ≥ 0: every vertex's first joint is this index
    bool zeroWeights = false;      // every weight 0
    int inverseBindAccessor = 0;   // 0: written; −1: absent (identity); other: this index
    int extraJoints = 0;           // unused joints appended to the skin
    bool secondSkin = false;       // a second cylinder at x = 1 with its own skin
    int around = 24, rows = 32;    // tessellation (small for the fuzz seeds)
    bool zeroInverseBind = false;  // every inverse-bind matrix all zeros: the mesh collapses
};

inline std::filesystem::path writeBentCylinder(const std::filesystem::path& path,
                                               const CylinderOptions& o = {}) {
    GltfBuilder b;
    const GridData c = makeCylinder(0.25f, 2.0f, o.around, o.rows);
    std::vector<uint16_t> joints;
    std::vector<float> weights;
    for (size_t i = 0; i < c.vertexCount(); ++i) {
        const float y = c.positions[3 * i + 1];
        float s = std::clamp((y - 0.8f) / 0.4f, 0.0f, 1.0f);
        s = s * s * (3 - 2 * s);
        joints.insert(joints.end(),
                      {uint16_t(o.badJointIndex >= 0 ? o.badJointIndex : 0), 1, 0, 0});
        if (o.zeroWeights)
            weights.insert(weights.end(), {0, 0, 0, 0});
        else
            weights.insert(weights.end(), {1 - s, s, 0, 0});
    }
    auto primitive = [&](const std::vector<float>& positions) {
        return nlohmann::json{{"attributes",
                               {{"POSITION", b.floats(positions, "VEC3")},
                                {"NORMAL", b.floats(c.normals, "VEC3")},
                                {"TEXCOORD_0", b.floats(c.uvs, "VEC2")},
                                {"JOINTS_0", b.ushorts(joints, "VEC4")},
                                {"WEIGHTS_0", b.floats(weights, "VEC4")}}},
                              {"indices", b.indices(c.indices)}};
    };
    const int mesh = b.addMesh({{"primitives", {primitive(c.positions)}}});
    // Nodes: 0 body (mesh, skin 0), 1 j0, 2 j1, then the extra joints.
    b.addNode({{"name", "body"}, {"mesh", mesh}, {"skin", 0}});
    b.addNode({{"name", "j0"}, {"children", {2}}});
    b.addNode({{"name", "j1"}, {"translation", {0, 1, 0}}});
    std::vector<int> skinJoints{1, 2};
    std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,
                              1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1};
    std::vector<int> roots{0, 1};
    for (int k = 0; k < o.extraJoints; ++k) {
        roots.push_back(b.addNode({{"name", "extra" + std::to_string(k)}}));
        skinJoints.push_back(roots.back());
        ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    }
    if (o.zeroInverseBind) std::fill(ibm.begin(), ibm.end(), 0.0f);
    nlohmann::json skin = {{"joints", skinJoints}};
    if (o.inverseBindAccessor == 0)
        skin["inverseBindMatrices"] = b.floats(ibm, "MAT4");
    else if (o.inverseBindAccessor > 0)
        skin["inverseBindMatrices"] = o.inverseBindAccessor;
    b.doc["skins"].push_back(skin);
    if (o.secondSkin) {
        // A second body at x = 1, skinned to its own joints k0, k1 (same layout).
        std::vector<float> shifted = c.positions;
        for (size_t i = 0; i < shifted.size(); i += 3) shifted[i] += 1.0f;
        const int mesh2 = b.addMesh({{"primitives", {primitive(shifted)}}});
        roots.push_back(b.addNode({{"name", "body2"}, {"mesh", mesh2}, {"skin", 1}}));
        const int k1 = b.addNode({{"name", "k1"}, {"translation", {1, 1, 0}}});
        const int k0 = b.addNode({{"name", "k0"}, {"children", {k1}}});
        roots.push_back(k0);
        const std::vector<float> ibm2 = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,  0,  0, 1,
                                         1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, -1, 0, 1};
        b.doc["skins"].push_back(
            {{"joints", {k0, k1}}, {"inverseBindMatrices", b.floats(ibm2, "MAT4")}});
    }
    // "bend": j1 0 → 90° about +Z over 1 s.
    const float h = std::sqrt(0.5f);
    const int input = b.floats({0.0f, 1.0f}, "SCALAR");
    const int output = b.floats({0, 0, 0, 1, 0, 0, h, h}, "VEC4");
    b.doc["animations"].push_back(
        {{"name", "bend"},
         {"samplers", {{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}}}});
    return b.write(path, roots);
}

// endWeight: the weight "stretch" reaches at 1 s (3e38 blows the plane past float range).
inline std::filesystem::path writeMorphPlane(const std::filesystem::path& path, int nx = 64,
                                             float endWeight = 1.0f) {
    GltfBuilder b;
    const GridData g = makeGrid(100.0f, 40.0f, nx, 2);
    std::vector<float> delta(g.positions.size(), 0.0f);
    for (size_t i = 0; i < g.vertexCount(); ++i) delta[3 * i] = g.positions[3 * i];
    const int mesh = b.addMesh({{"primitives",
                                 {{{"attributes",
                                    {{"POSITION", b.floats(g.positions, "VEC3")},
                                     {"NORMAL", b.floats(g.normals, "VEC3")},
                                     {"TEXCOORD_0", b.floats(g.uvs, "VEC2")}}},
                                   {"indices", b.indices(g.indices)},
                                   {"targets", {{{"POSITION", b.floats(delta, "VEC3")}}}}}}},
                                {"weights", {0.0}}});
    const int node = b.addNode({{"name", "plane"}, {"mesh", mesh}});
    const int input = b.floats({0.0f, 1.0f}, "SCALAR");
    const int output = b.floats({0.0f, endWeight}, "SCALAR");
    b.doc["animations"].push_back(
        {{"name", "stretch"},
         {"samplers", {{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", "weights"}}}}}}});
    return b.write(path, {node});
}

}  // namespace dermis::test
