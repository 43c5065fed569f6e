#pragma once
// Internal to the viewer: its two screenshots, the rendered image (the bytes `dermis render`
// writes) and the whole window with its panels.
#include <filesystem>

struct GLFWwindow;

namespace dermis::viewer::detail {

struct ViewerState;

// The renderer's output as a PNG; an error is reported (and ends a script).
void screenshot(ViewerState& state, const std::filesystem::path& file);
// The window's back buffer as a PNG (opaque), read before the swap.
void windowScreenshot(GLFWwindow* window, const std::filesystem::path& file);

}  // namespace dermis::viewer::detail
