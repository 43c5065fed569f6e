#include "dermis/render/passes/VisibilityPass.h"

#include <algorithm>
#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/gl/Debug.h"

namespace dermis {

// ---- per layout: the CPU tiles (layout/CullTiles.h) uploaded ----------------

void prepareCullTiles(const UvPlan& plan, int sizeTexels, const std::vector<float>& coverage,
                      const std::vector<float>& stretch, UvCull& t) {
    const CullTiles c = computeCullTiles(coverage, stretch, sizeTexels, t.tilesPerSide,
                                         chainReachMm(plan), chainReachExtraTexels(plan));
    t.tileReach.upload(GL_RED_INTEGER, GL_UNSIGNED_BYTE, c.reachTiles.data());
    t.maxReachTiles = c.maxReachTiles;
    t.coveredTexelsPerTile = c.coveredTexels;
}

// ---- per frame (GPU) ------------------------------------------------------------

VisibilityPass::VisibilityPass(const gl::ShaderLibrary& library)
    : mMark(library, {.label = "visibility marks",
                      .vertex = "composite/composite.vert",
                      .fragment = "visibility/mark.frag"}),
      mDilate(library, {.label = "visibility dilation", .compute = "visibility/dilate.comp"}),
      mStencil(library, {.label = "visibility stencil",
                         .vertex = "common/fullscreen.vert",
                         .fragment = "visibility/stencil.frag"}) {}

void VisibilityPass::depthPrepass(const GpuScene& scene, const CameraMatrices& camera,
                                  ScreenTargets& screen) {
    gl::DebugGroup group("visibility depth");
    screen.depthFb.bind();
    const float one = 1.0f;
    glClearNamedFramebufferfv(screen.depthFb.id(), GL_DEPTH, 0, &one);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);  // as the composite: open meshes show their inside
    glDisable(GL_BLEND);
    mMark.use();
    mMark.set("uViewProj", camera.proj * camera.view);
    mMark.set("uMark", 0);
    for (const GpuObject& o : scene.objects) {
        mMark.set("uModel", o.model);
        mMark.set("uNormalMatrix", o.normalMatrix);
        o.mesh.draw();
    }
}

void VisibilityPass::mark(const MarkInputs& in, UvCull& t) {
    const GpuObject& object = in.object;
    const CameraMatrices& camera = in.camera;
    const int sizeTexels = in.layout.coverage.width();
    gl::DebugGroup group("visibility marks");
    const uint8_t zero = 0;
    glClearTexImage(t.tileMarked.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE, &zero);
    in.screen.depthFb.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);  // the same program wrote the depth: the nearest surface passes
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    mMark.use();
    mMark.set("uViewProj", camera.proj * camera.view);
    mMark.set("uMark", 1);
    mMark.set("uTilesPerSide", t.tilesPerSide);
    mMark.set("uSizeTexels", sizeTexels);
    mMark.set("uTileTexels", t.tileTexels);
    mMark.set("uModel", object.model);
    mMark.set("uNormalMatrix", object.normalMatrix);
    mMark.set("uMarkTransmission", in.transmits ? 1 : 0);
    if (in.transmits) {
        in.lighting.apply(mMark);
        in.lighting.applyTransmission(mMark);
        mMark.set("uTsmObjectId", in.objectId);
        mMark.set("uUvSizeTexels", static_cast<float>(sizeTexels));
        glBindTextureUnit(DERMIS_UNIT_TSM_STRETCH, in.layout.stretch.back().id());
    }
    glBindImageTexture(0, t.tileMarked.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8UI);
    object.mesh.draw();
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8UI);
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
}

void VisibilityPass::dilate(Needed needed, UvCull& t, int extraTiles) {
    gl::DebugGroup group("visibility dilation");
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    const uint32_t zero = 0;
    glClearNamedBufferData(t.cullCounter.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    mDilate.use();
    mDilate.set("uTiles", t.tilesPerSide);
    // The radii are stored as 1 + r in R8UI: 254 at most.
    extraTiles = std::clamp(extraTiles, 0, 254 - t.maxReachTiles);
    mDilate.set("uMaxReach", t.maxReachTiles + extraTiles);
    mDilate.set("uUnion", needed == Needed::WithComputed ? 1 : 0);
    mDilate.set("uExtra", extraTiles);
    const GLuint groups = GLuint((t.tilesPerSide + 7) / 8);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, t.cullCounter.id());
    glBindImageTexture(3, t.tileComputed.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8UI);
    // Pass 0: along the rows.
    mDilate.set("uPass", 0);
    glBindImageTexture(0, t.tileMarked.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8UI);
    glBindImageTexture(1, t.tileReach.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8UI);
    glBindImageTexture(2, t.tileRowReach.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8UI);
    glDispatchCompute(groups, groups, 1);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    // Pass 1: along the columns.
    mDilate.set("uPass", 1);
    glBindImageTexture(0, t.tileRowReach.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8UI);
    glBindImageTexture(2, t.tileNeeded.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8UI);
    glDispatchCompute(groups, groups, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    for (GLuint unit = 0; unit < 4; ++unit)
        glBindImageTexture(unit, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8UI);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
}

uint32_t VisibilityPass::missingTiles(const UvCull& t) const {
    uint32_t count = 0;
    glGetNamedBufferSubData(t.cullCounter.id(), 0, sizeof(count), &count);
    return count;
}

void VisibilityPass::writeStencil(UvCull& t) {
    gl::DebugGroup group("visibility stencil");
    t.stencilFb.bind();
    const GLint zero = 0;
    glStencilMask(0x01);  // bit 0 only: the others are the blur chain's (Targets.h)
    glClearNamedFramebufferiv(t.stencilFb.id(), GL_STENCIL, 0, &zero);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    mStencil.use();
    mStencil.set("uTileTexels", t.tileTexels);
    glBindTextureUnit(DERMIS_UNIT_SOURCE, t.tileNeeded.id());
    mTriangle.draw();
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glCopyImageSubData(t.tileNeeded.id(), GL_TEXTURE_2D, 0, 0, 0, 0, t.tileComputed.id(),
                       GL_TEXTURE_2D, 0, 0, 0, 0, t.tilesPerSide, t.tilesPerSide, 1);
    t.computedAll = false;
}

void VisibilityPass::writeStencilAll(UvCull& t) {
    const GLint one = 1;
    glStencilMask(0x01);
    glClearNamedFramebufferiv(t.stencilFb.id(), GL_STENCIL, 0, &one);
    glStencilMask(0xFF);
    const uint8_t all = 1;
    glClearTexImage(t.tileNeeded.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE, &all);
    glClearTexImage(t.tileComputed.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE, &all);
    t.computedAll = true;
}

double VisibilityPass::shadedFraction(const UvCull& t) {
    const size_t n = size_t(t.tilesPerSide) * t.tilesPerSide;
    std::vector<uint8_t> computed(n, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(t.tileComputed.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE, GLsizei(n),
                      computed.data());
    uint64_t covered = 0, shaded = 0;
    for (size_t i = 0; i < n && i < t.coveredTexelsPerTile.size(); ++i) {
        covered += t.coveredTexelsPerTile[i];
        if (computed[i]) shaded += t.coveredTexelsPerTile[i];
    }
    return covered ? double(shaded) / double(covered) : 1.0;
}

ScopedCullStencil::ScopedCullStencil() {
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0x01);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0x00);
}

ScopedCullStencil::~ScopedCullStencil() {
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
}

}  // namespace dermis
