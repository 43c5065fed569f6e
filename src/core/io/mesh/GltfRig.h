#pragma once
// Internal to dermis_io: the rig of a glTF file (skins, morph targets, animations; Rig.h),
// built for the one mesh its primitives were flattened onto. Used by GltfMesh.cpp.
#include <tiny_gltf.h>

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <string>
#include <vector>

#include "dermis/asset/Mesh.h"
#include "dermis/asset/Rig.h"
#include "mesh/GltfDocument.h"

namespace dermis::io::detail {

// One primitive as appended to the mesh: its vertices [base, base + count).
struct PrimitiveRecord {
    int node = -1, skin = -1, meshIndex = -1;
    const tinygltf::Primitive* prim = nullptr;
    glm::dmat4 world{1.0};
    uint32_t base = 0, count = 0;
};

// The rig's per-vertex arrays (joints, weights, morph deltas) after the mesh's vertices
// were split: vertex i takes the values of vertex origin[i] (as computeMikkTSpaceTangents
// returns it).
void remapRigVertices(Rig& rig, const std::vector<uint32_t>& origin);

// The nodes, joint palette and per-vertex joints and weights, morph targets and
// animations of `model` for `mesh`, whose vertices `records` came from. Throws Error for
// what dermis cannot deform (or what the file gets wrong).
Rig buildRig(const tinygltf::Model& model, const GltfReader& reader,
             const std::vector<PrimitiveRecord>& records, const Mesh& mesh,
             const std::string& file);

}  // namespace dermis::io::detail
