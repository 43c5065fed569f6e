#pragma once
// The surface that closes a medium, as a volume walk asks it: where a straight flight from
// a point inside first leaves, and the outward normal there. Closed meshes answer through
// Embree; the analytic shapes here are the validation tests' media (a half-space, a
// sphere). Lengths mm.
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>

namespace dermis::reference {

struct BoundaryHit {
    double distanceMm = 0.0;  // along the unit direction, > 0
    glm::dvec3 outwardNormal{0.0, 0.0, 1.0};
    uint32_t triangle = 0;  // which triangle of a mesh was crossed (0 for analytic shapes)
};

class Boundary {
public:
    virtual ~Boundary() = default;
    // The first crossing of the boundary from `originMm` (inside) along unit `direction`
    // within maxDistanceMm, or nothing. `fromSurface`: the origin is a point of the
    // boundary itself (where the light entered or reflected), whose own crossing at
    // distance ~0 is not an exit; otherwise every crossing counts, however close.
    virtual std::optional<BoundaryHit> exit(const glm::dvec3& originMm, const glm::dvec3& direction,
                                            double maxDistanceMm, bool fromSurface) const = 0;
};

// The half-space z ≤ 0 (the medium) below the plane z = 0 (outward normal +z).
class HalfSpace final : public Boundary {
public:
    std::optional<BoundaryHit> exit(const glm::dvec3& originMm, const glm::dvec3& direction,
                                    double maxDistanceMm, bool fromSurface) const override;
};

// The slab −thicknessMm ≤ z ≤ 0: the top face z = 0 (outward normal +z) and the bottom
// face z = −thicknessMm (outward normal −z).
class Slab final : public Boundary {
public:
    explicit Slab(double thicknessMm) : mThicknessMm(thicknessMm) {}
    std::optional<BoundaryHit> exit(const glm::dvec3& originMm, const glm::dvec3& direction,
                                    double maxDistanceMm, bool fromSurface) const override;

private:
    double mThicknessMm;
};

// The ball of radius radiusMm about the origin.
class Sphere final : public Boundary {
public:
    explicit Sphere(double radiusMm) : mRadiusMm(radiusMm) {}
    std::optional<BoundaryHit> exit(const glm::dvec3& originMm, const glm::dvec3& direction,
                                    double maxDistanceMm, bool fromSurface) const override;

private:
    double mRadiusMm;
};

}  // namespace dermis::reference
