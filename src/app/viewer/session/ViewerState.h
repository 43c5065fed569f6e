#pragma once
// Internal to the viewer: the state its parts share (the loop in Viewer.cpp, the input in
// ViewerInput.cpp, the edits in ViewerActions.cpp, the script runner, the panels): the window,
// the renderer, the scene-file document the panels edit and what the GUI shows.
#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dermis/gl/ShaderLibrary.h"
#include "dermis/gl/Texture.h"
#include "dermis/platform/GlfwWindow.h"
#include "dermis/render/PassTimer.h"
#include "dermis/render/Renderer.h"
#include "viewer/session/Diagnostics.h"
#include "viewer/session/SceneEditor.h"
#include "viewer/session/ViewerOptions.h"

namespace dermis::viewer::detail {

using Clock = std::chrono::steady_clock;

// Where the image is on screen, in window pixels.
struct ImageRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// The members are destroyed in reverse order: the GL objects before the window's context.
struct ViewerState {
    explicit ViewerState(const ViewerOptions& o) : options(o), vsync(o.vsync) {}

    ViewerOptions options;
    std::unique_ptr<platform::GlfwWindow> window;
    std::unique_ptr<gl::DebugSink> glErrorSink;  // the GL error counter (Diagnostics)
    gl::ShaderLibrary library;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<PassTimer> timer;
    SceneEditor editor;
    std::filesystem::path sceneFile;  // empty: a built-in scene
    std::vector<std::string> overrides;
    nlohmann::json doc;         // the document the panels edit
    nlohmann::json homeCamera;  // the scene's camera, for reset
    gl::Texture display;        // RGBA8 copy of the output's bytes, what ImGui draws
    ImageRect imageRect;        // where the image is on screen, in window pixels

    bool showGui = true, showHelp = false, vsync = true, watch = true, quit = false;
    int selectedLight = 0;
    std::string error;
    std::deque<std::string> errorLog;
    std::string savePath = "scene-saved.json", shotPath = "screenshot.png", openPath;
    std::string fitPath;
    std::string profileMaterial;  // the material the Profile panel shows
    std::filesystem::file_time_type sceneMtime{};
    Clock::time_point lastWatch = Clock::now();
    std::string probe;  // the probe line under the cursor

    FrameStats stats;
    Clock::time_point lastFrameStart{};

    bool scripted = false;  // --script: errors end the run, frames end with glFinish
};

}  // namespace dermis::viewer::detail
