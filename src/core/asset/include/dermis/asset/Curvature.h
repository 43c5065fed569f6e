#pragma once
// Per-vertex curvature for pre-integrated skin (Penner & Borshukov 2011): the radius of the
// ring its LUT integrates over. Computed once from the mesh, not per pixel from screen-space
// derivatives of the normal and position (Penner's fwidth(N)/fwidth(P)): those are constant
// over each triangle of a faceted mesh and change with distance and MSAA, while a vertex
// value interpolates smoothly and stays put as the camera moves.
#include <glm/mat4x4.hpp>
#include <vector>

#include "dermis/asset/Mesh.h"

namespace dermis {

// |H|, the magnitude of the mean curvature (k1 + k2)/2, at each vertex, in 1/(world unit)
// after `model` (pass its linear part: translation changes nothing, and far from the origin
// float world positions lose the precision the seam weld needs): for each edge ab, the normal
// curvature along it, κ_ab = (n_a − n_b)·(p_a − p_b) / |p_a − p_b|² (exact, 1/r, on a sphere of
// radius r), averaged over the edges at the vertex with cotangent weights (each edge's share of the
// vertex's dual area: the mean over directions of the normal curvature, which is H), then smoothed
// by `smoothingPasses` rounds of averaging with the edge neighbours. Vertices at one position (UV
// seams, welded by weldPositions) share one value, so a seam shows no step. Signed first, then |·|:
// on a scanned surface the pores' and the scanner's small ripples cancel in the signed mean rather
// than add up. A concave ring scatters like a convex one of the same radius (the ring integral is
// even in x), hence the magnitude. Degenerate edges (coincident ends) are skipped; an isolated
// vertex reads 0 (flat).
std::vector<float> vertexMeanCurvature(const Mesh& mesh, const glm::mat4& model,
                                       int smoothingPasses = 2);

}  // namespace dermis
