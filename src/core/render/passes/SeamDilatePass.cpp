#include "dermis/render/passes/SeamDilatePass.h"

#include "dermis/gl/Debug.h"
#include "dermis/scene/Limits.h"

namespace dermis {

SeamDilatePass::SeamDilatePass(const gl::ShaderLibrary& library)
    : mDilate(library, {.label = "seam dilation",
                        .vertex = "common/fullscreen.vert",
                        .fragment = "blur/dilate.frag"}) {}

void SeamDilatePass::run(const gl::Texture& source, const UvLayout& t,
                         const gl::Framebuffer& destination) {
    gl::DebugGroup group("seam dilation");
    destination.checkNotSampling({&source, &t.nearestCovered, &t.coverage});
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    mDilate.use();
    glBindTextureUnit(DERMIS_UNIT_SOURCE, source.id());
    glBindTextureUnit(DERMIS_UNIT_DILATE_NEAREST, t.nearestCovered.id());
    glBindTextureUnit(DERMIS_UNIT_BLUR_COVERAGE, t.coverage.id());
    destination.bind();
    mTriangle.draw();
}

}  // namespace dermis
