#pragma once
// OpenGL 4.5 core contexts for the apps and tests. The core library never creates a
// context (docs/architecture.md); dermis::platform does: EGL headless (Mesa surfaceless, NVIDIA
// device platform) for render/bench/tests, GLFW windows for the viewer.
#include <memory>
#include <string>

namespace dermis::gl {
class DebugSink;
}

namespace dermis::platform {

class GlContext {
public:
    GlContext();
    virtual ~GlContext();
    virtual void makeCurrent() = 0;
    // GL_RENDERER / GL_VERSION of the current context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    std::string rendererName() const;
    std::string versionString() const;

protected:
    // KHR_debug messages but notifications to stderr (gl::printDebugMessage) while the
    // context lives; a derived context calls releaseDebugOutput() before it destroys the
    // GL context, while that is still current.
    void enableDebugOutput();
    void releaseDebugOutput();

private:
    std::unique_ptr<gl::DebugSink> mDebugSink;
};

// KHR_debug output to stderr: on in debug builds, and wherever DERMIS_GL_DEBUG=1.
bool debugOutputRequested();

struct ContextOptions {
    bool debug = debugOutputRequested();
};

// A surfaceless OpenGL 4.5 core context; throws dermis::Error saying what to install
// when none can be had.
std::unique_ptr<GlContext> createHeadlessContext(const ContextOptions& options = {});

}  // namespace dermis::platform
