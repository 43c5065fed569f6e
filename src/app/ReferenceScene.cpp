#include "ReferenceScene.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include "dermis/base/Error.h"
#include "dermis/physics/Srgb.h"
#include "dermis/render/Deformation.h"
#include "dermis/render/resources/GpuScene.h"

namespace dermis::app {

ReferenceWorld buildReferenceWorld(const Scene& scene, double timeSeconds) {
    ReferenceWorld w;
    w.assets = loadSceneAssets(scene);
    for (const auto& [name, desc] : scene.materials)
        w.materials.emplace(name,
                            reference::makeReferenceMaterial(desc, w.assets, scene.render.gamma));
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectDesc& obj = scene.objects[i];
        const auto found = w.assets.meshes.find(obj.mesh);
        if (found == w.assets.meshes.end())
            throw Error("{}: mesh not among the scene's loaded assets", obj.mesh);
        Mesh mesh = found->second;
        if (obj.flipV) flipTextureV(mesh);
        const ObjectDeformation d = resolveDeformation(obj, mesh.rig.get(), i);
        if (d.rig) mesh = deformCpu(mesh, *d.rig, frameAt(d, timeSeconds));
        const glm::mat4 model = modelMatrix(obj.transform);
        const glm::mat3 normalMatrix = glm::mat3(glm::inverseTranspose(model));
        const glm::mat3 tangentMatrix = glm::mat3(model);
        reference::ReferenceObject r;
        r.name = mesh.name.empty() ? obj.mesh : mesh.name;
        r.material = &w.materials.at(obj.material);
        r.indices = mesh.indices;
        for (const Vertex& v : mesh.vertices) {
            r.positionsWorld.push_back(glm::vec3(model * glm::vec4(v.posObject, 1.0f)));
            const glm::vec3 n = normalMatrix * v.normalObject;
            const float length = glm::length(n);
            r.normalsWorld.push_back(length > 0.0f ? n / length : n);
            r.tangentsWorld.push_back(
                glm::vec4(tangentMatrix * glm::vec3(v.tangentObject), v.tangentObject.w));
            r.uvs.push_back(v.uv);
        }
        w.objects.push_back(std::move(r));
    }
    if (!scene.environment.empty()) w.environment = &w.assets.environments.at(scene.environment);
    return w;
}

Image8 displayImage(const ImageF& radiance, const RenderDesc& render) {
    Image8 out{radiance.width, radiance.height, 4,
               std::vector<uint8_t>(size_t(radiance.width) * size_t(radiance.height) * 4, 255)};
    const float scale = std::exp2(render.exposure);
    for (size_t i = 0; i < size_t(radiance.width) * size_t(radiance.height); ++i)
        for (int c = 0; c < 3; ++c) {
            float v = radiance.pixels[i * size_t(radiance.channels) + size_t(c)] * scale;
            if (render.tonemap == Tonemap::Reinhard)
                v = v / (1.0f + v);
            else if (render.tonemap == Tonemap::Aces)
                v = (v * (2.51f * v + 0.03f)) / (v * (2.43f * v + 0.59f) + 0.14f);
            v = std::clamp(v, 0.0f, 1.0f);
            out.pixels[i * 4 + size_t(c)] =
                render.gamma ? physics::encodeSrgb8(v) : uint8_t(std::lround(v * 255.0f));
        }
    return out;
}

}  // namespace dermis::app
