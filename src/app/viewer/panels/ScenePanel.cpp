// The "Scene" panel: vsync, camera reset, the lights' direction spheres and every scene key
// as a widget (SceneEditor).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "dermis/render/Renderer.h"
#include "dermis/scene/SceneLoader.h"
#include "viewer/panels/Panels.h"
#include "viewer/session/ViewerActions.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer::detail {

using json = nlohmann::json;

namespace {

void lightSphere(ViewerState& state, int i) {
    // The light's to_light in camera space on a disc: centre = towards the viewer; drag to
    // set it on the front hemisphere (shift: the back one, for backlighting).
    const Scene& scene = state.renderer->scene();
    const CameraDesc& c = scene.camera;
    const glm::vec3 forward = glm::normalize(c.target - c.eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::normalize(c.up)));
    const glm::vec3 up = glm::cross(right, forward);
    const LightDesc& l = scene.lights[i];
    const glm::vec3 dir =
        l.type == LightType::Directional ? l.toLight : glm::normalize(l.position - c.target);
    const float radius = ImGui::GetFontSize() * 3.0f;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 centre(p0.x + radius, p0.y + radius);
    ImGui::InvisibleButton("sphere", ImVec2(radius * 2, radius * 2));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddCircleFilled(centre, radius, IM_COL32(40, 40, 48, 255), 48);
    dl->AddCircle(centre, radius, IM_COL32(160, 160, 160, 255), 48);
    const float x = glm::dot(dir, right), y = glm::dot(dir, up), z = -glm::dot(dir, forward);
    const ImVec2 dot(centre.x + x * radius, centre.y - y * radius);
    if (z >= 0)
        dl->AddCircleFilled(dot, 5.0f, IM_COL32(255, 220, 120, 255));
    else
        dl->AddCircle(dot, 5.0f, IM_COL32(255, 220, 120, 255));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "drag: light direction seen from the camera (filled: in front)\n"
            "shift + drag: behind the object");
    if (ImGui::IsItemActive()) {
        const ImVec2 m = ImGui::GetIO().MousePos;
        float mx = (m.x - centre.x) / radius, my = -(m.y - centre.y) / radius;
        const float r2 = mx * mx + my * my;
        if (r2 > 0.999f) {
            const float s = std::sqrt(0.999f / r2);
            mx *= s;
            my *= s;
        }
        float mz = std::sqrt(std::max(0.0f, 1.0f - mx * mx - my * my));
        if (ImGui::GetIO().KeyShift) mz = -mz;
        const glm::vec3 world = glm::normalize(mx * right + my * up - mz * forward);
        Scene edited = scene;
        if (l.type == LightType::Directional)
            edited.lights[i].toLight = world;
        else
            edited.lights[i].position = c.target + world * glm::length(l.position - c.target);
        const json before = state.doc;
        state.doc["lights"] = sceneToJson(edited)["lights"];
        if (!applyDoc(state, "light direction")) state.doc = before;
    }
}

}  // namespace

void drawScenePanel(ViewerState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, std::max(200.0f, io.DisplaySize.y - 196)),
                             ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Scene")) {
        ImGui::End();
        return;
    }
    if (ImGui::Checkbox("vsync", &state.vsync)) glfwSwapInterval(state.vsync ? 1 : 0);
    ImGui::SameLine();
    if (ImGui::Button("reset camera")) {
        state.doc["camera"] = state.homeCamera;
        applyDoc(state, "reset camera");
    }
    ImGui::SameLine();
    ImGui::Checkbox("shortcuts", &state.showHelp);
    const auto& lights = state.renderer->scene().lights;
    if (!lights.empty() && ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (int i = 0; i < int(lights.size()); ++i) {
            ImGui::PushID(i);
            if (i % 3) ImGui::SameLine();
            ImGui::BeginGroup();
            ImGui::RadioButton(fmt::format("light {}", i).c_str(), &state.selectedLight, i);
            lightSphere(state, i);
            ImGui::EndGroup();
            ImGui::PopID();
        }
        ImGui::TextDisabled("right drag in the image turns the selected light");
    }
    if (ImGui::CollapsingHeader("Keys (from the scene key table)",
                                ImGuiTreeNodeFlags_DefaultOpen)) {
        json edited = state.doc;
        if (state.editor.draw(edited)) {
            // The image renders at the window's size: an edited render.width/height
            // resizes the window (a UV-space view stays square inside it).
            const RenderDesc& r = state.renderer->scene().render;
            const int w = edited["render"]["width"].get<int>();
            const int h = edited["render"]["height"].get<int>();
            if (w != r.width || h != r.height) resizeWindowTo(state, w, h, Wait::No, "edit");
            state.doc = edited;
            // A failed parse keeps the edit in the panel (so it can be corrected) and the
            // previous scene on screen.
            applyDoc(state, "edit");
        }
    }
    ImGui::End();
}

}  // namespace dermis::viewer::detail
