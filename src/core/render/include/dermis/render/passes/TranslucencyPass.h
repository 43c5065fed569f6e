#pragma once
// Pass 1′: the modified translucent shadow maps (technique §6.1), one light at a time,
// called by ShadowPass for each shadowed light when render.transmission is on:
//   in:  every object, the light and its fitted light-space matrix (ShadowPass)
//   out: in one draw, the light's depth (its shadow map: the rasterisation is shared) and
//        its TSM layer (the light-facing point's distance along the light's path, uv,
//        normal, object; layout in shaders/common/tsm.glsl); in a second draw with a min
//        blend and no depth test, the nearest distance at which the light's path leaves a
//        surface (the air-gap test of the irradiance pass)
#include <glm/mat4x4.hpp>

#include "dermis/gl/Program.h"
#include "dermis/render/resources/GpuScene.h"
#include "dermis/render/resources/Targets.h"

namespace dermis {

class TranslucencyPass {
public:
    explicit TranslucencyPass(const gl::ShaderLibrary& library);
    // Draws layer `layer` of targets.maps, targets.translucent and targets.exits. Expects
    // the shadow pass's depth state (depth test, polygon offset) and restores it.
    void drawLayer(const GpuScene& gpu, const LightDesc& light, const glm::mat4& viewProj,
                   const ShadowTargets& targets, int layer);

private:
    gl::Program mDepthAndTsm;
    gl::Program mExits;
};

}  // namespace dermis
