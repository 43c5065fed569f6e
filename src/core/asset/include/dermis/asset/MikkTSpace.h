#pragma once
// MikkTSpace tangents: the per-vertex tangent frames of Morten Mikkelsen's thesis
// "Simulation of Wrinkled Surfaces Revisited" (2008), computed as its reference
// implementation computes them. Blender, Substance and xNormal bake tangent-space normal
// maps in this frame; a map decodes into the normals it was baked from only when the
// renderer rebuilds the very same frame, so "close" (per-vertex sums) is not enough.
//
// What the reference does, and so what this does:
//   1. Corners with equal position, normal and UV are one vertex, whatever their index
//      (so an unindexed triangle soup gets the same frames as its indexed mesh).
//   2. Each triangle gets its tangent dP/du and bitangent dP/dv' from its positions and
//      UVs, and an orientation: the sign of its signed UV area. Triangles with zero UV
//      area have no frame of their own.
//   3. Around each vertex, the triangles that reach one another across edges at that
//      vertex and share its orientation form a group (a UV-free triangle joins the first
//      group that reaches it). Mirrored UVs meeting at a vertex make two groups.
//   4. A group's tangent is the sum of its triangles' tangents, each projected onto the
//      vertex normal's plane, normalised, and weighted by the triangle's corner angle at
//      the vertex (measured in that plane); normalised. w = +1 for a positive UV area.
//   5. Triangles with two corners at one position take, corner by corner, the frame of
//      the first proper triangle at that vertex. A corner that no frame reaches gets +X
//      made perpendicular to its normal (the reference's default, which it leaves
//      unprojected), w = +1.
//
// UVs are fed as (u, 1 − v): MikkTSpace as Blender runs it, on v-up UVs, which is the
// convention of Tangents.h (tangent along +u; cross(normal, tangent) * w toward v = 0).
#include <cstdint>
#include <vector>

#include "dermis/asset/Mesh.h"

namespace dermis::asset {

// Sets tangentObject on every vertex of `mesh` from its positions, unit normals, UVs and
// triangles. Where the corners of one vertex end up with different frames (mirrored UVs
// meeting there, or fans that touch only at the vertex), the vertex is split: copies are
// appended and those triangles re-indexed, so the mesh may grow. Returns, for each vertex
// of the result, the input vertex it came from; the first ones are the input vertices,
// in order. Vertices with keepTangent[i] set (a file gave their tangents) keep the
// tangent they have and are never split. Triangles with an index out of range are left
// alone.
std::vector<uint32_t> computeMikkTSpaceTangents(Mesh& mesh,
                                                const std::vector<bool>& keepTangent = {});

}  // namespace dermis::asset
