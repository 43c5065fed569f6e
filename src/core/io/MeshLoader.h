#pragma once
// Meshes in from files (glTF 2.0, OBJ), procedural meshes, and tangent generation.
//
// Every mesh that comes out of here follows dermis::Mesh's conventions (Mesh.h): one
// triangle list, object-space positions in scene units, unit normals, TEXCOORD_0 with
// glTF's v (v = 0 is the image's top row), bounds computed, and a unit tangent along +u
// with w = ±1 chosen so that
//     bitangent = cross(normal, tangent.xyz) * tangent.w
// points along −v, i.e. toward the image's top row. Generated tangents are MikkTSpace
// (MikkTSpace.h) in the glTF convention (MikkTSpace as Blender runs it, on v-up UVs),
// the frame bakers bake normal maps in, so a tangent-space normal map
// with +Y up (green = up in the image, OpenGL style) decodes as
//     n = normalize(mat3(T, B, N) * (2 * texel - 1)).
// A flat plane in XY facing +Z with u along +X therefore gets tangent (1, 0, 0, +1).
//
// Texture-space diffusion rasterises the mesh at its UVs, so UVs are required; normals
// are required too (dermis does not invent a shading model's smoothing groups). Both
// missing → Error naming the file. Other bad input (NaN/Inf, indices out of range,
// truncated or corrupt files, no triangles) → Error, never a crash.
#include <filesystem>

#include "core/scene/Mesh.h"

namespace dermis::io {

// Dispatches on the extension (case-insensitive):
//   .gltf / .glb  tinygltf. All triangle primitives (TRIANGLES, STRIP, FAN; points and
//                 lines are skipped) of all meshes reachable from the default scene (or
//                 scene 0, or every mesh when the file has no scene), with node
//                 transforms applied; winding is flipped under mirroring transforms.
//                 Skinned meshes are taken in their bind pose: as glTF prescribes, the
//                 node transform of a skinned mesh is ignored and skinning is not run.
//                 TANGENT is used when present, otherwise generated (MikkTSpace;
//                 vertices may be split, see computeTangents). Images are not
//                 decoded. KHR_mesh_quantization is supported (integer and normalized
//                 attributes dequantized); any other extension in extensionsRequired
//                 (Draco, meshopt, ...) → Error. Buffer and image URIs must be data:
//                 URIs or relative names inside the file's folder; accessors are
//                 bounds-checked before anything is allocated for them.
//   .obj          tinyobjloader; polygons triangulated; corners deduplicated by their
//                 (v, vt, vn) index triple; v flipped (v' = 1 − v) to glTF's convention;
//                 tangents generated (MikkTSpace). Materials are not read.
// Mesh::name is the file name.
Mesh loadMesh(const std::filesystem::path& path);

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

// A rectangle in the XY plane, centred on the origin, facing +Z (counter-clockwise seen
// from +Z): x in [−sizeX/2, sizeX/2], y in [−sizeY/2, sizeY/2] (scene units), split into
// segX × segY quads. UVs span [0, 1]²: u = 0 at −X, v = 0 at the top edge (+Y).
// Tangents are exact: (1, 0, 0, +1). Throws Error for non-positive sizes or segment
// counts outside [1, 4096].
Mesh makePlane(float sizeX, float sizeY, int segX, int segY);

// A UV sphere of `radius` scene units centred on the origin: `segments` columns around
// Y (≥ 3), `rings` rows from pole to pole (≥ 2), both ≤ 4096. u runs around the
// equator with the seam (u = 0 and u = 1, duplicated vertices) at −Z and u = 0.5 at +Z;
// v = 0 at the north pole (+Y), v = 1 at the south pole. Pole caps are single triangles
// per segment (no zero-area triangles). Tangents are exact: along +u, w = +1.
Mesh makeSphere(float radius, int segments, int rings);

// The unit cube [−0.5, 0.5]³ (scale it to a box or a slab with transform.scale): six
// flat faces with their own vertices and normals, each its own UV island in a 3 × 2
// atlas (+X, −X, +Y on the top row, −Y, +Z, −Z below, left to right),
// islands inset by 1/16 of a cell. Counter-clockwise seen from outside; exact tangents
// along +u (w = +1).
Mesh makeCube();

}  // namespace dermis::io
