// A window with an OpenGL 4.5 core context (GLFW), for the viewer.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "dermis/base/Error.h"
#include "dermis/platform/GlfwWindow.h"

namespace dermis::platform {

namespace {
std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown error";
}
}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title,
                       const ContextOptions& options) {
    if (!glfwInit())
        throw Error("GLFW: cannot initialise ({}); is a display available (DISPLAY / Xvfb)?",
                    lastGlfwError());
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_TRUE);
    mWindow = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!mWindow) {
        const std::string why = lastGlfwError();
        glfwTerminate();
        throw Error(
            "GLFW: no OpenGL 4.5 core window ({}); install Mesa (libgl1-mesa-dri) or a GPU driver",
            why);
    }
    glfwMakeContextCurrent(mWindow);
    glfwSwapInterval(1);
    if (options.debug) enableDebugOutput();
}

GlfwWindow::~GlfwWindow() {
    if (mWindow) {
        glfwMakeContextCurrent(mWindow);
        releaseDebugOutput();
        glfwDestroyWindow(mWindow);
    }
    glfwTerminate();
}

void GlfwWindow::makeCurrent() {
    glfwMakeContextCurrent(mWindow);
}

}  // namespace dermis::platform
