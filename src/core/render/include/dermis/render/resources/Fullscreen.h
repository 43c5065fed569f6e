#pragma once
// The full-screen triangle the UV-space image passes draw (vertices from gl_VertexID,
// shaders/common/fullscreen.vert). Not a pass: a piece of GL state passes share.
#include "dermis/gl/VertexArray.h"

namespace dermis {

class FullscreenTriangle {
public:
    FullscreenTriangle() : mEmpty("fullscreen triangle") {}
    void draw() const {
        glBindVertexArray(mEmpty.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

private:
    gl::VertexArray mEmpty;
};

}  // namespace dermis
