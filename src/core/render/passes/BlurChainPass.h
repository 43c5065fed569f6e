#pragma once
// Pass 3: the chain of stretch-corrected separable Gaussian blurs (technique §2.8, §3).
//   in:  irradiance level 0, the stretch levels, coverage (UvTargets)
//   out: irradiance levels 1..k, and the diffusion Σ_levels weight ⊙ level that the
//        composite reads (level 0's share seeded first, each level's added by its last pass)
// The same kernel builds the stretch chain S_k = blur(S_(k−1)) once per layout.
#include <glm/vec2.hpp>

#include "core/gl/Program.h"
#include "core/render/Fullscreen.h"
#include "core/render/Targets.h"
#include "core/scene/SceneDesc.h"

namespace dermis {

class BlurChainPass {
public:
    explicit BlurChainPass(const gl::ShaderLibrary& library);

    // Irradiance levels 1..k from level 0 using the plan's passes; level i is spaced by
    // stretch level i (or the mean stretch when stretch correction is off). With
    // seams = "mask" taps outside the charts are rejected and the weights renormalised.
    void runIrradianceChain(UvTargets& targets, const RenderDesc& render);
    // Stretch levels 1..k from stretch level 0; level k is spaced by S_(k−1). `masked`:
    // texels outside the charts hold no stretch (no dilation) and are rejected.
    void runStretchChain(UvTargets& targets, bool masked);

    struct Step {
        const gl::Texture* source;
        const gl::Texture* stretch;  // spacing source; null → uniformStretch
        glm::vec2 uniformStretchTexelsPerMm{0.0f};
        const gl::Texture* coverage;  // with useMask: taps outside the charts rejected
        bool useMask = false;
        double deltaSigmaMm = 0.0;
        glm::vec3 accumulateWeight{0.0f};  // added to the diffusion by the V pass (second buffer)
    };
    // destination = V(U(source)) through the scratch framebuffer. Throws dermis::Error
    // if a draw would sample a texture its framebuffer writes.
    void blurStep(const Step& step, const gl::Framebuffer& scratch,
                  const gl::Texture& scratchTexture, const gl::Framebuffer& destination);

private:
    gl::Program mBlur, mAccumulate;
    FullscreenTriangle mTriangle;
};

}  // namespace dermis
