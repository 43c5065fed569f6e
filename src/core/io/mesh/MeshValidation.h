#pragma once
// Internal to dermis_io: the checks every loaded mesh passes (triangles, index ranges,
// NaN/Inf, normals), used by the glTF and OBJ loaders once a mesh is assembled.
#include <cmath>
#include <glm/vec3.hpp>
#include <string>

#include "dermis/asset/Mesh.h"

namespace dermis::io::detail {

inline bool isFinite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Checks a freshly assembled mesh, repairs what is harmless to repair, and fills in
// bounds. Throws Error for what is not.
void validateMesh(Mesh& mesh, const std::string& file);

}  // namespace dermis::io::detail
