#include "core/render/passes/BlurChainPass.h"

#include "core/gl/Debug.h"
#include "core/physics/BlurKernel.h"
#include "core/scene/Limits.h"

namespace dermis {

BlurChainPass::BlurChainPass(const gl::ShaderLibrary& library)
    : mBlur(library, {.label = "separable blur",
                      .vertex = "common/fullscreen.vert",
                      .fragment = "blur/separable.frag"}),
      mAccumulate(library, {.label = "diffusion seed",
                            .vertex = "common/fullscreen.vert",
                            .fragment = "blur/accumulate.frag"}) {
    const auto weights = physics::sevenTapWeights();
    static_assert(DERMIS_BLUR_TAPS == 7);
    float w[DERMIS_BLUR_TAPS];
    for (int i = 0; i < DERMIS_BLUR_TAPS; ++i) w[i] = static_cast<float>(weights[i]);
    mBlur.setArray("uWeights", w, DERMIS_BLUR_TAPS);
    mBlur.set("uSpacingScale", static_cast<float>(physics::kSpacingCompensation));
}

void BlurChainPass::blurStep(const Step& in, const gl::Framebuffer& scratch,
                             const gl::Texture& scratchTexture,
                             const gl::Framebuffer& destination) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    mBlur.use();
    mBlur.set("uDeltaSigmaMm", static_cast<float>(in.deltaSigmaMm));
    mBlur.set("uUseStretchMap", in.stretch ? 1 : 0);
    mBlur.set("uUniformStretch", in.uniformStretchTexelsPerMm);
    mBlur.set("uUseMask", in.useMask ? 1 : 0);
    // Without a stretch map the unit still needs a texture: the coverage, never written here.
    const gl::Texture* stretch = in.stretch ? in.stretch : in.coverage;
    glBindTextureUnit(DERMIS_UNIT_STRETCH, stretch->id());
    glBindTextureUnit(DERMIS_UNIT_BLUR_COVERAGE, in.coverage->id());
    // U pass: source → scratch (no accumulation); V pass: scratch → destination.
    scratch.checkNotSampling({in.source, stretch, in.coverage});
    glDisable(GL_BLEND);
    glBindTextureUnit(DERMIS_UNIT_SOURCE, in.source->id());
    mBlur.set("uDirection", glm::vec2(1.0f, 0.0f));
    mBlur.set("uAccumulateWeight", glm::vec3(0.0f));
    scratch.bind();
    mTriangle.draw();
    destination.checkNotSampling({&scratchTexture, stretch, in.coverage});
    glBindTextureUnit(DERMIS_UNIT_SOURCE, scratchTexture.id());
    mBlur.set("uDirection", glm::vec2(0.0f, 1.0f));
    mBlur.set("uAccumulateWeight", in.accumulateWeight);
    // Draw buffer 1 (the diffusion, when the destination has it) adds; buffer 0 replaces.
    glEnablei(GL_BLEND, 1);
    glBlendFunci(1, GL_ONE, GL_ONE);
    glBlendEquationi(1, GL_FUNC_ADD);
    destination.bind();
    mTriangle.draw();
    glDisablei(GL_BLEND, 1);
}

void BlurChainPass::runIrradianceChain(UvTargets& t, const RenderDesc& render) {
    gl::DebugGroup group("blur chain");
    // The diffusion starts as level 0's share (the terms narrower than half a texel).
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    t.diffusionFb.checkNotSampling({&t.irradiance[0], &t.coverage});
    mAccumulate.use();
    mAccumulate.set("uWeight", t.plan.levelWeights[0]);
    glBindTextureUnit(DERMIS_UNIT_SOURCE, t.irradiance[0].id());
    glBindTextureUnit(DERMIS_UNIT_BLUR_COVERAGE, t.coverage.id());
    t.diffusionFb.bind();
    mTriangle.draw();

    const auto& passes = t.plan.passes;
    for (size_t i = 0; i < passes.size(); ++i) {
        const physics::BlurPass& pass = passes[i];
        const bool lastOfLevel = i + 1 == passes.size() || passes[i + 1].level != pass.level;
        Step in;
        // The first pass of a level reads the level below; further passes (a wide step
        // split up, physics/BlurSchedule.h) refine the level in place through the scratch.
        in.source = &t.irradiance[pass.firstOfLevel ? pass.level - 1 : pass.level];
        // Technique §3.4: the stretch map blurred like this level; raw S₀ only for the
        // comparison (render.blurred_stretch = false).
        in.stretch =
            render.stretchCorrection ? &t.stretch[render.blurredStretch ? pass.level : 0] : nullptr;
        in.uniformStretchTexelsPerMm = t.meanStretchTexelsPerMm;
        in.coverage = &t.coverage;
        in.useMask = render.seams == SeamMode::Mask;
        in.deltaSigmaMm = pass.deltaSigmaMm;
        if (lastOfLevel) in.accumulateWeight = t.plan.levelWeights[pass.level];
        blurStep(in, t.scratchFb, t.scratch,
                 lastOfLevel ? t.irradianceAndDiffusionFb[pass.level] : t.irradianceFb[pass.level]);
    }
}

void BlurChainPass::runStretchChain(UvTargets& t, bool masked) {
    gl::DebugGroup group("stretch chain");
    for (const auto& pass : t.plan.passes) {
        Step in;
        // Every pass of level k is spaced by S_(k−1) (the level below, complete): a split
        // step refines S_k in place, and S_k cannot space the draw that writes it.
        in.source = &t.stretch[pass.firstOfLevel ? pass.level - 1 : pass.level];
        in.stretch = &t.stretch[pass.level - 1];
        in.coverage = &t.coverage;
        in.useMask = masked;
        in.deltaSigmaMm = pass.deltaSigmaMm;
        blurStep(in, t.stretchScratchFb, t.stretchScratch, t.stretchFb[pass.level]);
    }
}

}  // namespace dermis
