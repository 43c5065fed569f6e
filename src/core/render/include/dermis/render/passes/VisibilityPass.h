#pragma once
// Pass 1b, texture-space culling (docs/architecture.md "Culling and LOD"; Jimenez &
// Gutierrez, "Faster Rendering of Human Skin", CEIG 2008): which UV texels this frame's
// composite can read, so the irradiance pass shades and the blur chain blurs only those.
//   in:  the camera, the meshes, the translucent shadow maps (uv_A of transmitted light),
//        per UV target the chain's reach per tile (prepareCullTiles, once per layout)
//   out: per UV target (UvCull) the needed tiles and a stencil of 1 on them, which every
//   irradiance,
//        seam-dilation and blur draw of the object tests (early stencil rejection)
// A tile is needed when a visible pixel reads it, or it lies within the blur chain's reach
// (the sum of every pass's 3 tap spacings, at the largest stretch nearby) of such a tile.
#include <cstdint>
#include <vector>

#include "dermis/gl/Buffer.h"
#include "dermis/gl/Program.h"
#include "dermis/render/layout/CullTiles.h"
#include "dermis/render/resources/Camera.h"
#include "dermis/render/resources/Fullscreen.h"
#include "dermis/render/resources/GpuScene.h"
#include "dermis/render/resources/ShaderUniforms.h"
#include "dermis/render/resources/Targets.h"

namespace dermis {

// computeCullTiles for `plan`, uploaded into cull.tileReach with its maximum and the covered
// texels per tile (per layout, from the stretch pass's readback:
// StretchPass::LayoutReadback).
void prepareCullTiles(const UvPlan& plan, int sizeTexels, const std::vector<float>& coverage,
                      const std::vector<float>& stretch, UvCull& cull);
class VisibilityPass {
public:
    explicit VisibilityPass(const gl::ShaderLibrary& library);
    // Screen depth of every object, for the marks' depth test (clears the screen depth).
    void depthPrepass(const GpuScene& scene, const CameraMatrices& camera, ScreenTargets& screen);
    struct MarkInputs {
        const GpuObject& object;
        int objectId;  // the object's index + 1, as the translucent shadow maps store it
        const FrameLighting& lighting;
        const CameraMatrices& camera;
        // The composite fetches transmitted light at uv_A for this object: the tiles the
        // light-facing points read are marked too.
        bool transmits;
        const UvLayout& layout;       // the widest stretch level (the transmission's reach)
        const ScreenTargets& screen;  // the depth of depthPrepass
    };
    // Clears cull.tileMarked and marks the tiles the object's visible pixels read.
    void mark(const MarkInputs& in, UvCull& cull);
    // MarksOnly: cull.tileNeeded = the marks dilated by the reach (+ extraTiles);
    // WithComputed: ∪ cull.tileComputed as well. Either counts the needed tiles
    // cull.tileComputed lacks into cull.cullCounter.
    enum class Needed { MarksOnly, WithComputed };
    void dilate(Needed needed, UvCull& cull, int extraTiles = 0);
    // The count of the last dilate (reads back: waits for the GPU).
    uint32_t missingTiles(const UvCull& cull) const;
    // Stencil bit 0 = 1 on cull.tileNeeded, and cull.tileComputed = cull.tileNeeded (the
    // levels about to be computed).
    void writeStencil(UvCull& cull);
    // Culling off this frame: the stencil covers every texel and every tile is computed.
    void writeStencilAll(UvCull& cull);
    // Fraction of the covered texels on computed tiles: what the levels hold (reads back;
    // statistics only).
    static double shadedFraction(const UvCull& cull);

private:
    gl::Program mMark, mDilate, mStencil;
    FullscreenTriangle mTriangle;
};

// Enables the stencil test against a UV target's culling stencil (bit 0) for its lifetime
// (the irradiance chain's framebuffers carry the stencil; Targets.h). With culling off the
// bit is 1 everywhere (writeStencilAll), so the test still runs: the blur chain's interior
// split (BlurChainPass) needs it.
class ScopedCullStencil {
public:
    ScopedCullStencil();
    ~ScopedCullStencil();
    ScopedCullStencil(const ScopedCullStencil&) = delete;
    ScopedCullStencil& operator=(const ScopedCullStencil&) = delete;
};

}  // namespace dermis
