#include "dermis/scene/SceneAssets.h"

#include "dermis/asset/ProceduralMesh.h"
#include "dermis/base/Error.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/io/mesh/MeshLoader.h"

namespace dermis {

Mesh loadSceneMesh(const std::string& nameOrPath) {
    // Unit-sized so that an object's transform.scale sets its size in scene units.
    if (nameOrPath == "builtin:plane")
        return asset::makePlane(1.0f, 1.0f, 1, 1);  // 1 × 1 in XY, facing +Z
    if (nameOrPath == "builtin:sphere") return asset::makeSphere(1.0f, 128, 64);  // radius 1
    if (nameOrPath == "builtin:cube") return asset::makeCube();                   // side 1
    if (nameOrPath.starts_with("builtin:"))
        throw Error(
            "{}: unknown built-in mesh (built-ins: builtin:plane, builtin:sphere, builtin:cube)",
            nameOrPath);
    return io::loadMesh(nameOrPath);
}

void flipTextureV(Mesh& mesh) {
    for (Vertex& v : mesh.vertices) {
        v.uv.y = 1.0f - v.uv.y;
        v.tangentObject.w = -v.tangentObject.w;
    }
}

void completeSceneAssets(const Scene& scene, SceneAssets& assets) {
    for (const auto& obj : scene.objects)
        if (!assets.meshes.contains(obj.mesh))
            assets.meshes.emplace(obj.mesh, loadSceneMesh(obj.mesh));
    for (const auto& [name, m] : scene.materials)
        for (const std::string* map :
             {&m.albedoMap, &m.normalMap, &m.specularMap, &m.aoMap, &m.roughnessMap})
            if (!map->empty() && !assets.images.contains(*map))
                assets.images.emplace(*map, io::loadImage8(*map));
    if (!scene.environment.empty() && !assets.environments.contains(scene.environment)) {
        // Any channel count the reader gives: the renderer reads a grey map (Y, or Y and
        // A: OpenEXR) as grey and ignores an alpha (Renderer::loadEnvironment).
        assets.environments.emplace(scene.environment, io::loadImageF(scene.environment));
    }
}

}  // namespace dermis
