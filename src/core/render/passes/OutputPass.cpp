#include "dermis/render/passes/OutputPass.h"

#include <cmath>

#include "dermis/gl/Debug.h"
#include "dermis/scene/Limits.h"

namespace dermis {

OutputPass::OutputPass(const gl::ShaderLibrary& library)
    : mOutput(library, {.label = "output",
                        .vertex = "common/fullscreen.vert",
                        .fragment = "output/output.frag"}),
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

void OutputPass::run(const RenderDesc& render, ScreenTargets& screen) {
    gl::DebugGroup group("output");
    screen.outputFb.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    // The sRGB target encodes on write when GL_FRAMEBUFFER_SRGB is on (technique §7).
    if (screen.gamma) glEnable(GL_FRAMEBUFFER_SRGB);
    mOutput.use();
    mOutput.set("uExposureScale", std::exp2(render.exposure));
    mOutput.set("uTonemap", static_cast<int>(render.tonemap));
    glBindTextureUnit(DERMIS_UNIT_SOURCE, screen.hdr.id());
    mTriangle.draw();
    glDisable(GL_FRAMEBUFFER_SRGB);
}

}  // namespace dermis
