#pragma once
// Meshes in from files (glTF 2.0, OBJ).
//
// Every mesh that comes out of here follows dermis::Mesh's conventions (Mesh.h): one
// triangle list, object-space positions in scene units, unit normals, TEXCOORD_0 with
// glTF's v (v = 0 is the image's top row), bounds computed, and a unit tangent along +u
// whose bitangent points toward the image's top row, in the convention of Tangents.h
// (generated tangents are MikkTSpace, the frame bakers bake normal maps in).
//
// Texture-space diffusion rasterises the mesh at its UVs, so UVs are required; normals
// are required too (dermis does not invent a shading model's smoothing groups). Both
// missing → Error naming the file. Other bad input (NaN/Inf, indices out of range,
// truncated or corrupt files, no triangles) → Error, never a crash.
#include <filesystem>

#include "dermis/asset/Mesh.h"

namespace dermis::io {

// Dispatches on the extension (case-insensitive):
//   .gltf / .glb  tinygltf. All triangle primitives (TRIANGLES, STRIP, FAN; points and
//                 lines are skipped) of all meshes reachable from the default scene (or
//                 scene 0, or every mesh when the file has no scene), with node
//                 transforms applied; winding is flipped under mirroring transforms.
//                 Skinned meshes are taken in their bind pose: as glTF prescribes, the
//                 node transform of a skinned mesh is ignored and skinning is not run.
//                 TANGENT is used when present, otherwise generated (MikkTSpace;
//                 vertices may be split, see computeTangents in Tangents.h). Images are not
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

}  // namespace dermis::io
