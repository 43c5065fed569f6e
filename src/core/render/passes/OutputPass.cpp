#include "dermis/render/passes/OutputPass.h"

#include <fmt/format.h>

#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/gl/Debug.h"
#include "dermis/scene/Limits.h"

namespace dermis {

OutputPass::OutputPass(const gl::ShaderLibrary& library)
    : mLibrary(library),
      mTextureView(library, {.label = "texture view",
                             .vertex = "common/fullscreen.vert",
                             .fragment = "output/texture_view.frag"}) {}

void OutputPass::showTexture(const gl::Texture& texture, const glm::vec4& scale,
                             ScreenTargets& screen) {
    gl::DebugGroup group("texture view");
    screen.hdrColourFb.checkNotSampling({&texture});
    screen.hdrColourFb.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    mTextureView.use();
    mTextureView.set("uScale", scale);
    glBindTextureUnit(DERMIS_UNIT_SOURCE, texture.id());
    mTriangle.draw();
}

size_t OutputPass::variant(int samples) const {
    size_t index = 0;
    while ((1 << index) < samples && index + 1 < mOutput.size()) ++index;
    return index;
}

void OutputPass::prepare(int samples) {
    // One variant per sample count (1, 2, 4, 8, 16), compiled when a target with that
    // count is first allocated (so render() itself never compiles, nor throws).
    prepareVariant(1);
    prepareVariant(samples);
}

void OutputPass::prepareVariant(int samples) {
    const size_t index = variant(samples);
    gl::Program& p = mOutput[index];
    if (!p.id())
        p = gl::Program(mLibrary, {.label = fmt::format("output ({} samples)", 1 << index),
                                   .vertex = "common/fullscreen.vert",
                                   .fragment = "output/output.frag",
                                   .defines = {fmt::format("OUTPUT_SAMPLES {}", 1 << index)}});
}

void OutputPass::run(const RenderDesc& render, ScreenTargets& screen, Source source) {
    screen.outputFb.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    // The sRGB target encodes on write when GL_FRAMEBUFFER_SRGB is on (technique §7).
    if (screen.gamma) glEnable(GL_FRAMEBUFFER_SRGB);
    const bool samples = source == Source::CompositeSamples && screen.samples > 1;
    const gl::Program& p = mOutput[variant(samples ? screen.samples : 1)];
    DERMIS_ASSERT(p.id() && "OutputPass::prepare was not called for this sample count");
    p.use();
    p.set("uExposureScale", std::exp2(render.exposure));
    p.set("uTonemap", static_cast<int>(render.tonemap));
    glBindTextureUnit(DERMIS_UNIT_SOURCE, samples ? screen.msaaHdr.id() : screen.hdr.id());
    mTriangle.draw();
    glDisable(GL_FRAMEBUFFER_SRGB);
}

}  // namespace dermis
