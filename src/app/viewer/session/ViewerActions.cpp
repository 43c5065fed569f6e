// The viewer's edits: the scene-file document re-parsed after each change, files opened,
// reloaded and saved, errors reported.
#include "viewer/session/ViewerActions.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <span>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/render/Renderer.h"
#include "dermis/scene/SceneLoader.h"
#include "dermis/scene/View.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer::detail {

namespace fs = std::filesystem;
using json = nlohmann::json;

json sceneDocument(const ViewerState& state) {
    return sceneToJson(state.renderer->scene(),
                       state.sceneFile.empty() ? fs::path{} : state.sceneFile.parent_path());
}

void reportError(ViewerState& state, const std::string& message) {
    state.error = message;
    state.errorLog.push_back(message);
    if (state.errorLog.size() > 20) state.errorLog.pop_front();
    std::fprintf(stderr, "dermis view: %s\n", message.c_str());
}

bool applyDoc(ViewerState& state, const std::string& what, bool fatalInScript) {
    std::string message;
    try {
        Scene scene = parseScene(state.doc, state.sceneFile);
        state.renderer->setScene(scene);
        state.error.clear();
        return true;
    } catch (const std::exception& e) {
        // dermis::Error for any bad value or file; anything else is reported the same way
        // rather than ending the session.
        message = fmt::format("{}: {}", what, e.what());
    }
    if (fatalInScript && state.scripted) throw Error("{}", message);
    reportError(state, message + " (not applied; the previous scene keeps rendering)");
    return false;
}

void setKey(ViewerState& state, const std::string& assignment) {
    json doc = state.doc;
    applyOverride(doc, assignment, "--script set");
    const json before = state.doc;
    state.doc = doc;
    try {
        if (!applyDoc(state, "set " + assignment, true)) state.doc = before;
    } catch (const Error&) {
        state.doc = before;
        throw;
    }
    // The image renders at the window's size (docs/viewer.md): a set render.width/height
    // resizes the window, as the panel's edit does, and waits for it, so that the steps
    // after it see the new size.
    const RenderDesc& r = state.renderer->scene().render;
    resizeWindowTo(state, r.width, r.height, Wait::ForTheResize, "set " + assignment);
}

void resizeWindowTo(ViewerState& state, int width, int height, Wait wait, const std::string& what) {
    if (!state.window) return;
    GLFWwindow* win = state.window->handle();
    int fbW = 0, fbH = 0;
    glfwGetFramebufferSize(win, &fbW, &fbH);
    if (fbW == width && fbH == height) return;
    glfwSetWindowSize(win, width, height);
    if (wait == Wait::No) return;
    for (int i = 0; i < 200 && (fbW != width || fbH != height); ++i) {
        glfwWaitEventsTimeout(0.01);
        glfwGetFramebufferSize(win, &fbW, &fbH);
    }
    if (fbW != width || fbH != height)
        reportError(state, fmt::format("{}: the window could not be resized to {}x{} (it is "
                                       "{}x{}); the image follows the window",
                                       what, width, height, fbW, fbH));
}

void setView(ViewerState& state, const std::string& view) {
    const json before = state.doc;
    state.doc["render"]["view"] = view;
    if (!applyDoc(state, "view " + view)) state.doc = before;
}

void loadSceneFile(ViewerState& state, const fs::path& file,
                   const std::vector<std::string>& overrides) {
    try {
        Scene scene = loadScene(file, overrides);
        scene.render.width = state.renderer->scene().render.width;
        scene.render.height = state.renderer->scene().render.height;
        state.renderer->setScene(scene);
        state.sceneFile = fs::absolute(file);
        state.overrides = overrides;
        state.doc = sceneDocument(state);
        state.homeCamera = state.doc["camera"];
        state.sceneMtime = fs::last_write_time(state.sceneFile);
        state.error.clear();
    } catch (const Error& e) {
        reportError(state, fmt::format("{} (the previous scene keeps rendering)", e.what()));
    } catch (const fs::filesystem_error& e) {
        reportError(state, fmt::format("{}: {}", file.string(), e.what()));
    } catch (const std::exception& e) {
        // Reached from GLFW's C drop callback: nothing may escape (a crash), as applyDoc.
        reportError(state, fmt::format("{}: {}", file.string(), e.what()));
    }
}

// A dropped or opened file, by what it is: a scene (or a `dermis fit --json` profile) for
// .json, the first object's mesh for .glb/.gltf/.obj, the environment for .hdr/.exr.
void openFile(ViewerState& state, const std::string& path) {
    const std::string ext = base::lowerExtension(fs::path(path));
    const json before = state.doc;
    if (ext == ".json") {
        json j;
        try {
            // The checked reader: a FIFO named *.json is refused, not waited on.
            const std::vector<uint8_t> text =
                base::readFileBytes(path, base::kMaxDocumentFileBytes);
            j = json::parse(text.begin(), text.end(), nullptr, true, true);
        } catch (const std::exception&) {
            j = nullptr;  // loadScene names the problem
        }
        if (j.is_object() && j.contains("gaussians") && !j.contains("objects")) {
            const std::string material = state.renderer->scene().objects.at(0).material;
            state.doc["materials"][material]["profile"] = j;
            if (!applyDoc(state, path + " (profile for material " + material + ")"))
                state.doc = before;
            return;
        }
        loadSceneFile(state, path, {});
        return;
    }
    if (ext == ".glb" || ext == ".gltf" || ext == ".obj") {
        state.doc["objects"][0]["mesh"] = fs::absolute(path).string();
    } else if (ext == ".hdr" || ext == ".exr") {
        state.doc["environment"] = fs::absolute(path).string();
    } else {
        reportError(state,
                    fmt::format("{}: not a scene (.json), mesh (.glb, .gltf, .obj) or environment "
                                "(.hdr, .exr)",
                                path));
        return;
    }
    if (!applyDoc(state, path)) state.doc = before;
}

void saveScene(ViewerState& state, const fs::path& file) {
    try {
        const fs::path abs = fs::absolute(file);
        const std::string text =
            sceneToJson(state.renderer->scene(), abs.parent_path()).dump(2) + "\n";
        base::writeFileAtomic(
            abs, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
        std::fprintf(stderr, "dermis view: saved %s\n", file.string().c_str());
    } catch (const Error& e) {
        if (state.scripted) throw;  // the run ends with this message, printed once
        reportError(state, e.what());
    }
}

// The image takes the whole framebuffer; UV-space views render square (the texture
// fitted, not stretched) and are centred.
void fitRenderSize(ViewerState& state, int fbWidth, int fbHeight) {
    if (fbWidth <= 0 || fbHeight <= 0) return;  // minimised
    const auto view = parseView(state.renderer->scene().render.view);
    int w = fbWidth, h = fbHeight;
    if (view && view->isUvSpace()) w = h = std::min(fbWidth, fbHeight);
    const RenderDesc& r = state.renderer->scene().render;
    if (r.width == w && r.height == h) return;
    const json before = state.doc;
    state.doc["render"]["width"] = w;
    state.doc["render"]["height"] = h;
    if (!applyDoc(state, "window size")) state.doc = before;
}

void watchFile(ViewerState& state) {
    if (!state.watch || state.sceneFile.empty()) return;
    if (Clock::now() - state.lastWatch < std::chrono::milliseconds(500)) return;
    state.lastWatch = Clock::now();
    std::error_code ec;
    const auto t = fs::last_write_time(state.sceneFile, ec);
    if (ec || t == state.sceneMtime) return;
    state.sceneMtime = t;
    std::fprintf(stderr, "dermis view: %s changed on disk; reloading\n",
                 state.sceneFile.string().c_str());
    loadSceneFile(state, state.sceneFile, state.overrides);
}

}  // namespace dermis::viewer::detail
