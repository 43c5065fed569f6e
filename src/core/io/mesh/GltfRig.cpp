// glTF skins, morph targets and animations (Rig.h): the rig builder.
#include "mesh/GltfRig.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <type_traits>
#include <unordered_map>
#include <utility>

#include "dermis/base/Error.h"
#include "dermis/base/MessageText.h"
#include "mesh/MeshValidation.h"

namespace dermis::io::detail {

void remapRigVertices(Rig& rig, const std::vector<uint32_t>& origin) {
    auto remap = [&origin](auto& v) {
        if (v.empty()) return;
        std::remove_reference_t<decltype(v)> out(origin.size());
        for (size_t i = 0; i < origin.size(); ++i) out[i] = v[origin[i]];
        v = std::move(out);
    };
    remap(rig.joints);
    remap(rig.weights);
    for (MorphTarget& m : rig.morphs) {
        remap(m.position);
        remap(m.normal);
        remap(m.tangent);
    }
}

namespace {

glm::vec3 vec3At(const std::vector<float>& v, size_t i) {
    return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}

}  // namespace

Rig buildRig(const tinygltf::Model& model, const GltfReader& reader,
             const std::vector<PrimitiveRecord>& records, const Mesh& mesh,
             const std::string& file) {
    Rig rig;
    const size_t nodeCount = model.nodes.size();
    const size_t vertexCount = mesh.vertices.size();
    // Nodes: rest transforms and parents.
    rig.nodes.resize(nodeCount);
    for (size_t i = 0; i < nodeCount; ++i) {
        const tinygltf::Node& node = model.nodes[i];
        RigNode& r = rig.nodes[i];
        r.name = node.name;
        const glm::dmat4 m = nodeTransform(node, file, i);  // validates the arrays' sizes
        if (!node.matrix.empty()) {
            r.hasMatrix = true;
            r.matrix = glm::mat4(m);
        } else {
            if (!node.translation.empty())
                r.translation = glm::vec3(
                    glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
            if (!node.rotation.empty())
                r.rotation = glm::normalize(glm::quat(glm::dquat(
                    node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])));
            if (!node.scale.empty())
                r.scale = glm::vec3(glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
        }
        for (int child : node.children) {
            if (child < 0 || size_t(child) >= nodeCount)
                throw Error("{}: node {} has child {}, but the file has {} nodes", file, i, child,
                            nodeCount);
            if (rig.nodes[size_t(child)].parent >= 0 || size_t(child) == i)
                throw Error("{}: node {} has more than one parent; the hierarchy must be a tree",
                            file, child);
            rig.nodes[size_t(child)].parent = int(i);
        }
    }
    // Parents before children (iterative: no recursion on hostile depth).
    for (size_t i = 0; i < nodeCount; ++i) {
        if (rig.nodes[i].parent >= 0) continue;
        std::vector<int> stack{int(i)};
        while (!stack.empty()) {
            const int n = stack.back();
            stack.pop_back();
            rig.order.push_back(n);
            if (rig.order.size() > nodeCount)
                throw Error("{}: the node hierarchy has a cycle", file);
            for (int child : model.nodes[size_t(n)].children) stack.push_back(child);
        }
    }
    // Morph weights per node: node.weights, else mesh.weights, else zeros (glTF §3.7.2.2).
    for (const PrimitiveRecord& r : records) {
        if (r.node < 0) continue;
        const tinygltf::Mesh& m = model.meshes[size_t(r.meshIndex)];
        size_t targets = 0;
        for (const auto& p : m.primitives) targets = std::max(targets, p.targets.size());
        RigNode& n = rig.nodes[size_t(r.node)];
        if (targets == 0 || n.weights.size() == targets) continue;
        const std::vector<double>& given = !model.nodes[size_t(r.node)].weights.empty()
                                               ? model.nodes[size_t(r.node)].weights
                                               : m.weights;
        if (!given.empty() && given.size() != targets)
            throw Error("{}: mesh {} has {} morph targets but {} default weights", file,
                        r.meshIndex, targets, given.size());
        n.weights.assign(targets, 0.0f);
        for (size_t k = 0; k < given.size(); ++k) {
            if (!std::isfinite(given[k]))
                throw Error("{}: mesh {} has a NaN or Inf morph weight", file, r.meshIndex);
            n.weights[k] = float(given[k]);
        }
    }

    // Joints: one palette, each used skin's joints in turn, then the rigid nodes.
    rig.joints.assign(vertexCount, glm::uvec4(0));
    rig.weights.assign(vertexCount, glm::vec4(1, 0, 0, 0));
    std::vector<int> skinBase(model.skins.size(), -1);
    std::unordered_map<int, uint32_t> rigidEntry;
    int staticEntry = -1;
    for (const PrimitiveRecord& r : records) {
        if (r.skin < 0) continue;
        if (size_t(r.skin) >= model.skins.size())
            throw Error("{}: node {} refers to skin {}, but the file has {}", file, r.node, r.skin,
                        model.skins.size());
        if (skinBase[size_t(r.skin)] >= 0) continue;
        const tinygltf::Skin& skin = model.skins[size_t(r.skin)];
        if (skin.joints.empty()) throw Error("{}: skin {} has no joints", file, r.skin);
        if (rig.palette.size() + skin.joints.size() > size_t(kMaxJoints))
            throw Error(
                "{}: skin {} brings the mesh to {} joints, more than the GPU deformation "
                "supports ({})",
                file, r.skin, rig.palette.size() + skin.joints.size(), kMaxJoints);
        std::vector<float> ibm;
        if (skin.inverseBindMatrices >= 0) {
            ibm = reader.readFloats(skin.inverseBindMatrices, TINYGLTF_TYPE_MAT4,
                                    "inverseBindMatrices");
            if (ibm.size() / 16 < skin.joints.size())
                throw Error("{}: skin {} has {} joints but {} inverse bind matrices", file, r.skin,
                            skin.joints.size(), ibm.size() / 16);
        }  // absent: identity matrices (glTF §3.7.3.1)
        skinBase[size_t(r.skin)] = int(rig.palette.size());
        for (size_t j = 0; j < skin.joints.size(); ++j) {
            const int node = skin.joints[j];
            if (node < 0 || size_t(node) >= nodeCount)
                throw Error("{}: skin {} joint {} is node {}, but the file has {} nodes", file,
                            r.skin, j, node, nodeCount);
            JointRef ref{node, glm::mat4(1.0f)};
            if (!ibm.empty()) {
                ref.inverseBind = glm::make_mat4(&ibm[16 * j]);
                for (int c = 0; c < 16; ++c)
                    if (!std::isfinite(ibm[16 * j + size_t(c)]))
                        throw Error("{}: skin {} has a NaN or Inf inverse bind matrix", file,
                                    r.skin);
            }
            rig.palette.push_back(ref);
        }
        ++rig.skinCount;
    }
    auto attribute = [](const tinygltf::Primitive& p, const char* name) {
        const auto it = p.attributes.find(name);
        return it == p.attributes.end() ? -1 : it->second;
    };
    for (const PrimitiveRecord& r : records) {
        if (r.skin < 0) {
            // A rigid node's primitive follows its node: the vertices are baked at the rest
            // transform, so the joint matrix is global × rest⁻¹.
            if (r.node < 0) continue;
            auto [it, fresh] = rigidEntry.try_emplace(r.node, uint32_t(rig.palette.size()));
            if (fresh) {
                if (rig.palette.size() + 1 > size_t(kMaxJoints))
                    throw Error(
                        "{}: the mesh needs more than {} joints (skin joints and moving nodes), "
                        "more than the GPU deformation supports",
                        file, kMaxJoints);
                rig.palette.push_back({r.node, glm::mat4(glm::inverse(r.world))});
            }
            for (uint32_t v = 0; v < r.count; ++v) rig.joints[r.base + v] = glm::uvec4(it->second);
            continue;
        }
        const tinygltf::Primitive& p = *r.prim;
        if (attribute(p, "JOINTS_1") >= 0 || attribute(p, "WEIGHTS_1") >= 0)
            throw Error(
                "{}: a primitive of node {} has JOINTS_1 / WEIGHTS_1; dermis skins with at most 4 "
                "weights per vertex",
                file, r.node);
        const int jIndex = attribute(p, "JOINTS_0"), wIndex = attribute(p, "WEIGHTS_0");
        if (jIndex < 0 && wIndex < 0) {
            // glTF requires both on a skinned primitive; without either, the vertices stay in
            // the bind pose (as dermis always took skinned meshes): a palette entry that
            // never moves (node −1).
            if (staticEntry < 0) {
                if (rig.palette.size() + 1 > size_t(kMaxJoints))
                    throw Error(
                        "{}: the mesh needs more than {} joints, more than the GPU "
                        "deformation supports",
                        file, kMaxJoints);
                staticEntry = int(rig.palette.size());
                rig.palette.push_back({-1, glm::mat4(1.0f)});
            }
            for (uint32_t v = 0; v < r.count; ++v)
                rig.joints[r.base + v] = glm::uvec4(uint32_t(staticEntry));
            continue;
        }
        if (jIndex < 0 || wIndex < 0)
            throw Error("{}: node {} is skinned but its primitive has no {}", file, r.node,
                        jIndex < 0 ? "JOINTS_0" : "WEIGHTS_0");
        const int jType = reader.componentType(jIndex, "JOINTS_0");
        if (jType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            jType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
            throw Error("{}: accessor {} (JOINTS_0) must be UNSIGNED_BYTE or UNSIGNED_SHORT", file,
                        jIndex);
        const std::vector<float> js = reader.readFloats(jIndex, TINYGLTF_TYPE_VEC4, "JOINTS_0");
        const std::vector<float> ws = reader.readFloats(wIndex, TINYGLTF_TYPE_VEC4, "WEIGHTS_0");
        if (js.size() / 4 != r.count || ws.size() / 4 != r.count)
            throw Error(
                "{}: a skinned primitive of node {} has {} vertices but {} JOINTS_0 and {} "
                "WEIGHTS_0",
                file, r.node, r.count, js.size() / 4, ws.size() / 4);
        const tinygltf::Skin& skin = model.skins[size_t(r.skin)];
        const uint32_t base = uint32_t(skinBase[size_t(r.skin)]);
        for (uint32_t v = 0; v < r.count; ++v) {
            glm::vec4 w(ws[4 * v], ws[4 * v + 1], ws[4 * v + 2], ws[4 * v + 3]);
            float sum = 0.0f;
            for (int k = 0; k < 4; ++k) {
                if (!std::isfinite(w[k]) || w[k] < 0.0f)
                    throw Error("{}: vertex {} of node {} has a negative or NaN skin weight", file,
                                v, r.node);
                sum += w[k];
            }
            if (!(sum > 1e-6f))
                throw Error("{}: vertex {} of node {} has skin weights summing to 0", file, v,
                            r.node);
            w /= sum;
            glm::uvec4 j(0);
            for (int k = 0; k < 4; ++k) {
                const float index = js[4 * v + size_t(k)];
                if (w[k] > 0.0f && index >= float(skin.joints.size()))
                    throw Error("{}: vertex {} of node {} uses joint {}, but skin {} has {} joints",
                                file, v, r.node, index, r.skin, skin.joints.size());
                j[k] = w[k] > 0.0f ? base + uint32_t(index) : base;
            }
            rig.joints[r.base + v] = j;
            rig.weights[r.base + v] = w;
        }
    }

    // Morph targets: dense deltas, transformed like the vertices were. Bounded before any
    // is allocated: a hostile file with many vertices and targets would otherwise ask for
    // hundreds of GiB (2^24 vertex-targets: 32 targets of 512 Ki vertices, 0.6 GiB here).
    size_t targetCount = 0;
    for (const PrimitiveRecord& r : records) targetCount += r.prim->targets.size();
    if (targetCount > 0 && double(targetCount) * double(vertexCount) > double(1 << 24))
        throw Error(
            "{}: {} morph targets over {} vertices need {} vertex deltas, more than dermis takes "
            "({})",
            file, targetCount, vertexCount, double(targetCount) * double(vertexCount), 1 << 24);
    for (const PrimitiveRecord& r : records) {
        const glm::dmat3 linear(r.world);
        const glm::dmat3 normalMatrix = glm::inverseTranspose(linear);
        for (size_t t = 0; t < r.prim->targets.size(); ++t) {
            if (rig.morphs.size() >= size_t(kMaxMorphTargets))
                throw Error(
                    "{}: the mesh has more than {} morph targets, more than dermis supports", file,
                    kMaxMorphTargets);
            const auto& target = r.prim->targets[t];
            MorphTarget m;
            m.node = r.node;
            m.index = int(t);
            for (const auto& [name, index] : target) {
                std::vector<glm::vec3>* out = name == "POSITION"  ? &m.position
                                              : name == "NORMAL"  ? &m.normal
                                              : name == "TANGENT" ? &m.tangent
                                                                  : nullptr;
                if (!out) continue;  // other attributes (TEXCOORD_n, COLOR_n) do not move skin
                const std::vector<float> d =
                    reader.readFloats(index, TINYGLTF_TYPE_VEC3, "morph target");
                if (d.size() / 3 != r.count)
                    throw Error(
                        "{}: morph target {} ({}) of node {} has {} elements for {} vertices", file,
                        t, name, r.node, d.size() / 3, r.count);
                out->assign(vertexCount, glm::vec3(0.0f));
                const glm::dmat3& mat = name == "NORMAL" ? normalMatrix : linear;
                for (uint32_t v = 0; v < r.count; ++v) {
                    const glm::vec3 delta = glm::vec3(mat * glm::dvec3(vec3At(d, v)));
                    if (!isFinite(delta))
                        throw Error("{}: morph target {} ({}) has a NaN or Inf delta", file, t,
                                    name);
                    (*out)[r.base + v] = delta;
                }
            }
            rig.morphs.push_back(std::move(m));
        }
    }

    // Animations (glTF §3.11).
    for (size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& src = model.animations[a];
        Animation anim;
        anim.name = src.name;
        for (size_t s = 0; s < src.samplers.size(); ++s) {
            const auto& smp = src.samplers[s];
            AnimSampler out;
            if (smp.interpolation.empty() || smp.interpolation == "LINEAR")
                out.interpolation = Interpolation::Linear;
            else if (smp.interpolation == "STEP")
                out.interpolation = Interpolation::Step;
            else if (smp.interpolation == "CUBICSPLINE")
                out.interpolation = Interpolation::CubicSpline;
            else
                throw Error("{}: animation {} sampler {} has interpolation {}", file, a, s,
                            base::quotedInput(smp.interpolation));
            out.input = reader.readFloats(smp.input, TINYGLTF_TYPE_SCALAR, "animation input");
            if (out.input.empty())
                throw Error("{}: animation {} sampler {} has no keys", file, a, s);
            for (size_t k = 0; k < out.input.size(); ++k)
                if (!std::isfinite(out.input[k]) || (k > 0 && !(out.input[k] > out.input[k - 1])))
                    throw Error(
                        "{}: animation {} sampler {} has key times that are not finite and "
                        "strictly increasing",
                        file, a, s);
            anim.duration = std::max(anim.duration, out.input.back());
            anim.samplers.push_back(std::move(out));
        }
        for (size_t c = 0; c < src.channels.size(); ++c) {
            const auto& ch = src.channels[c];
            AnimChannel out;
            if (ch.sampler < 0 || size_t(ch.sampler) >= src.samplers.size())
                throw Error("{}: animation {} channel {} refers to sampler {}, but it has {}", file,
                            a, c, ch.sampler, src.samplers.size());
            if (ch.target_node < 0) continue;  // no target node: ignored (glTF §3.11)
            if (size_t(ch.target_node) >= nodeCount)
                throw Error("{}: animation {} channel {} targets node {}, but the file has {}",
                            file, a, c, ch.target_node, nodeCount);
            out.node = ch.target_node;
            out.sampler = ch.sampler;
            int components = 3, type = TINYGLTF_TYPE_VEC3;
            if (ch.target_path == "translation") {
                out.path = AnimPath::Translation;
            } else if (ch.target_path == "rotation") {
                out.path = AnimPath::Rotation;
                components = 4;
                type = TINYGLTF_TYPE_VEC4;
            } else if (ch.target_path == "scale") {
                out.path = AnimPath::Scale;
            } else if (ch.target_path == "weights") {
                out.path = AnimPath::Weights;
                components = int(rig.nodes[size_t(out.node)].weights.size());
                type = TINYGLTF_TYPE_SCALAR;
                if (components == 0)
                    throw Error(
                        "{}: animation {} channel {} animates the weights of node {}, which has "
                        "no morph targets",
                        file, a, c, out.node);
            } else {
                throw Error("{}: animation {} channel {} has target path {}", file, a, c,
                            base::quotedInput(ch.target_path));
            }
            if (rig.nodes[size_t(out.node)].hasMatrix && out.path != AnimPath::Weights)
                throw Error(
                    "{}: animation {} channel {} animates node {}, which has a matrix (glTF: "
                    "animated nodes use translation, rotation, scale)",
                    file, a, c, out.node);
            AnimSampler& smp = anim.samplers[size_t(ch.sampler)];
            const std::vector<float> values = reader.readFloats(
                src.samplers[size_t(ch.sampler)].output, type, "animation output");
            const size_t perKey =
                size_t(components) * (smp.interpolation == Interpolation::CubicSpline ? 3 : 1);
            if (values.size() != smp.input.size() * perKey)
                throw Error(
                    "{}: animation {} sampler {} has {} output numbers for {} keys (expected {})",
                    file, a, ch.sampler, values.size(), smp.input.size(),
                    smp.input.size() * perKey);
            for (float v : values)
                if (!std::isfinite(v))
                    throw Error("{}: animation {} sampler {} has a NaN or Inf output", file, a,
                                ch.sampler);
            if (!smp.output.empty() && smp.output != values)
                throw Error("{}: animation {} sampler {} is shared by channels of different types",
                            file, a, ch.sampler);
            smp.output = values;
            anim.channels.push_back(out);
        }
        rig.animations.push_back(std::move(anim));
    }
    return rig;
}

}  // namespace dermis::io::detail
