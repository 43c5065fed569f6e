#pragma once
// The textures that flow between passes, and one framebuffer per texture a pass writes
// (built and checked complete when the targets are allocated, never re-attached per
// draw). Passes do not own these; the renderer does, so resizing happens in one place
// and any pass can be tested against any target. Sizes are checked against the GL limits.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "dermis/gl/Buffer.h"
#include "dermis/gl/Framebuffer.h"
#include "dermis/gl/Texture.h"
#include "dermis/render/layout/UvPlan.h"

namespace dermis {

// Per object, its UV-space targets (texture-space diffusion is per character), in three
// parts by lifetime. A pass names the parts it reads as const and the parts it writes as
// mutable (passes/*.h), so its inputs and outputs show in its signature.

// What the stretch pass and the stretch chain make once per layout (the mesh's UVs, its
// units and the irradiance size; a deforming mesh redraws stretch level 0 and the chain
// each frame it moves).
struct UvLayout {
    gl::Texture coverage;              // R8: 1 inside the UV charts
    gl::Texture nearestCovered;        // RGBA16F: uv of nearest covered texel, b = within reach
    std::vector<gl::Texture> stretch;  // RG16F per level: texels per mm along U, V
    gl::Texture stretchScratch;        // RG16F: U-pass output; undilated stretch with "dilate"
    glm::vec2 meanStretchTexelsPerMm{0.0f};  // over covered texels (uniform-blur mode)
    // The irradiance chain's first passes whose taps the interior split covers (the stencil's
    // bits 1 + p, UvCull::stencil; layout/InteriorSplit.h); 0 while a deforming mesh's
    // per-frame chain runs.
    int interiorPasses = 0;
    bool stretchStale = false;  // a deforming mesh moved since the stretch chain ran

    // The stretch pass writes stretch (level 0, or the scratch when it is dilated
    // afterwards) and coverage together.
    gl::Framebuffer stretchAndCoverageFb;
    std::vector<gl::Framebuffer> stretchFb;
    gl::Framebuffer stretchScratchFb;
};

// What the irradiance pass and the blur chain make each frame the object's UV work runs.
// Their framebuffers carry the culling stencil (UvCull::stencil), which every draw into
// them tests while ScopedCullStencil is alive.
struct UvLevels {
    gl::Texture irradianceRaw;  // RGBA16F, only for seams = "dilate"
    // RGBA16F, one layer per level (0 = unblurred): rgb = subsurface irradiance, a = the
    // thickness encoding exp(−k·t) of technique §6.3 (0 without transmission). The
    // composite samples every level through this array (transmission, technique §6.4).
    gl::Texture irradianceLevels;
    std::vector<gl::Texture> irradiance;  // per level: a 2D view of irradianceLevels' layer
    gl::Texture scratch;                  // RGBA16F, the U pass output
    gl::Texture diffusion;  // RGBA16F: Σ_levels weight ⊙ level, what the composite reads

    gl::Framebuffer irradianceRawFb;
    std::vector<gl::Framebuffer> irradianceFb;
    // Level k (k ≥ 1) and, as a second draw buffer blended additively, the diffusion:
    // the last pass of each level adds weight ⊙ level in the same draw.
    std::vector<gl::Framebuffer> irradianceAndDiffusionFb;
    gl::Framebuffer scratchFb;
    gl::Framebuffer diffusionFb;
};

// Texture-space culling (VisibilityPass, docs/architecture.md "Culling and LOD"): the UV
// square in tilesPerSide² tiles of tileTexels² texels, R8UI one texel per tile. The reach
// and the per-tile counts are per layout; the marks, the needed and computed tiles and the
// stencil's bit 0 change every culled frame.
struct UvCull {
    int tilesPerSide = 0, tileTexels = 0;
    gl::Texture tileMarked;    // 1: a visible pixel (or a light-facing point it transmits
                               // from) reads this tile
    gl::Texture tileRowReach;  // dilation, first pass: 1 + the reach of the row's nearest marks
    gl::Texture tileNeeded;    // 1: shaded and blurred this frame (the marks dilated by the
                               // chain's reach)
    gl::Texture tileComputed;  // 1: the levels hold this frame's light there (the last run's
                               // needed)
    gl::Texture tileReach;     // per layout: the chain's reach from the tile, in tiles
    int maxReachTiles = 0;     // per layout
    std::vector<uint32_t> coveredTexelsPerTile;  // per layout (shaded-fraction statistics)
    gl::Buffer cullCounter;    // one uint: needed tiles not yet computed (VisibilityPass::dilate)
    bool computedAll = false;  // the last run shaded every texel (culling off): nothing to add
    // STENCIL_INDEX8, one texture because a draw tests one stencil. Bit 0: the culling (1
    // where tileNeeded), tested by every UV-space draw of UvLevels. Bit 1 + p
    // (p < UvLayout::interiorPasses): every tap of irradiance-chain pass p lands inside the
    // charts, so with seams = "mask" that texel takes the unmasked kernel (written per
    // layout by BlurChainPass::prepareInterior).
    gl::Texture stencil;
    gl::Framebuffer stencilFb;
};

struct UvTargets {
    int sizeTexels = 0;
    UvPlan plan;
    UvLayout layout;
    UvLevels levels;
    UvCull cull;
    uint64_t generation = 0;  // distinct for every allocate() in the process

    // GPU bytes allocate() takes for this size, level count and seam mode.
    static uint64_t bytesFor(int size, int levelCount, bool dilate);
    void allocate(int size, const UvPlan& plan, bool dilate);
};

// The shadow maps: one DEPTH32F layer per shadowed light, a framebuffer per layer. With
// transmission, each layer's framebuffer also writes that light's modified translucent
// shadow map (technique §6.1) in the same draw: an RGBA32UI layer holding, for the surface
// nearest the light, x = its distance along the light's path (float bits, scene units),
// y = its uv (packUnorm2x16), z = its normal (octahedral, packSnorm2x16), w = object
// index + 1 (0: no surface). Layout and decoding: shaders/common/tsm.glsl. A second
// R32F layer per light holds the nearest distance at which the light's path leaves any
// surface (the nearest surface facing away from the light): a shaded point farther than
// that is behind an air gap, which the thickness must not count as tissue.
struct ShadowTargets {
    gl::Texture maps;
    gl::Texture translucent;  // RGBA32UI array, empty without transmission
    gl::Texture exits;        // R32F array, empty without transmission
    std::vector<gl::Framebuffer> layerFb;
    std::vector<gl::Framebuffer> exitFb;  // per layer, with transmission
    // GPU bytes ensure() takes for this size and layer count.
    static uint64_t bytesFor(int size, int layers, bool translucent);
    // (Re)allocates when the size, layer count or TSM need changed; no-op otherwise.
    void ensure(int size, int layers, bool withTranslucent);
};

// The screen-space targets. With render.msaa > 1 the composite draws into multisampled
// colour and depth, resolved (a box filter over each pixel's samples, in linear radiance,
// before exposure and tone mapping) into hdr; with 1 it draws into hdr directly.
struct ScreenTargets {
    int width = 0, height = 0;
    int samples = 1;              // render.msaa: samples per pixel of the composite
    gl::Texture hdr;              // RGBA16F linear radiance (EXR output reads this)
    gl::Texture depth;            // DEPTH32F
    gl::Texture output;           // SRGB8_ALPHA8 (RGBA8 with render.gamma off)
    gl::Texture msaaHdr;          // RGBA16F × samples (empty with samples = 1)
    gl::Texture msaaDepth;        // DEPTH32F × samples (empty with samples = 1)
    gl::Framebuffer hdrFb;        // hdr + depth (the composite with samples = 1; else empty)
    gl::Framebuffer msaaFb;       // msaaHdr + msaaDepth (the composite with samples > 1)
    gl::Framebuffer hdrColourFb;  // hdr alone (UV-space texture views, the resolve's target)
    gl::Framebuffer depthFb;      // depth alone (the culling's visibility pre-pass)
    gl::Framebuffer outputFb;
    bool gamma = true;
    uint64_t generation = 0;  // distinct for every allocate() in the process
    // Throws dermis::Error naming render.msaa when the driver cannot give `sampleCount`
    // samples to an RGBA16F and a DEPTH32F target.
    void allocate(int w, int h, bool gammaOn, int sampleCount);
    // The framebuffer the composite draws into: msaaFb or hdrFb.
    const gl::Framebuffer& compositeFb() const { return samples > 1 ? msaaFb : hdrFb; }
    // Averages each pixel's samples into hdr (no-op with samples = 1).
    void resolveComposite() const;
};

// Throws dermis::Error "<what>: N is outside this OpenGL implementation's texture size
// range [1, M]" when needed.
void checkTextureSize(int size, const char* what);

}  // namespace dermis
