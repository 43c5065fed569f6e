#pragma once
// `dermis view`: the interactive viewer (docs/viewer.md). GLFW window, Dear ImGui panels
// over the rendered image, the same scene format and --set as `dermis render`.
#include "viewer/session/ViewerOptions.h"

namespace dermis::viewer {

// Opens the window and runs until it is closed (or the script ends). Returns the exit code;
// setup errors (no display, a bad scene or script) throw dermis::Error.
int runViewer(const ViewerOptions& options);

}  // namespace dermis::viewer
