#include "dermis/reference/MeshBoundary.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <unordered_map>

#include "TriangleGeometry.h"
#include "dermis/asset/Weld.h"
#include "dermis/base/Error.h"

namespace dermis::reference {

ClosednessReport checkClosed(std::span<const glm::vec3> positions,
                             std::span<const uint32_t> indices) {
    const std::vector<uint32_t> id = weldPositions(positions);
    // Directed edge (a, b) → how many triangles run along it, and one original pair.
    struct Use {
        uint32_t count = 0, va = 0, vb = 0;
    };
    std::unordered_map<uint64_t, Use> directed;
    directed.reserve(indices.size());
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const uint32_t v[3] = {indices[t], indices[t + 1], indices[t + 2]};
        const uint32_t w[3] = {id[v[0]], id[v[1]], id[v[2]]};
        if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) continue;  // no area
        for (int e = 0; e < 3; ++e) {
            Use& u = directed[(uint64_t(w[e]) << 32) | w[(e + 1) % 3]];
            ++u.count;
            u.va = v[e];
            u.vb = v[(e + 1) % 3];
        }
    }
    ClosednessReport r;
    bool haveExample = false;
    for (const auto& [key, use] : directed) {
        const uint64_t reverse = (key << 32) | (key >> 32);
        const auto it = directed.find(reverse);
        const uint32_t back = it == directed.end() ? 0 : it->second.count;
        if (use.count == 1 && back == 1) continue;
        if (back == 0)
            ++r.openEdges;
        else
            ++r.nonManifoldEdges;
        if (!haveExample) {
            r.exampleA = glm::dvec3(positions[use.va]);
            r.exampleB = glm::dvec3(positions[use.vb]);
            haveExample = true;
        }
    }
    return r;
}

MeshBoundary::MeshBoundary(std::span<const glm::vec3> positionsMm,
                           std::span<const uint32_t> indices, const std::string& name) {
    if (indices.empty() || indices.size() % 3 != 0)
        throw Error("{}: no triangles (or an index count not a multiple of 3)", name);
    for (uint32_t i : indices)
        if (i >= positionsMm.size())
            throw Error("{}: index {} out of range ({} vertices)", name, i, positionsMm.size());
    const ClosednessReport closed = checkClosed(positionsMm, indices);
    if (!closed.closed())
        throw Error(
            "{}: the mesh is not closed ({} edge(s) border a hole, {} are shared by more than "
            "two triangles or run one way twice; one from ({:.4g}, {:.4g}, {:.4g}) to ({:.4g}, "
            "{:.4g}, {:.4g}) mm); a volume walk needs a closed surface",
            name, closed.openEdges, closed.nonManifoldEdges, closed.exampleA.x, closed.exampleA.y,
            closed.exampleA.z, closed.exampleB.x, closed.exampleB.y, closed.exampleB.z);

    mFaceNormals = detail::faceNormals(positionsMm, indices);
    double volume6 = 0.0;
    for (size_t t = 0; t < mFaceNormals.size(); ++t) {
        const glm::dvec3 p0(positionsMm[indices[3 * t]]), p1(positionsMm[indices[3 * t + 1]]),
            p2(positionsMm[indices[3 * t + 2]]);
        volume6 += glm::dot(p0, glm::cross(p1, p2));
    }
    if (!std::isfinite(volume6) || volume6 == 0.0)
        throw Error("{}: the closed mesh encloses no volume", name);
    if (volume6 < 0.0)  // wound inward: the face normals point in
        for (glm::dvec3& n : mFaceNormals) n = -n;
    mVolumeMm3 = std::abs(volume6) / 6.0;
    mEpsilonMm = detail::surfaceEpsilonMm(positionsMm);
    mScene = std::make_unique<raycast::TriangleScene>(positionsMm, indices, name,
                                                      raycast::BuildQuality::Fast, true);
}

std::optional<BoundaryHit> MeshBoundary::exit(const glm::dvec3& originMm,
                                              const glm::dvec3& direction, double maxDistanceMm,
                                              bool fromSurface) const {
    double start = fromSurface ? mEpsilonMm : 0.0;
    // A face seen from its outside (a ray through a crack, or rounding at an edge) is not
    // this medium's exit: look past it.
    for (int attempt = 0; attempt < 8; ++attempt) {
        const auto hit = mScene->closestHit(originMm, direction, start, maxDistanceMm);
        if (!hit) return std::nullopt;
        const glm::dvec3& n = mFaceNormals[hit->triangle];
        if (glm::dot(n, direction) > 0.0) return BoundaryHit{hit->distance, n, hit->triangle};
        start = hit->distance + mEpsilonMm;
    }
    return std::nullopt;
}

}  // namespace dermis::reference
