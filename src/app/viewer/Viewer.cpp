// The viewer's loop: input → scene edits → Renderer::render → the image and the panels.
// Every edit goes through the scene-file document: the GUI, the mouse and the script change
// the document, the viewer parses it as `dermis render` parses a file and hands the result
// to Renderer::setScene, which keeps the previous scene on an error. So the saved document
// renders the same image, and a camera-only edit is a view-only change that re-runs only
// the composite and output passes (Renderer::isViewOnlyChange).
//
// The parts: the state they share (ViewerState.h), the edits (ViewerActions.cpp), the mouse
// and keys (ViewerInput.cpp), the script (ScriptRunner.cpp), the stats and GL errors
// (Diagnostics.cpp), the screenshots (Screenshot.cpp) and the panels (panels/).
#include "viewer/Viewer.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_internal.h>  // ImGuiWindow: the panels' content extents (drawPanels)

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "AppScene.h"
#include "dermis/base/Error.h"
#include "dermis/platform/GlfwWindow.h"
#include "dermis/render/Renderer.h"
#include "dermis/scene/SceneLoader.h"
#include "dermis/tools/viewer/ViewerScript.h"
#include "viewer/panels/Panels.h"
#include "viewer/session/Diagnostics.h"
#include "viewer/session/ScriptRunner.h"
#include "viewer/session/ViewerActions.h"
#include "viewer/session/ViewerInput.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer {

namespace fs = std::filesystem;
using detail::Clock;

namespace {

class Viewer {
public:
    explicit Viewer(const ViewerOptions& o);
    ~Viewer();
    int run();

private:
    void drawPanels();

    detail::ViewerState mState;
    detail::ScriptRunner mScript;
};

Viewer::Viewer(const ViewerOptions& o) : mState(o) {
    if (!o.script.empty()) {
        mScript = detail::ScriptRunner(tools::viewer::loadScript(o.script));
        mState.scripted = true;
    }
    mState.overrides = o.overrides;
    app::LoadedScene loaded = app::loadCommandScene(o.scene, o.overrides);
    if (!o.scene.empty()) mState.sceneFile = fs::absolute(o.scene);
    mState.window = std::make_unique<platform::GlfwWindow>(
        o.windowWidth, o.windowHeight, "dermis view", platform::ContextOptions{.debug = true});
    mState.glErrorSink = detail::installGlDebugCallback();
    glfwSwapInterval(mState.vsync ? 1 : 0);
    glfwSetWindowUserPointer(mState.window->handle(), &mState);
    glfwSetDropCallback(mState.window->handle(), [](GLFWwindow* w, int count, const char** paths) {
        auto* state = static_cast<detail::ViewerState*>(glfwGetWindowUserPointer(w));
        for (int i = 0; i < count; ++i) detail::openFile(*state, paths[i]);
    });

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the same layout every start (and in tests)
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(mState.window->handle(), true);
    if (!ImGui_ImplOpenGL3_Init("#version 450"))
        throw Error("ImGui: the OpenGL 3 backend did not initialise (libGL.so.1 not found?)");

    int fbW = 0, fbH = 0;
    glfwGetFramebufferSize(mState.window->handle(), &fbW, &fbH);
    Scene scene = loaded.scene;
    scene.render.width = std::max(fbW, 1);
    scene.render.height = std::max(fbH, 1);
    app::withSceneContext(
        loaded, [&] { mState.renderer = std::make_unique<Renderer>(scene, mState.library); });
    mState.timer = std::make_unique<PassTimer>(PassTimer::Mode::Ring);
    mState.doc = sceneDocument(mState);
    mState.homeCamera = mState.doc["camera"];
    if (!mState.sceneFile.empty()) mState.sceneMtime = fs::last_write_time(mState.sceneFile);
}

Viewer::~Viewer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void Viewer::drawPanels() {
    if (mState.showHelp) detail::drawShortcutsOverlay(mState.showHelp);
    if (!mState.error.empty()) detail::drawErrorPanel(mState.error);
    if (!mState.showGui) return;
    detail::drawScenePanel(mState);
    detail::drawViewsPanel(mState);
    detail::drawTimingsPanel(*mState.timer, *mState.renderer, mState.stats);
    detail::drawProfilePanel(mState);
    detail::drawFilesPanel(mState);
    // How far each panel's widest item passes its right edge this frame (a label cut at
    // the edge); the stats report the most seen, the viewer test allows 2 px (ImGui clips
    // items 4 px past the work area).
    for (const char* name : {"Scene", "Views", "Timings", "Profile", "Files"}) {
        const ImGuiWindow* w = ImGui::FindWindowByName(name);
        if (!w || w->Collapsed || w->Hidden) continue;
        float& most = mState.stats.panelOverflowPx[name];
        most = std::max(most, w->DC.CursorMaxPos.x - w->WorkRect.Max.x);
    }
}

int Viewer::run() {
    GLFWwindow* win = mState.window->handle();
    mState.lastFrameStart = Clock::now();
    while (!glfwWindowShouldClose(win) && !mState.quit) {
        const auto frameStart = Clock::now();
        const double frameMs =
            std::chrono::duration<double, std::milli>(frameStart - mState.lastFrameStart).count();
        mState.lastFrameStart = frameStart;
        glfwPollEvents();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();

        std::string stepLabel;
        if (mState.scripted) {
            mScript.beforeFrame(mState);
            stepLabel = mScript.currentLabel();
        } else {
            detail::handleInput(mState);
            detail::watchFile(mState);
        }
        // After the steps: a script's set render.width/height has resized the window.
        int fbW = 0, fbH = 0;
        glfwGetFramebufferSize(win, &fbW, &fbH);
        detail::fitRenderSize(mState, fbW, fbH);

        const auto renderStart = Clock::now();
        mState.renderer->render(mState.timer.get());
        // Scripts measure each frame's work to its end; interactively the timer's ring
        // reads the times without waiting.
        if (mState.scripted) glFinish();
        const double renderMs =
            std::chrono::duration<double, std::milli>(Clock::now() - renderStart).count();

        detail::drawImage(mState, fbW, fbH);
        drawPanels();
        ImGui::Render();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fbW, fbH);
        glDisable(GL_FRAMEBUFFER_SRGB);
        glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        detail::recordFrame(mState.stats, *mState.timer, renderMs, frameMs, stepLabel,
                            mState.scripted);

        bool keepGoing = true;
        if (mState.scripted) {
            mScript.afterRender();
            keepGoing = mScript.postSteps(mState);
        }
        glfwSwapBuffers(win);
        if (!keepGoing) break;
    }
    return 0;
}

}  // namespace

int runViewer(const ViewerOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace dermis::viewer
