#pragma once
// What one frame runs, decided before any pass does (CPU only, no GL): per object the LOD
// of its UV targets, whether its stretch chain and its UV-space passes rerun, whether
// culling applies. Renderer::render() reads the plan and makes the pass calls in order
// (docs/architecture.md, "The frame"). The inputs are plain structs, so the plan is
// unit-tested without a GL context (tests/unit/render).
#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

#include "dermis/scene/SceneDesc.h"

namespace dermis {

// What the plan needs of one object.
struct FrameObject {
    // Texels per side of its UV target sets, [0] at render.irradiance_size then its
    // halvings; empty for profile "none" (no UV work).
    std::vector<int> lodSizes;
    // Per LOD: a deforming mesh moved since that set's stretch chain ran.
    std::vector<bool> lodStretchStale;
    int activeLod = 0;  // the LOD of the last frame
    bool animated = false;
    glm::vec3 boundsMinWorld{0.0f}, boundsMaxWorld{0.0f};
    double uvTexelsPerUnit = 0.0;  // GpuObject::uvTexelsPerUnit
    bool diffusing() const { return !lodSizes.empty(); }
};

// What the plan needs of the renderer's state.
struct FrameState {
    const CameraDesc* camera = nullptr;
    const RenderDesc* render = nullptr;
    bool uvView = false;         // a UV-space view: whole textures at full resolution
    bool uvDirty = false;        // the view-independent passes are stale (Renderer::mUvDirty)
    bool timeChanged = false;    // the scene time differs from the animated meshes' pose
    bool stretchFrozen = false;  // Renderer::setStretchFrozen
};

struct ObjectPlan {
    int lod = 0;  // index into its UV target sets (0 without any)
    // Its stretch chain reruns at `lod` with the deform pass (an animated mesh that moved);
    // every other LOD's chain is then stale.
    bool deformStretch = false;
    // Its stretch chain at `lod` reruns after the shadows (stale from an earlier frame).
    bool staleStretch = false;
    // Its UV-space passes run this frame whatever the culling finds (the view-independent
    // passes are stale, or its LOD is new).
    bool runUv = false;
    bool cull = false;  // the visibility pass marks its tiles
};

struct FramePlan {
    bool deform = false;         // pass 0: the animated meshes deformed to the scene time
    bool deformStretch = false;  // ... and their stretch chains redone (not frozen)
    bool uvDirty = false;        // passes 1-3 rerun for every object (and the shadows)
    bool cull = false;           // the visibility pass runs (render.culling, some diffusing object)
    bool uvView = false;         // composite shows object 0's LOD-0 texture instead
    std::vector<ObjectPlan> objects;
};

// The LOD of one object under `camera`: the coarsest of its target sets that still puts
// render.lod_texels_per_pixel texels across one output pixel at its bounding sphere's
// centre (inside the sphere, the full resolution).
int chooseLod(const FrameObject& object, const CameraDesc& camera, const RenderDesc& render);

FramePlan planFrame(const std::vector<FrameObject>& objects, const FrameState& state);

}  // namespace dermis
