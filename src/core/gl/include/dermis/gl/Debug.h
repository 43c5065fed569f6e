#pragma once
// KHR_debug groups around passes (visible in RenderDoc / apitrace).
#include <epoxy/gl.h>

#include <string_view>

namespace dermis::gl {

class DebugGroup {
public:
    explicit DebugGroup(std::string_view name) {
        glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(name.size()),
                         name.data());
    }
    ~DebugGroup() { glPopDebugGroup(); }
    DebugGroup(const DebugGroup&) = delete;
    DebugGroup& operator=(const DebugGroup&) = delete;
};

// Throws dermis::Error naming `what` if glGetError reports anything (setup paths only).
void checkError(std::string_view what);

}  // namespace dermis::gl
