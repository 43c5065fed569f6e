#pragma once
// A loaded scene as the reference renderer takes it (shared by `dermis reference` and the
// gallery's reference panel): its assets read, its materials' maps decoded, every object
// posed at a scene time; and the renderer's display transform on the CPU, for 8-bit panels.
#include <map>
#include <string>
#include <vector>

#include "dermis/asset/Image.h"
#include "dermis/reference/ReferenceRenderer.h"
#include "dermis/scene/SceneAssets.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis::app {

// Objects point at the materials and the environment into the assets: movable (a map's
// nodes move with it), not copyable.
struct ReferenceWorld {
    ReferenceWorld() = default;
    ReferenceWorld(ReferenceWorld&&) = default;
    ReferenceWorld& operator=(ReferenceWorld&&) = default;
    ReferenceWorld(const ReferenceWorld&) = delete;
    ReferenceWorld& operator=(const ReferenceWorld&) = delete;

    SceneAssets assets;
    std::map<std::string, reference::ReferenceMaterial> materials;
    // flip_v, the rig's deformation at the scene time and the transform applied, as the
    // renderer draws them (positions by the model matrix, normals by its inverse
    // transpose, tangents by its upper 3 × 3, as shaders/irradiance/uv_space.vert does).
    std::vector<reference::ReferenceObject> objects;
    const ImageF* environment = nullptr;  // into assets; null without scene.environment
};
// Throws dermis::Error for an asset that cannot be read or a deformation the mesh does not
// have (the scene's name is added by the caller's withSceneContext).
ReferenceWorld buildReferenceWorld(const Scene& scene, double timeSeconds);

// What the output pass (shaders/output/output.frag) makes of linear radiance: 2^exposure,
// the tone curve, clamp to [0, 1], sRGB-encoded unless render.gamma is off; RGBA, alpha 255.
Image8 displayImage(const ImageF& radiance, const RenderDesc& render);

}  // namespace dermis::app
