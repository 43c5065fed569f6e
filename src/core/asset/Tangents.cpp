// computeTangents (MikkTSpace) and computeBounds.
#include "dermis/asset/Tangents.h"

#include <glm/common.hpp>

#include "dermis/asset/MikkTSpace.h"

namespace dermis::asset {

void computeBounds(Mesh& mesh) {
    if (mesh.vertices.empty()) {
        mesh.boundsMin = mesh.boundsMax = glm::vec3(0.0f);
        return;
    }
    mesh.boundsMin = mesh.boundsMax = mesh.vertices.front().posObject;
    for (const Vertex& v : mesh.vertices) {
        mesh.boundsMin = glm::min(mesh.boundsMin, v.posObject);
        mesh.boundsMax = glm::max(mesh.boundsMax, v.posObject);
    }
}

void computeTangents(Mesh& mesh) {
    computeMikkTSpaceTangents(mesh);
}

}  // namespace dermis::asset
