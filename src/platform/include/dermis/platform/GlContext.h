#pragma once
// OpenGL 4.5 core contexts for the apps and tests. The core library never creates a
// context (docs/architecture.md); dermis::platform does: EGL headless (Mesa surfaceless, NVIDIA
// device platform) for render/bench/tests, GLFW windows for the viewer.
#include <memory>
#include <string>

namespace dermis::platform {

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual void makeCurrent() = 0;
    // GL_RENDERER / GL_VERSION of the current context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    std::string rendererName() const;
    std::string versionString() const;
};

// KHR_debug output to stderr: on in debug builds, and wherever DERMIS_GL_DEBUG=1.
bool debugOutputRequested();

struct ContextOptions {
    bool debug = debugOutputRequested();
};

// A surfaceless OpenGL 4.5 core context; throws dermis::Error saying what to install
// when none can be had.
std::unique_ptr<GlContext> createHeadlessContext(const ContextOptions& options = {});

// Installs a KHR_debug message callback on the current context that prints
// errors and warnings to stderr (used in debug builds and with DERMIS_GL_DEBUG=1).
void enableDebugOutput();

}  // namespace dermis::platform
