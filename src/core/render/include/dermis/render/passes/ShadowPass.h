#pragma once
// Pass 1: shadow maps (technique §7) and, with transmission, the modified translucent
// shadow maps (technique §6.1) in the same draws:
//   in:  every object, the scene's lights
//   out: light-space depth for every shadowed light, one layer of a DEPTH32F array each;
//        with targets.translucent, TranslucencyPass draws the layer instead (depth and
//        TSM in one draw, then the exits); per light the matrices, texel size and normal
//        offset the lit passes sample them with
#include <vector>

#include "dermis/gl/Program.h"
#include "dermis/render/passes/TranslucencyPass.h"
#include "dermis/render/resources/GpuScene.h"
#include "dermis/render/resources/ShaderUniforms.h"
#include "dermis/render/resources/Targets.h"

namespace dermis {

class ShadowPass {
public:
    explicit ShadowPass(const gl::ShaderLibrary& library);
    // Fits each shadowed light's frustum tightly around the scene bounds (tight near/far
    // keeps depth precision) and renders all objects. Returns one view per scene light.
    std::vector<ShadowView> run(const Scene& scene, const GpuScene& gpu,
                                const ShadowTargets& targets);

private:
    gl::Program mDepth;              // depth only (render.transmission off)
    TranslucencyPass mTranslucency;  // depth + TSM, and the exits (render.transmission on)
};

}  // namespace dermis
