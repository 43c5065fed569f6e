#include "dermis/render/FramePlan.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace dermis {

int chooseLod(const FrameObject& object, const CameraDesc& camera, const RenderDesc& render) {
    const std::vector<int>& lods = object.lodSizes;
    if (lods.size() <= 1) return 0;
    // The pixel at the object's typical depth: the centre of its bounding sphere (inside
    // the sphere, the full resolution).
    const glm::vec3 centre = 0.5f * (object.boundsMinWorld + object.boundsMaxWorld);
    const double radius = 0.5 * glm::length(object.boundsMaxWorld - object.boundsMinWorld);
    double worldPerPixel = 0.0;
    if (camera.projection == Projection::Orthographic) {
        worldPerPixel = double(camera.orthoHeight) / render.height;
    } else {
        const double distance = glm::length(camera.eye - centre);
        if (!(distance > radius)) return 0;
        worldPerPixel =
            2.0 * distance * std::tan(0.5 * glm::radians(double(camera.fovYDeg))) / render.height;
    }
    // Texels per side that put lod_texels_per_pixel texels across one pixel, at the mean
    // UV density (GpuObject::uvTexelsPerUnit: texels per scene unit of a 1-texel texture).
    const double neededTexels = render.lodTexelsPerPixel / (worldPerPixel * object.uvTexelsPerUnit);
    int best = 0;
    for (size_t k = 1; k < lods.size(); ++k)
        if (lods[k] >= neededTexels * (1.0 - 1e-6)) best = int(k);
    return best;
}

FramePlan planFrame(const std::vector<FrameObject>& objects, const FrameState& state) {
    FramePlan plan;
    plan.uvView = state.uvView;
    plan.deform = state.timeChanged && std::any_of(objects.begin(), objects.end(),
                                                   [](const auto& o) { return o.animated; });
    plan.deformStretch = plan.deform && !state.stretchFrozen;
    // The surface moved: shadows, irradiance and blurs are stale.
    plan.uvDirty = state.uvDirty || plan.deform;
    bool anyDiffusing = false;
    for (const FrameObject& o : objects) {
        ObjectPlan p;
        // UV-space views show whole textures: every texel, at full resolution.
        if (!state.uvView && o.diffusing()) p.lod = chooseLod(o, *state.camera, *state.render);
        if (o.diffusing()) {
            anyDiffusing = true;
            // Technique §1.2: a deforming mesh's stretch chain is redone at the LOD in use now;
            // the others when a later frame picks them.
            p.deformStretch = plan.deformStretch && o.animated;
            p.staleStretch = !p.deformStretch && o.lodStretchStale.at(size_t(p.lod));
            // A new resolution for an object means its levels must be computed again there.
            p.runUv = plan.uvDirty || p.lod != o.activeLod;
        }
        plan.objects.push_back(p);
    }
    plan.cull = state.render->culling && !state.uvView && anyDiffusing;
    for (size_t i = 0; i < objects.size(); ++i)
        plan.objects[i].cull = plan.cull && objects[i].diffusing();
    return plan;
}

}  // namespace dermis
