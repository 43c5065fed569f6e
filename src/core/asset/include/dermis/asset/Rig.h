#pragma once
// What makes a mesh deform: a glTF file's node hierarchy, skins, morph targets and
// animations, flattened onto the one dermis::Mesh the loader builds (MeshLoader.h), and
// the CPU side of deforming it (glTF 2.0 §3.7.3 skins, §3.7.2.2 morph targets, §3.11
// animations). The GPU runs the same deformation (DeformPass); deformCpu is its reference.
//
// Flattening: every vertex is skinned against one palette of joints. A skinned primitive's
// vertices use its skin's joints (palette entry = node + inverse bind matrix); a primitive of
// a rigid node is "skinned" to that node with weight 1 and inverse bind = the inverse of the
// node's rest transform, since the loader bakes rest transforms into its vertices. So, with
//     J_k = global(node_k) × inverseBind_k,
// a vertex deforms as p' = Σ_i w_i J_{j_i} (p + Σ_t m_t Δp_t) at any pose, and at rest
// (no animation, no pose, default morph weights zero) p' = p: the mesh the loader returns is
// the bind pose, exactly as before rigs existed.
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "dermis/shaders/limits.h"

namespace dermis {

struct Mesh;

// Joints one mesh may use on the GPU path (the palette: skin joints + rigid nodes).
inline constexpr int kMaxJoints = DERMIS_MAX_JOINTS;
// Morph targets one mesh may use (over all of its primitives).
inline constexpr int kMaxMorphTargets = DERMIS_MAX_MORPH_TARGETS;

struct RigNode {
    std::string name;  // glTF node name (may be empty)
    int parent = -1;
    // Rest local transform: T × R × S, or `matrix` when the file gave one (then not animatable).
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    bool hasMatrix = false;
    glm::mat4 matrix{1.0f};
    // The node's mesh's morph weights (node.weights, else mesh.weights, else zeros) and the
    // first of its targets in Rig::morphs; count 0 when it has none.
    std::vector<float> weights;
    int morphBase = -1;
};

struct JointRef {
    int node = -1;  // −1: a static entry (skinned primitives without JOINTS_0/WEIGHTS_0)
    glm::mat4 inverseBind{1.0f};
};

// One morph target of one primitive, as a dense delta per mesh vertex (zero outside it).
struct MorphTarget {
    int node = -1;                                     // the node whose weights[index] drives it
    int index = 0;                                     // the target's index within its glTF mesh
    std::vector<glm::vec3> position, normal, tangent;  // empty: no such delta
};

enum class AnimPath { Translation, Rotation, Scale, Weights };
enum class Interpolation { Linear, Step, CubicSpline };

struct AnimSampler {
    std::vector<float> input;   // key times, s, strictly increasing
    std::vector<float> output;  // components × keys (× 3 for cubic: in-tangent, value, out)
    Interpolation interpolation = Interpolation::Linear;
};

struct AnimChannel {
    int node = -1;
    AnimPath path = AnimPath::Translation;
    int sampler = 0;
};

struct Animation {
    std::string name;
    std::vector<AnimSampler> samplers;
    std::vector<AnimChannel> channels;
    float duration = 0.0f;  // the largest key time of its samplers
};

struct Rig {
    std::vector<RigNode> nodes;  // glTF order
    std::vector<int> order;      // parents before children
    std::vector<JointRef> palette;
    // Per mesh vertex: palette indices and weights (sum 1).
    std::vector<glm::uvec4> joints;
    std::vector<glm::vec4> weights;
    std::vector<MorphTarget> morphs;
    std::vector<Animation> animations;
    int skinCount = 0;  // glTF skins used
};

// A joint's pose edit (scene key objects[].pose): rotation multiplies the local rotation
// on the right (about the joint's own axes), translation adds to the local translation.
struct JointEdit {
    int node = -1;
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 translation{0.0f};
    bool operator==(const JointEdit&) const = default;
};

// Local transforms of every node and every morph weight at one instant.
struct RigPose {
    std::vector<glm::vec3> translation, scale;
    std::vector<glm::quat> rotation;
    std::vector<std::vector<float>> weights;  // per node
};

// The rest pose (every node's local TRS, default weights).
RigPose restPose(const Rig& rig);
// Samples animation `a` at time t (s; clamped to the keys, glTF §3.11) into `pose`.
void applyAnimation(const Rig& rig, int a, float t, RigPose& pose);
// Samples one channel's sampler at t: `components` numbers (4 for rotations, normalised;
// the target count for weights). Exposed for tests.
std::vector<float> sampleAnimation(const AnimSampler& s, AnimPath path, int components, float t);
// Spherical linear interpolation along the shorter arc (glTF §3.11 implementation note).
glm::quat slerpShortest(glm::quat a, glm::quat b, float t);

// What the GPU deformation needs each frame: joint matrices J_k and one weight per morph
// target.
struct RigFrame {
    std::vector<glm::mat4> jointMatrices;
    std::vector<float> morphWeights;
};
RigFrame evaluateRig(const Rig& rig, const RigPose& pose);
// The deformed mesh on the CPU (the reference the GPU path is tested against): positions,
// normals (by the inverse transpose of the blended joint matrix) and tangents (w kept).
Mesh deformCpu(const Mesh& rest, const Rig& rig, const RigFrame& frame);

// Finds a node by name; -1 when none has it.
int findNode(const Rig& rig, const std::string& name);
// Clip time for an animation: loop → wrapped into [0, duration), else clamped.
float clipTime(float duration, double t, bool loop);

}  // namespace dermis
