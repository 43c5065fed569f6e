#pragma once
// What MeshBoundary and ProbeSurface both derive from a triangle list in mm (private to
// the reference library).
#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace dermis::reference::detail {

// Each triangle's unit normal as wound (zero for a triangle of no area).
inline std::vector<glm::dvec3> faceNormals(std::span<const glm::vec3> positions,
                                           std::span<const uint32_t> indices) {
    std::vector<glm::dvec3> normals(indices.size() / 3);
    for (size_t t = 0; t < normals.size(); ++t) {
        const glm::dvec3 p0(positions[indices[3 * t]]), p1(positions[indices[3 * t + 1]]),
            p2(positions[indices[3 * t + 2]]);
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
        const double length = glm::length(n);
        normals[t] = length > 0.0 ? n / length : glm::dvec3(0.0);
    }
    return normals;
}

// The distance below which a ray leaving a point of the surface still sees that surface:
// Embree stores float positions, so a hit is known to about 1e-7 of the coordinates.
inline double surfaceEpsilonMm(std::span<const glm::vec3> positions) {
    if (positions.empty()) return 0.0;
    glm::dvec3 lo(positions[0]), hi = lo;
    for (const glm::vec3& p : positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    return 4e-6 * std::max({glm::length(hi - lo), glm::length(lo), glm::length(hi)});
}

}  // namespace dermis::reference::detail
