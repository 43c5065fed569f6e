#pragma once
// A framebuffer built once for its targets: the attachments are given to the
// constructor, the draw buffers set and completeness checked there (an incomplete one
// throws naming its label), never re-attached per draw. Because it knows what it
// writes, it can refuse a draw that would also sample one of those textures (a
// feedback loop: undefined in OpenGL, silently tolerated by some drivers).
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "dermis/gl/Object.h"
#include "dermis/gl/Texture.h"

namespace dermis::gl {

struct Attachment {
    GLenum point;  // GL_COLOR_ATTACHMENTi, GL_DEPTH_ATTACHMENT
    const Texture* texture;
    int layer = -1;  // one layer of an array texture; −1: the whole (2D) texture
};

class Framebuffer : public Object<detail::deleteFramebuffer> {
public:
    Framebuffer() = default;
    // Colour attachments become the draw buffers in the order given.
    Framebuffer(std::initializer_list<Attachment> attachments, std::string_view label);
    // Binds for drawing and sets the viewport to the attachments' size.
    void bind() const;
    int width() const { return mWidth; }
    int height() const { return mHeight; }
    const std::string& label() const { return mLabel; }
    int colorAttachmentCount() const { return mColorAttachments; }
    // Throws dermis::Error if any of `inputs` (textures about to be sampled) is attached.
    void checkNotSampling(std::initializer_list<const Texture*> inputs) const;

private:
    std::vector<GLuint> mAttached;
    int mWidth = 0, mHeight = 0;
    int mColorAttachments = 0;
    std::string mLabel;
};

}  // namespace dermis::gl
