#pragma once
// Pass 5: the output (technique §7 gamma):
//   in:  linear HDR radiance
//   out: × 2^exposure, tone curve, sRGB-encoded once by the SRGB8_ALPHA8 target
// Also draws a UV-space texture over the HDR target for the intermediate views
// (irradiance, blur:K, stretch), which then go through the same output.
#include <glm/vec4.hpp>

#include "dermis/gl/Program.h"
#include "dermis/render/resources/Fullscreen.h"
#include "dermis/render/resources/Targets.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis {

class OutputPass {
public:
    explicit OutputPass(const gl::ShaderLibrary& library);
    void run(const RenderDesc& render, ScreenTargets& screen);
    void showTexture(const gl::Texture& texture, const glm::vec4& scale, ScreenTargets& screen);

private:
    gl::Program mOutput, mTextureView;
    FullscreenTriangle mTriangle;
};

}  // namespace dermis
