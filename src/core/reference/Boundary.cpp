#include "dermis/reference/Boundary.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace dermis::reference {

std::optional<BoundaryHit> HalfSpace::exit(const glm::dvec3& originMm, const glm::dvec3& direction,
                                           double maxDistanceMm, bool) const {
    if (direction.z <= 0.0) return std::nullopt;
    const double t = std::max(0.0, -originMm.z) / direction.z;
    if (t > maxDistanceMm) return std::nullopt;
    return BoundaryHit{t, {0.0, 0.0, 1.0}};
}

std::optional<BoundaryHit> Slab::exit(const glm::dvec3& originMm, const glm::dvec3& direction,
                                      double maxDistanceMm, bool) const {
    // Each face is left only moving out through it, so a point on one face moving in
    // never finds the face it stands on.
    double t = 0.0;
    glm::dvec3 normal{0.0, 0.0, 1.0};
    if (direction.z > 0.0) {
        t = std::max(0.0, -originMm.z) / direction.z;
    } else if (direction.z < 0.0) {
        t = std::max(0.0, originMm.z + mThicknessMm) / -direction.z;
        normal = {0.0, 0.0, -1.0};
    } else {
        return std::nullopt;
    }
    if (t > maxDistanceMm) return std::nullopt;
    return BoundaryHit{t, normal};
}

std::optional<BoundaryHit> Sphere::exit(const glm::dvec3& originMm, const glm::dvec3& direction,
                                        double maxDistanceMm, bool) const {
    // From inside, the far root of |o + t d|² = r² is the exit: t = −b + √(b² − c).
    const double b = glm::dot(originMm, direction);
    const double c = glm::dot(originMm, originMm) - mRadiusMm * mRadiusMm;
    const double t = -b + std::sqrt(std::max(0.0, b * b - c));
    if (t > maxDistanceMm) return std::nullopt;
    const glm::dvec3 p = originMm + t * direction;
    return BoundaryHit{std::max(t, 0.0), glm::normalize(p)};
}

}  // namespace dermis::reference
