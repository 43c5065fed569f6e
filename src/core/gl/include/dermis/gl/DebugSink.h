#pragma once
// The one KHR_debug sink. The platform's stderr printer (debug builds, DERMIS_GL_DEBUG=1),
// the viewer's GL error counter and the GPU tests' message collector are listeners of the
// same callback, installed by a DebugSink for as long as it lives.
#include <epoxy/gl.h>

#include <functional>
#include <memory>
#include <string_view>

namespace dermis::gl {

struct DebugMessage {
    GLenum source = 0, type = 0;
    GLuint id = 0;
    GLenum severity = 0;
    std::string_view text;
};
using DebugListener = std::function<void(const DebugMessage&)>;

// Enables synchronous KHR_debug output on the current context and hands every message to
// `listener` while the sink lives. The destructor puts back the callback, its user
// parameter and the two enables it found, so sinks nest (a test's collector inside the
// platform's printer). The context must still be current when the sink is destroyed.
class DebugSink {
public:
    explicit DebugSink(DebugListener listener);
    ~DebugSink();
    DebugSink(const DebugSink&) = delete;
    DebugSink& operator=(const DebugSink&) = delete;

private:
    static void GLAPIENTRY deliver(GLenum source, GLenum type, GLuint id, GLenum severity,
                                   GLsizei length, const GLchar* message, const void* self);
    DebugListener mListener;
    GLDEBUGPROC mPreviousCallback = nullptr;
    const void* mPreviousParam = nullptr;
    bool mPreviousOutput = false, mPreviousSynchronous = false;
};

// The platform's listener: every message but notifications to stderr, one line each
// ("GL error: ..." for errors, "GL debug: ..." for the rest).
void printDebugMessage(const DebugMessage& message);

}  // namespace dermis::gl
