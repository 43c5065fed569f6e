#pragma once
// Tangent generation and bounds for a dermis::Mesh.
//
// Tangents in dermis follow one convention (Vertex::tangentObject, Mesh.h): a unit tangent
// along +u with w = ±1 chosen so that
//     bitangent = cross(normal, tangent.xyz) * tangent.w
// points along −v, i.e. toward the image's top row. Generated tangents are MikkTSpace
// (MikkTSpace.h) in the glTF convention (MikkTSpace as Blender runs it, on v-up UVs),
// the frame bakers bake normal maps in, so a tangent-space normal map
// with +Y up (green = up in the image, OpenGL style) decodes as
//     n = normalize(mat3(T, B, N) * (2 * texel - 1)).
// A flat plane in XY facing +Z with u along +X therefore gets tangent (1, 0, 0, +1).
#include "dermis/asset/Mesh.h"

namespace dermis::asset {

// (Re)computes tangentObject for every vertex from positions, normals and UVs: MikkTSpace
// (MikkTSpace.h, computeMikkTSpaceTangents), in the convention above, so normal maps
// baked by Blender, Substance or xNormal decode as baked. A vertex whose triangles
// disagree (mirrored UVs meet there) is split into copies, one per tangent frame, and
// the triangles re-indexed: the mesh may gain vertices. Triangles with degenerate UVs
// take their group's frame; a vertex that no frame reaches gets a unit vector
// perpendicular to its normal (w = +1). Indices must be in range (loaders validate them).
void computeTangents(Mesh& mesh);

// Recomputes boundsMin / boundsMax from the vertex positions (zero for an empty mesh).
void computeBounds(Mesh& mesh);

}  // namespace dermis::asset
