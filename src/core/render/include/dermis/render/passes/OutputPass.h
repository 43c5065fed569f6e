#pragma once
// Pass 5: the output (technique §7 gamma):
//   in:  linear HDR radiance
//   out: × 2^exposure, tone curve, sRGB-encoded once by the SRGB8_ALPHA8 target
// With render.msaa the composite's samples are each exposed, tone mapped and clamped, then
// averaged (the mean of what each sample displays; the HDR target keeps the box mean).
// Also draws a UV-space texture over the HDR target for the intermediate views
// (irradiance, blur:K, stretch), which then go through the same output.
#include <array>
#include <glm/vec4.hpp>

#include "dermis/gl/Program.h"
#include "dermis/render/resources/Fullscreen.h"
#include "dermis/render/resources/Targets.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis {

class OutputPass {
public:
    explicit OutputPass(const gl::ShaderLibrary& library);
    // CompositeSamples: the composite drew into the multisample target (every view but
    // the UV-space textures); Resolved: the single-sample HDR target (showTexture's).
    enum class Source { CompositeSamples, Resolved };
    void run(const RenderDesc& render, ScreenTargets& screen, Source source);
    // Compiles the variant for this many samples per pixel (and the single-sample one):
    // call after each ScreenTargets::allocate; run() expects it. Throws on a GL error.
    void prepare(int samples);
    void showTexture(const gl::Texture& texture, const glm::vec4& scale, ScreenTargets& screen);

private:
    size_t variant(int samples) const;
    void prepareVariant(int samples);

    const gl::ShaderLibrary& mLibrary;
    std::array<gl::Program, 5> mOutput;  // 1, 2, 4, 8, 16 samples
    gl::Program mTextureView;
    FullscreenTriangle mTriangle;
};

}  // namespace dermis
