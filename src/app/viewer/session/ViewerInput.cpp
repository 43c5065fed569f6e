// The viewer's input: mouse drags and wheel move the camera and the selected light, keys are
// the shortcuts the Shortcuts overlay lists.
#include "viewer/session/ViewerInput.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "dermis/render/Renderer.h"
#include "dermis/scene/SceneLoader.h"
#include "dermis/scene/View.h"
#include "dermis/tools/viewer/OrbitCamera.h"
#include "viewer/session/Screenshot.h"
#include "viewer/session/ViewerActions.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer::detail {

using json = nlohmann::json;
using tools::viewer::orbit;
using tools::viewer::pan;
using tools::viewer::turnDirection;
using tools::viewer::zoom;

void handleInput(ViewerState& state) {
    ImGuiIO& io = ImGui::GetIO();
    GLFWwindow* win = state.window->handle();
    int fbW = 0, fbH = 0;
    glfwGetFramebufferSize(win, &fbW, &fbH);
    if (!io.WantCaptureMouse) {
        const ImVec2 d = io.MouseDelta;
        Scene scene = state.renderer->scene();
        bool cameraMoved = false, lightMoved = false;
        const bool shift = io.KeyShift;
        if ((d.x != 0 || d.y != 0) && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f) &&
            !shift) {
            orbit(scene.camera, d.x * 0.3f, d.y * 0.3f);
            cameraMoved = true;
        } else if ((d.x != 0 || d.y != 0) &&
                   (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f) ||
                    (shift && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)))) {
            pan(scene.camera, d.x, d.y, fbH);
            cameraMoved = true;
        } else if ((d.x != 0 || d.y != 0) && ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) &&
                   state.selectedLight < int(scene.lights.size())) {
            LightDesc& l = scene.lights[state.selectedLight];
            if (l.type == LightType::Directional) {
                l.toLight = turnDirection(scene.camera, l.toLight, d.x * 0.3f, d.y * 0.3f);
            } else {
                const glm::vec3 off = l.position - scene.camera.target;
                l.position =
                    scene.camera.target +
                    turnDirection(scene.camera, off, d.x * 0.3f, d.y * 0.3f) * glm::length(off);
            }
            lightMoved = true;
        }
        if (io.MouseWheel != 0) {
            zoom(scene.camera, io.MouseWheel);
            cameraMoved = true;
        }
        if (cameraMoved || lightMoved) {
            const json s = sceneToJson(scene);
            const json before = state.doc;
            if (cameraMoved) state.doc["camera"] = s["camera"];
            if (lightMoved) state.doc["lights"] = s["lights"];
            if (!applyDoc(state, cameraMoved ? "camera" : "light")) state.doc = before;
        }
    }
    if (io.WantCaptureKeyboard) return;
    if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) {
        state.doc["camera"] = state.homeCamera;
        applyDoc(state, "reset camera");
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_V, false)) {
        state.vsync = !state.vsync;
        glfwSwapInterval(state.vsync ? 1 : 0);
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_G, false)) state.showGui = !state.showGui;
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false) || ImGui::IsKeyPressed(GLFW_KEY_H, false))
        state.showHelp = !state.showHelp;
    static const char* const kViewKeys[] = {"final",      "diffuse", "specular",
                                            "irradiance", "stretch", "transmission"};
    for (int i = 0; i < 6; ++i)
        if (ImGui::IsKeyPressed(GLFW_KEY_1 + i, false)) setView(state, kViewKeys[i]);
    const auto view = parseView(state.renderer->scene().render.view);
    const UvTargets* uv = state.renderer->uvTargets(0);
    if (view && uv &&
        (ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET, false) ||
         ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET, false))) {
        const int levels = uv->plan.levelCount();
        int level =
            view->isUvSpace() && view->kind != View::Kind::Stretch ? view->irradianceLevel() : 0;
        level += ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET, false) ? 1 : -1;
        level = std::clamp(level, 0, levels - 1);
        setView(state, level == 0 ? "irradiance" : fmt::format("blur:{}", level));
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_P, false)) screenshot(state, state.shotPath);
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) saveScene(state, state.savePath);
    if (ImGui::IsKeyPressed(GLFW_KEY_F5, false) && !state.sceneFile.empty())
        loadSceneFile(state, state.sceneFile, state.overrides);
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Q, false)) state.quit = true;
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) state.showHelp = false;
}

}  // namespace dermis::viewer::detail
