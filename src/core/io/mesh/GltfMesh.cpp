// glTF meshes in: the triangle primitives of the scene's nodes flattened onto one
// dermis::Mesh (node transforms applied, winding flipped under mirroring, attributes
// dequantized), then validated, rigged (GltfRig.h) and given tangents.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "dermis/asset/MikkTSpace.h"
#include "dermis/asset/Rig.h"
#include "dermis/base/Error.h"
#include "dermis/base/MessageText.h"
#include "mesh/GltfDocument.h"
#include "mesh/GltfRig.h"
#include "mesh/MeshFormats.h"
#include "mesh/MeshValidation.h"

namespace dermis::io::detail {
namespace fs = std::filesystem;

namespace {

// A unit vector perpendicular to unit vector n: Gram–Schmidt of the axis least
// aligned with n.
glm::vec3 anyPerpendicular(const glm::vec3& n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(axis - n * glm::dot(n, axis));
}

// Appends one glTF primitive, transformed to the mesh's object space by `world`.
// `hasTangent` records which vertices came with a usable TANGENT.
void appendPrimitive(const GltfReader& reader, const tinygltf::Primitive& prim,
                     const glm::dmat4& world, const std::string& file, Mesh& mesh,
                     std::vector<bool>& hasTangent) {
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
        return;  // points and lines are not surfaces: nothing to diffuse light over

    auto attribute = [&](const char* name) {
        const auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
    };
    const int posIndex = attribute("POSITION"), normalIndex = attribute("NORMAL"),
              uvIndex = attribute("TEXCOORD_0"), tangentIndex = attribute("TANGENT");
    if (posIndex < 0) throw Error("{}: a mesh primitive has no POSITION", file);
    if (uvIndex < 0) throw Error(fmt::runtime(kNoUvsMessage), file);
    if (normalIndex < 0) throw Error(fmt::runtime(kNoNormalsMessage), file);

    reader.checkVertexFormat(posIndex, "POSITION");
    reader.checkVertexFormat(normalIndex, "NORMAL");
    reader.checkVertexFormat(uvIndex, "TEXCOORD_0");
    if (tangentIndex >= 0) reader.checkVertexFormat(tangentIndex, "TANGENT");
    const std::vector<float> positions =
        reader.readFloats(posIndex, TINYGLTF_TYPE_VEC3, "POSITION");
    const std::vector<float> normals = reader.readFloats(normalIndex, TINYGLTF_TYPE_VEC3, "NORMAL");
    const std::vector<float> uvs = reader.readFloats(uvIndex, TINYGLTF_TYPE_VEC2, "TEXCOORD_0");
    const std::vector<float> tangents =
        tangentIndex >= 0 ? reader.readFloats(tangentIndex, TINYGLTF_TYPE_VEC4, "TANGENT")
                          : std::vector<float>{};
    const size_t count = positions.size() / 3;
    if (normals.size() / 3 != count || uvs.size() / 2 != count ||
        (!tangents.empty() && tangents.size() / 4 != count))
        throw Error(
            "{}: a mesh primitive's attributes have different counts (POSITION {}, "
            "NORMAL {}, TEXCOORD_0 {})",
            file, count, normals.size() / 3, uvs.size() / 2);
    if (count == 0) return;

    std::vector<uint32_t> order;
    if (prim.indices >= 0) {
        order = reader.readIndices(prim.indices);
    } else {
        order.resize(count);
        for (size_t i = 0; i < count; ++i) order[i] = uint32_t(i);
    }
    for (size_t i = 0; i < order.size(); ++i)
        if (order[i] >= count)
            throw Error("{}: index {} (= {}) is out of range: the primitive has {} vertices", file,
                        i, order[i], count);

    // Triangle corners in glTF's winding for each mode (glTF 2.0 §3.7.2.1).
    std::vector<uint32_t> corners;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        corners.assign(order.begin(), order.begin() + ptrdiff_t(order.size() / 3 * 3));
    } else if (order.size() >= 3) {
        corners.reserve((order.size() - 2) * 3);
        for (size_t i = 0; i + 2 < order.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                const bool odd = i % 2 == 1;
                corners.insert(corners.end(),
                               {order[odd ? i + 1 : i], order[odd ? i : i + 1], order[i + 2]});
            } else {
                corners.insert(corners.end(), {order[i + 1], order[i + 2], order[0]});
            }
        }
    }

    const glm::dmat3 linear(world);
    const double det = glm::determinant(linear);
    if (!(std::abs(det) > 1e-300)) return;  // zero scale: the instance is invisible
    const glm::dmat3 normalMatrix = glm::inverseTranspose(linear);
    const bool mirrored = det < 0.0;

    if (uint64_t(mesh.vertices.size()) + count > std::numeric_limits<uint32_t>::max())
        throw Error("{}: mesh has more than 2^32 vertices", file);
    const uint32_t base = uint32_t(mesh.vertices.size());
    mesh.vertices.reserve(mesh.vertices.size() + count);
    for (size_t i = 0; i < count; ++i) {
        Vertex v;
        const glm::dvec3 p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
        v.posObject = glm::vec3(world * glm::dvec4(p, 1.0));
        const glm::dvec3 n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        v.normalObject = glm::vec3(normalMatrix * n);  // normalised in validateMesh
        v.uv = glm::vec2(uvs[2 * i], uvs[2 * i + 1]);
        bool usable = false;
        if (!tangents.empty()) {
            const glm::dvec3 t(tangents[4 * i], tangents[4 * i + 1], tangents[4 * i + 2]);
            const glm::vec3 tw = glm::vec3(linear * t);
            const float w = tangents[4 * i + 3];
            const float length = glm::length(tw);
            if (isFinite(tw) && std::isfinite(w) && length > 1e-20f) {
                // A mirroring transform flips the handedness of the tangent frame.
                v.tangentObject = glm::vec4(tw / length, (w < 0.0f) != mirrored ? -1.0f : 1.0f);
                usable = true;
            }
        }
        mesh.vertices.push_back(v);
        hasTangent.push_back(usable);
    }
    mesh.indices.reserve(mesh.indices.size() + corners.size());
    for (size_t t = 0; t + 2 < corners.size(); t += 3) {
        // glTF: a negative determinant reverses the winding (glTF 2.0 §3.7.4).
        mesh.indices.push_back(base + corners[t]);
        mesh.indices.push_back(base + corners[mirrored ? t + 2 : t + 1]);
        mesh.indices.push_back(base + corners[mirrored ? t + 1 : t + 2]);
    }
}

}  // namespace

Mesh loadGltf(const fs::path& path) {
    const std::string file = base::displayPath(path);
    const tinygltf::Model model = loadGltfModel(path, file);

    GltfReader reader(model, file);
    Mesh mesh;
    mesh.name = path.filename().string();
    std::vector<bool> hasTangent;
    std::vector<PrimitiveRecord> records;
    auto appendMesh = [&](int meshIndex, const glm::dmat4& world, int node = -1, int skin = -1) {
        if (meshIndex < 0 || size_t(meshIndex) >= model.meshes.size())
            throw Error("{}: a node refers to mesh {}, but the file has {}", file, meshIndex,
                        model.meshes.size());
        for (const auto& prim : model.meshes[size_t(meshIndex)].primitives) {
            const size_t before = mesh.vertices.size();
            appendPrimitive(reader, prim, world, file, mesh, hasTangent);
            if (mesh.vertices.size() > before)
                records.push_back({node, skin, meshIndex, &prim, world, uint32_t(before),
                                   uint32_t(mesh.vertices.size() - before)});
        }
    };

    if (model.scenes.empty()) {
        // A file without scenes is a library of meshes; take them all, untransformed.
        for (size_t m = 0; m < model.meshes.size(); ++m) appendMesh(int(m), glm::dmat4(1.0));
    } else {
        const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (size_t(sceneIndex) >= model.scenes.size())
            throw Error("{}: default scene {} does not exist (the file has {})", file, sceneIndex,
                        model.scenes.size());
        // Iterative walk: a hostile file cannot overflow the stack, and a node reached
        // twice means the hierarchy is not a tree (which glTF requires) — or a cycle.
        std::vector<char> visited(model.nodes.size(), 0);
        std::vector<std::pair<int, glm::dmat4>> stack;
        for (int root : model.scenes[size_t(sceneIndex)].nodes)
            stack.emplace_back(root, glm::dmat4(1.0));
        while (!stack.empty()) {
            const auto [nodeIndex, parent] = stack.back();
            stack.pop_back();
            if (nodeIndex < 0 || size_t(nodeIndex) >= model.nodes.size())
                throw Error("{}: the scene refers to node {}, but the file has {}", file, nodeIndex,
                            model.nodes.size());
            if (visited[size_t(nodeIndex)])
                throw Error("{}: node {} is reached twice; the node hierarchy must be a tree", file,
                            nodeIndex);
            visited[size_t(nodeIndex)] = 1;
            const tinygltf::Node& node = model.nodes[size_t(nodeIndex)];
            const glm::dmat4 world = parent * nodeTransform(node, file, size_t(nodeIndex));
            // glTF: a skinned mesh's own node transform is ignored; in the bind pose its
            // vertices are where the file stores them.
            if (node.mesh >= 0)
                appendMesh(node.mesh, node.skin >= 0 ? glm::dmat4(1.0) : world, nodeIndex,
                           node.skin);
            for (int child : node.children) stack.emplace_back(child, world);
        }
    }
    if (mesh.vertices.empty() || mesh.indices.empty())
        throw Error("{}: glTF has no triangle meshes in its scene", file);

    validateMesh(mesh, file);
    // Skins, morph targets and animations, read before tangents are generated (which may
    // split vertices; the rig's per-vertex arrays follow the split below).
    std::shared_ptr<Rig> rig;
    const bool deforms = !model.animations.empty() ||
                         std::any_of(records.begin(), records.end(), [](const PrimitiveRecord& r) {
                             return r.skin >= 0 || !r.prim->targets.empty();
                         });
    if (deforms && !model.scenes.empty())
        rig = std::make_shared<Rig>(buildRig(model, reader, records, mesh, file));
    // Generate tangents where the file gave none (splitting only those vertices), keep
    // the ones it gave.
    if (std::find(hasTangent.begin(), hasTangent.end(), false) != hasTangent.end()) {
        const std::vector<uint32_t> origin = asset::computeMikkTSpaceTangents(mesh, hasTangent);
        if (rig) remapRigVertices(*rig, origin);
    }
    mesh.rig = rig;
    // A given tangent need not be perpendicular to the normal after a non-uniform scale.
    for (Vertex& v : mesh.vertices) {
        glm::vec3 t = glm::vec3(v.tangentObject);
        t -= v.normalObject * glm::dot(v.normalObject, t);
        const float length = glm::length(t);
        t = length > 1e-6f ? t / length : anyPerpendicular(v.normalObject);
        v.tangentObject = glm::vec4(t, v.tangentObject.w < 0.0f ? -1.0f : 1.0f);
    }
    return mesh;
}

}  // namespace dermis::io::detail
