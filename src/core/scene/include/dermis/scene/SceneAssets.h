#pragma once
// The CPU step of loading: every mesh, image and environment map a Scene names, read
// into plain structs. The renderer only uploads them (render/GpuScene), so an
// application embedding dermis can hand over meshes and images it already holds:
// fill SceneAssets with entries keyed by the names the Scene uses (an object's `mesh`,
// a material's `albedo_map`, ...) and call completeSceneAssets to read the rest.
#include <map>
#include <string>

#include "dermis/asset/Image.h"
#include "dermis/asset/Mesh.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis {

struct SceneAssets {
    // By ObjectDesc::mesh (a resolved path or "builtin:NAME"), as stored in the file:
    // objects[].flip_v is applied when the mesh is uploaded.
    std::map<std::string, Mesh> meshes;
    // By map path (MaterialDesc::albedoMap, normalMap, ...): 8-bit, 1–4 channels, row 0 =
    // top, as in the file. Colour maps are sRGB-encoded; normal, specular, AO and roughness
    // maps linear. A grey map used for colour is replicated to RGB; a colour map used for
    // a grey role is reduced to luma as stb_image does, (77 R + 150 G + 29 B) / 256.
    std::map<std::string, Image8> images;
    // By Scene::environment: linear RGB(A) equirectangular radiance.
    std::map<std::string, ImageF> environments;
};

// Loads every asset `scene` names that `assets` does not hold yet (each file once).
// Throws dermis::Error naming the file for unreadable or invalid assets.
void completeSceneAssets(const Scene& scene, SceneAssets& assets);
inline SceneAssets loadSceneAssets(const Scene& scene) {
    SceneAssets a;
    completeSceneAssets(scene, a);
    return a;
}

// Loads a mesh file or a "builtin:NAME" procedural mesh: builtin:plane (1 × 1 scene units
// in XY, facing +Z, UVs spanning it), builtin:sphere (radius 1) or builtin:cube (side 1,
// one UV island per face: asset::makeCube).
Mesh loadSceneMesh(const std::string& nameOrPath);
// v → 1 − v for meshes authored with v = 0 at the image bottom; mirroring the UVs
// reverses the tangent frame's handedness, so the bitangent sign flips too.
void flipTextureV(Mesh& mesh);

}  // namespace dermis
