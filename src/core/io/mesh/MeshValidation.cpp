// The validation of a freshly assembled mesh: what is harmless is repaired (normals
// normalised, zero normals replaced by their faces' normal), the rest throws Error.
#include "mesh/MeshValidation.h"

#include <cstddef>
#include <cstdint>
#include <glm/geometric.hpp>
#include <vector>

#include "dermis/asset/Tangents.h"
#include "dermis/base/Error.h"

namespace dermis::io::detail {

void validateMesh(Mesh& mesh, const std::string& file) {
    if (mesh.vertices.empty() || mesh.indices.size() < 3)
        throw Error("{}: mesh has no triangles", file);
    if (mesh.indices.size() % 3 != 0)
        throw Error("{}: index count {} is not a multiple of 3", file, mesh.indices.size());
    const size_t vertexCount = mesh.vertices.size();
    for (size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= vertexCount)
            throw Error("{}: index {} (= {}) is out of range: the mesh has {} vertices", file, i,
                        mesh.indices[i], vertexCount);

    bool anyZeroNormal = false;
    for (size_t i = 0; i < vertexCount; ++i) {
        Vertex& v = mesh.vertices[i];
        if (!isFinite(v.posObject)) throw Error("{}: vertex {} has a NaN or Inf position", file, i);
        if (!isFinite(v.normalObject))
            throw Error("{}: vertex {} has a NaN or Inf normal", file, i);
        if (!std::isfinite(v.uv.x) || !std::isfinite(v.uv.y))
            throw Error("{}: vertex {} has a NaN or Inf UV", file, i);
        const float length = glm::length(v.normalObject);
        if (length > 1e-20f && std::isfinite(length)) {
            v.normalObject /= length;
        } else {
            v.normalObject = glm::vec3(0.0f);
            anyZeroNormal = true;
        }
    }
    // A few zero normals (degenerate scan vertices) should not block loading: they take
    // the area-weighted normal of the faces around them instead.
    if (anyZeroNormal) {
        std::vector<glm::vec3> faceSum(vertexCount, glm::vec3(0.0f));
        for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
            const glm::vec3 areaNormal =
                glm::cross(mesh.vertices[b].posObject - mesh.vertices[a].posObject,
                           mesh.vertices[c].posObject - mesh.vertices[a].posObject);
            faceSum[a] += areaNormal;
            faceSum[b] += areaNormal;
            faceSum[c] += areaNormal;
        }
        for (size_t i = 0; i < vertexCount; ++i) {
            Vertex& v = mesh.vertices[i];
            if (v.normalObject != glm::vec3(0.0f)) continue;
            const float length = glm::length(faceSum[i]);
            v.normalObject =
                length > 1e-30f && std::isfinite(length) ? faceSum[i] / length : glm::vec3(0, 0, 1);
        }
    }
    asset::computeBounds(mesh);
}

}  // namespace dermis::io::detail
