#pragma once
// What `dermis view` is started with (its command line), shared by the loop and the session.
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

}  // namespace dermis::viewer
