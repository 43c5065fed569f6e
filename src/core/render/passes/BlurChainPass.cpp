#include "dermis/render/passes/BlurChainPass.h"

#include <fmt/format.h>

#include <algorithm>

#include "dermis/gl/Debug.h"
#include "dermis/physics/BlurKernel.h"
#include "dermis/render/layout/InteriorSplit.h"
#include "dermis/scene/Limits.h"

namespace dermis {

namespace {
int variantIndex(bool mask, bool stretchMap, bool accumulate) {
    return (mask ? 1 : 0) | (stretchMap ? 2 : 0) | (accumulate ? 4 : 0);
}
}  // namespace

BlurChainPass::BlurChainPass(const gl::ShaderLibrary& library)
    : mAccumulate(library, {.label = "diffusion seed",
                            .vertex = "common/fullscreen.vert",
                            .fragment = "blur/accumulate.frag"}) {
    const auto weights = physics::sevenTapWeights();
    static_assert(DERMIS_BLUR_TAPS == 7);
    float w[DERMIS_BLUR_TAPS];
    double sum = 0.0;
    for (int i = 0; i < DERMIS_BLUR_TAPS; ++i) {
        w[i] = static_cast<float>(weights[i]);
        sum += w[i];
    }
    for (int v = 0; v < kVariants; ++v) {
        const bool mask = v & 1, stretchMap = v & 2, accumulate = v & 4;
        gl::Program& p = mBlur[size_t(v)];
        p = gl::Program(library, {.label = fmt::format("separable blur{}{}{}", mask ? " mask" : "",
                                                       stretchMap ? " stretch" : "",
                                                       accumulate ? " accumulate" : ""),
                                  .vertex = "common/fullscreen.vert",
                                  .fragment = "blur/separable.frag",
                                  .defines = {fmt::format("BLUR_MASK {}", int(mask)),
                                              fmt::format("BLUR_STRETCH_MAP {}", int(stretchMap)),
                                              fmt::format("BLUR_ACCUMULATE {}", int(accumulate))}});
        p.setArray("uWeights", w, DERMIS_BLUR_TAPS);
        p.set("uSpacingScale", static_cast<float>(physics::kSpacingCompensation));
        if (!mask) p.set("uInverseWeightSum", static_cast<float>(1.0 / sum));
    }
}

void BlurChainPass::blurStep(const Step& in, const gl::Framebuffer& scratch,
                             const gl::Texture& scratchTexture,
                             const gl::Framebuffer& destination) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    const bool stretchMap = in.stretch != nullptr;
    // The V pass adds to the diffusion exactly when the destination has it as a second
    // buffer (a shader that left it unwritten would blend an undefined value into it).
    const bool accumulate = destination.colorAttachmentCount() > 1;
    auto setStep = [&](const gl::Program& p, const glm::vec2& direction) {
        p.use();
        p.set("uDeltaSigmaMm", static_cast<float>(in.deltaSigmaMm));
        p.set("uDirection", direction);
        if (!stretchMap) p.set("uUniformStretch", in.uniformStretchTexelsPerMm);
    };
    if (stretchMap) glBindTextureUnit(DERMIS_UNIT_STRETCH, in.stretch->id());
    if (in.useMask) glBindTextureUnit(DERMIS_UNIT_BLUR_COVERAGE, in.coverage->id());
    // U pass: source → scratch (no accumulation); V pass: scratch → destination.
    scratch.checkNotSampling({in.source, in.stretch, in.useMask ? in.coverage : nullptr});
    glDisable(GL_BLEND);
    // The interior split: the unmasked kernel where the stencil says every tap is inside.
    const bool split = in.useMask && in.interiorPass >= 0;
    const GLuint bit = split ? GLuint(2u << in.interiorPass) : 0u;
    auto draw = [&](bool accumulateHere, const glm::vec2& direction) {
        for (const bool inside : {true, false}) {
            if (!split && inside) continue;
            const bool mask = split ? !inside : in.useMask;
            if (split) glStencilFunc(GL_EQUAL, int(0x01u | (inside ? bit : 0u)), 0x01u | bit);
            const gl::Program& p = mBlur[size_t(variantIndex(mask, stretchMap, accumulateHere))];
            setStep(p, direction);
            if (accumulateHere) p.set("uAccumulateWeight", in.accumulateWeight);
            mTriangle.draw();
        }
        if (split) glStencilFunc(GL_EQUAL, 1, 0x01);
    };
    glBindTextureUnit(DERMIS_UNIT_SOURCE, in.source->id());
    scratch.bind();
    draw(false, glm::vec2(1.0f, 0.0f));
    destination.checkNotSampling({&scratchTexture, in.stretch, in.useMask ? in.coverage : nullptr});
    glBindTextureUnit(DERMIS_UNIT_SOURCE, scratchTexture.id());
    // Draw buffer 1 (the diffusion, when the destination has it) adds; buffer 0 replaces.
    glEnablei(GL_BLEND, 1);
    glBlendFunci(1, GL_ONE, GL_ONE);
    glBlendEquationi(1, GL_FUNC_ADD);
    destination.bind();
    draw(accumulate, glm::vec2(0.0f, 1.0f));
    glDisablei(GL_BLEND, 1);
}

void BlurChainPass::runIrradianceChain(const UvPlan& plan, const UvLayout& layout,
                                       const RenderDesc& render, UvLevels& levels) {
    // The diffusion starts as level 0's share (the terms narrower than half a texel).
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    levels.diffusionFb.checkNotSampling({&levels.irradiance[0], &layout.coverage});
    mAccumulate.use();
    mAccumulate.set("uWeight", plan.levelWeights[0]);
    glBindTextureUnit(DERMIS_UNIT_SOURCE, levels.irradiance[0].id());
    glBindTextureUnit(DERMIS_UNIT_BLUR_COVERAGE, layout.coverage.id());
    levels.diffusionFb.bind();
    mTriangle.draw();

    const auto& passes = plan.passes;
    for (size_t i = 0; i < passes.size(); ++i) {
        const physics::BlurPass& pass = passes[i];
        const bool lastOfLevel = i + 1 == passes.size() || passes[i + 1].level != pass.level;
        Step in;
        // The first pass of a level reads the level below; further passes (a wide step
        // split up, physics/BlurSchedule.h) refine the level in place through the scratch.
        in.source = &levels.irradiance[pass.firstOfLevel ? pass.level - 1 : pass.level];
        // Technique §3.4: the stretch map blurred like this level; raw S₀ only for the
        // comparison (render.blurred_stretch = false).
        in.stretch = render.stretchCorrection
                         ? &layout.stretch[render.blurredStretch ? pass.level : 0]
                         : nullptr;
        in.uniformStretchTexelsPerMm = layout.meanStretchTexelsPerMm;
        in.coverage = &layout.coverage;
        in.useMask = render.seams == SeamMode::Mask;
        in.interiorPass = int(i) < layout.interiorPasses ? int(i) : -1;
        in.deltaSigmaMm = pass.deltaSigmaMm;
        if (lastOfLevel) in.accumulateWeight = plan.levelWeights[pass.level];
        blurStep(in, levels.scratchFb, levels.scratch,
                 lastOfLevel ? levels.irradianceAndDiffusionFb[pass.level]
                             : levels.irradianceFb[pass.level]);
    }
}

void BlurChainPass::prepareInterior(const UvPlan& plan, const std::vector<float>& coverage,
                                    UvLayout& layout, UvCull& cull) {
    // The largest stretch any setting can space a pass by, per texel: every level (blurred
    // stretch, or S₀ with render.blurred_stretch off) and the mean (stretch correction off).
    const float mean = std::max(layout.meanStretchTexelsPerMm.x, layout.meanStretchTexelsPerMm.y);
    std::vector<float> widest(coverage.size(), mean);
    for (const auto& level : layout.stretch) {
        const std::vector<float> s = level.readFloat(2);
        for (size_t i = 0; i < widest.size(); ++i)
            widest[i] = std::max(widest[i], std::max(s[2 * i], s[2 * i + 1]));
    }
    const int size = layout.coverage.width();
    const InteriorSplit split = computeInteriorSplit(coverage, widest, size, plan);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(cull.stencil.id(), 0, 0, 0, size, size, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE,
                        split.stencilBits.data());
    layout.interiorPasses = split.passes;
}

void BlurChainPass::runStretchChain(const UvPlan& plan, OutsideCharts outside, UvLayout& layout) {
    const bool masked = outside == OutsideCharts::Rejected;
    gl::DebugGroup group("stretch chain");
    for (const auto& pass : plan.passes) {
        Step in;
        // Every pass of level k is spaced by S_(k−1) (the level below, complete): a split
        // step refines S_k in place, and S_k cannot space the draw that writes it.
        in.source = &layout.stretch[pass.firstOfLevel ? pass.level - 1 : pass.level];
        in.stretch = &layout.stretch[pass.level - 1];
        in.coverage = &layout.coverage;
        in.useMask = masked;
        in.deltaSigmaMm = pass.deltaSigmaMm;
        blurStep(in, layout.stretchScratchFb, layout.stretchScratch, layout.stretchFb[pass.level]);
    }
}

}  // namespace dermis
