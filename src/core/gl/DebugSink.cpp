// The KHR_debug sink: one callback that forwards to the sink's listener.
#include "dermis/gl/DebugSink.h"

#include <cstdio>
#include <string>
#include <utility>

namespace dermis::gl {

DebugSink::DebugSink(DebugListener listener) : mListener(std::move(listener)) {
    void* callback = nullptr;
    void* param = nullptr;
    glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &callback);
    glGetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &param);
    mPreviousCallback = reinterpret_cast<GLDEBUGPROC>(callback);
    mPreviousParam = param;
    mPreviousOutput = glIsEnabled(GL_DEBUG_OUTPUT) == GL_TRUE;
    mPreviousSynchronous = glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS) == GL_TRUE;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(&DebugSink::deliver, this);
}

DebugSink::~DebugSink() {
    glDebugMessageCallback(mPreviousCallback, mPreviousParam);
    if (!mPreviousSynchronous) glDisable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    if (!mPreviousOutput) glDisable(GL_DEBUG_OUTPUT);
}

void GLAPIENTRY DebugSink::deliver(GLenum source, GLenum type, GLuint id, GLenum severity,
                                   GLsizei length, const GLchar* message, const void* self) {
    const auto* sink = static_cast<const DebugSink*>(self);
    const std::string_view text =
        length >= 0 ? std::string_view(message, size_t(length)) : std::string_view(message);
    if (sink && sink->mListener) sink->mListener({source, type, id, severity, text});
}

void printDebugMessage(const DebugMessage& m) {
    if (m.severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    const std::string text(m.text);
    std::fprintf(stderr, "GL %s: %s\n", m.type == GL_DEBUG_TYPE_ERROR ? "error" : "debug",
                 text.c_str());
}

}  // namespace dermis::gl
