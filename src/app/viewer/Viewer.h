#pragma once
// `dermis view`: the interactive viewer (docs/viewer.md). GLFW window, Dear ImGui panels
// over the rendered image, the same scene format and --set as `dermis render`.
#include <string>
#include <vector>

namespace dermis::viewer {

struct ViewerOptions {
    std::string scene;                   // empty: the built-in default, as render
    std::vector<std::string> overrides;  // --set
    std::string script;                  // --script FILE.json: replay steps, then quit
    int windowWidth = 1280, windowHeight = 800;
    bool vsync = true;  // the interactive default; scripts start with vsync off
};

// Opens the window and runs until it is closed (or the script ends). Returns the exit code;
// setup errors (no display, a bad scene or script) throw dermis::Error.
int runViewer(const ViewerOptions& options);

}  // namespace dermis::viewer
