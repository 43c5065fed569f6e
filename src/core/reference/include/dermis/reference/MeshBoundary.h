#pragma once
// A closed triangle mesh as the boundary of a medium (Boundary.h), traced with Embree.
// Positions are in mm (the scene's units times units_mm, posed). The mesh must be closed
// and consistently oriented once vertices at the same position (within 10⁻⁶ of the mesh's
// extent) are welded (UV seams split vertices; they do not open the surface): every edge
// borders exactly two triangles, in opposite directions. Inward winding is detected by the signed
// volume and flipped.
#include <glm/vec3.hpp>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dermis/raycast/TriangleScene.h"
#include "dermis/reference/Boundary.h"

namespace dermis::reference {

// Edges that are not shared by exactly two oppositely directed triangles, after welding.
struct ClosednessReport {
    size_t openEdges = 0;         // bordered by one triangle (a hole)
    size_t nonManifoldEdges = 0;  // bordered by three or more, or twice in one direction
    glm::dvec3 exampleA{0.0}, exampleB{0.0};  // the first such edge's end points
    bool closed() const { return openEdges == 0 && nonManifoldEdges == 0; }
};
ClosednessReport checkClosed(std::span<const glm::vec3> positions,
                             std::span<const uint32_t> indices);

class MeshBoundary final : public Boundary {
public:
    // Throws dermis::Error naming `name` when the mesh is not closed (with an edge's end
    // points), has no volume, or Embree fails.
    MeshBoundary(std::span<const glm::vec3> positionsMm, std::span<const uint32_t> indices,
                 const std::string& name);

    std::optional<BoundaryHit> exit(const glm::dvec3& originMm, const glm::dvec3& direction,
                                    double maxDistanceMm, bool fromSurface) const override;

    double volumeMm3() const { return mVolumeMm3; }
    // Triangle t's unit normal, pointing out of the medium.
    const glm::dvec3& outwardNormal(uint32_t t) const { return mFaceNormals[t]; }
    // Crossings closer than this to an origin on the surface (exit's fromSurface) are the
    // surface the walk stands on.
    double epsilonMm() const { return mEpsilonMm; }

private:
    std::vector<glm::dvec3> mFaceNormals;  // outward, unit
    std::unique_ptr<raycast::TriangleScene> mScene;
    double mVolumeMm3 = 0.0, mEpsilonMm = 0.0;
};

}  // namespace dermis::reference
