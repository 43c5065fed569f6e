#pragma once
// Pass 1: shadow maps (technique §7):
//   in:  every object, the scene's lights
//   out: light-space depth for every shadowed light, one layer of a DEPTH32F array each,
//        and per light the matrices and normal offset the lit passes sample it with
#include <vector>

#include "core/gl/Program.h"
#include "core/render/GpuScene.h"
#include "core/render/ShaderUniforms.h"
#include "core/render/Targets.h"

namespace dermis {

class ShadowPass {
public:
    explicit ShadowPass(const gl::ShaderLibrary& library);
    // Fits each shadowed light's frustum tightly around the scene bounds (tight near/far
    // keeps depth precision) and renders all objects. Returns one view per scene light.
    std::vector<ShadowView> run(const Scene& scene, const GpuScene& gpu,
                                const ShadowTargets& targets);

private:
    gl::Program mDepth;
};

}  // namespace dermis
