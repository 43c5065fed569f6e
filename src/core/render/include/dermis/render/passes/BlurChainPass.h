#pragma once
// Pass 3: the chain of stretch-corrected separable Gaussian blurs (technique §2.8, §3).
//   in:  irradiance level 0 (UvLevels), the stretch levels and coverage (UvLayout), the
//        plan's passes and weights (UvPlan)
//   out: irradiance levels 1..k, and the diffusion Σ_levels weight ⊙ level that the
//        composite reads (UvLevels; level 0's share seeded first, each level's added by its
//        last pass)
// The same kernel builds the stretch chain S_k = blur(S_(k−1)) once per layout (UvLayout).
#include <array>
#include <glm/vec2.hpp>

#include "dermis/gl/Program.h"
#include "dermis/render/resources/Fullscreen.h"
#include "dermis/render/resources/Targets.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis {

class BlurChainPass {
public:
    explicit BlurChainPass(const gl::ShaderLibrary& library);

    // Irradiance levels 1..k from level 0 using the plan's passes; level i is spaced by
    // stretch level i (or the mean stretch when stretch correction is off). With
    // seams = "mask" taps outside the charts are rejected and the weights renormalised.
    // Reads levels' irradiance level 0 and writes levels 1..k, the scratch and the diffusion.
    void runIrradianceChain(const UvPlan& plan, const UvLayout& layout, const RenderDesc& render,
                            UvLevels& levels);
    // Per layout, after runStretchChain: the stencil bits 1.. of the interior split
    // (UvCull::stencil) and layout.interiorPasses, from the coverage
    // (StretchPass::LayoutReadback) and every stretch level (read back).
    void prepareInterior(const UvPlan& plan, const std::vector<float>& coverage, UvLayout& layout,
                         UvCull& cull);
    // Stretch levels 1..k from stretch level 0; level k is spaced by S_(k−1).
    // OutsideCharts::Rejected: texels outside the charts hold no stretch (no dilation) and
    // the taps there are rejected; Filled: the seam dilation filled them.
    enum class OutsideCharts { Rejected, Filled };
    void runStretchChain(const UvPlan& plan, OutsideCharts outside, UvLayout& layout);

    struct Step {
        const gl::Texture* source;
        const gl::Texture* stretch;  // spacing source; null → uniformStretch
        glm::vec2 uniformStretchTexelsPerMm{0.0f};
        const gl::Texture* coverage;  // with useMask: taps outside the charts rejected
        // With useMask, ≥ 0: stencil bit 1 + interiorPass marks the texels whose taps all
        // land inside the charts; they take the unmasked kernel, the others the masked one
        // (two draws, split by the stencil test; the culling's bit 0 is tested as well).
        int interiorPass = -1;
        bool useMask = false;
        double deltaSigmaMm = 0.0;
        // Added to the diffusion by the V pass when the destination has it as a second buffer.
        glm::vec3 accumulateWeight{0.0f};
    };
    // destination = V(U(source)) through the scratch framebuffer. Throws dermis::Error
    // if a draw would sample a texture its framebuffer writes.
    void blurStep(const Step& step, const gl::Framebuffer& scratch,
                  const gl::Texture& scratchTexture, const gl::Framebuffer& destination);

private:
    // blur/separable.frag for every combination of mask (bit 0), stretch map (bit 1) and
    // accumulation (bit 2).
    static constexpr int kVariants = 8;
    std::array<gl::Program, kVariants> mBlur;
    gl::Program mAccumulate;
    FullscreenTriangle mTriangle;
};

}  // namespace dermis
