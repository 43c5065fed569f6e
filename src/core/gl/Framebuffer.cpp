#include "dermis/gl/Framebuffer.h"

#include "dermis/base/Error.h"

namespace dermis::gl {

namespace {
GLuint createFramebuffer() {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    return id;
}
}  // namespace

Framebuffer::Framebuffer(std::initializer_list<Attachment> attachments, std::string_view label)
    : Object(createFramebuffer()), mLabel(label) {
    setLabel(GL_FRAMEBUFFER, id(), label);
    std::vector<GLenum> drawBuffers;
    for (const Attachment& a : attachments) {
        DERMIS_ASSERT(a.texture && *a.texture);
        if (a.layer < 0)
            glNamedFramebufferTexture(id(), a.point, a.texture->id(), 0);
        else
            glNamedFramebufferTextureLayer(id(), a.point, a.texture->id(), 0, a.layer);
        if (a.point >= GL_COLOR_ATTACHMENT0 && a.point <= GL_COLOR_ATTACHMENT15)
            drawBuffers.push_back(a.point);
        mAttached.push_back(a.texture->id());
        mWidth = a.texture->width();
        mHeight = a.texture->height();
    }
    mColorAttachments = static_cast<int>(drawBuffers.size());
    if (drawBuffers.empty())
        glNamedFramebufferDrawBuffer(id(), GL_NONE);
    else
        glNamedFramebufferDrawBuffers(id(), static_cast<GLsizei>(drawBuffers.size()),
                                      drawBuffers.data());
    const GLenum status = glCheckNamedFramebufferStatus(id(), GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error("framebuffer '{}' is incomplete (status 0x{:x})", mLabel, status);
}

void Framebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, id());
    glViewport(0, 0, mWidth, mHeight);
}

void Framebuffer::checkNotSampling(std::initializer_list<const Texture*> inputs) const {
    for (const Texture* t : inputs)
        for (GLuint attached : mAttached)
            if (t && t->id() == attached)
                throw Error(
                    "framebuffer '{}': a draw would sample texture {} while writing it (feedback "
                    "loop)",
                    mLabel, attached);
}

}  // namespace dermis::gl
