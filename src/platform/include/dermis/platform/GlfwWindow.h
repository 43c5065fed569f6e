#pragma once
// The viewer's window: a GlContext that is also a GLFW window (input, swap).
#include <string>

#include "dermis/platform/GlContext.h"

struct GLFWwindow;

namespace dermis::platform {

class GlfwWindow final : public GlContext {
public:
    // Throws dermis::Error when there is no display or no 4.5 core context.
    GlfwWindow(int width, int height, const std::string& title, const ContextOptions& options = {});
    ~GlfwWindow() override;
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;
    void makeCurrent() override;
    GLFWwindow* handle() const { return mWindow; }

private:
    GLFWwindow* mWindow = nullptr;
};

}  // namespace dermis::platform
