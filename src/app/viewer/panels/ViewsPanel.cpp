// The "Views" panel: a button per view the scene can show (screen, thin parts, UV space),
// and the probe line.
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <string>

#include "dermis/render/Renderer.h"
#include "viewer/panels/Panels.h"
#include "viewer/session/ViewerActions.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer::detail {

void drawViewsPanel(ViewerState& state) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 348, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 180), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Views")) {
        ImGui::End();
        return;
    }
    const std::string current = state.renderer->scene().render.view;
    // Buttons in a row, wrapped onto the next line where the next would pass the panel's
    // right edge (the blur levels at the default panel width).
    auto button = [&](const std::string& name) {
        const ImGuiStyle& style = ImGui::GetStyle();
        const float width = ImGui::CalcTextSize(name.c_str()).x + 2 * style.FramePadding.x;
        if (ImGui::GetCursorPosX() + width > ImGui::GetWindowContentRegionMax().x) ImGui::NewLine();
        const bool on = name == current;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.8f, 0.45f, 0.2f, 1.0f));
        if (ImGui::SmallButton(name.c_str()) && !on) setView(state, name);
        if (on) ImGui::PopStyleColor();
        ImGui::SameLine();
    };
    ImGui::TextUnformatted("screen:");
    ImGui::SameLine();
    for (const char* v : {"final", "diffuse", "specular", "r", "g", "b"}) button(v);
    ImGui::NewLine();
    const Scene& scene = state.renderer->scene();
    const bool shadowed = std::any_of(scene.lights.begin(), scene.lights.end(),
                                      [](const LightDesc& l) { return l.shadow; });
    const bool textureSpace = scene.render.method == RenderMethod::TextureSpace;
    if (scene.render.transmission && shadowed && textureSpace) {
        ImGui::TextUnformatted("thin parts:");
        ImGui::SameLine();
        button("transmission");
        button("thickness");
        ImGui::NewLine();
    }
    // UV-space views show the full-resolution targets (LOD 0), whatever LOD the view uses.
    if (const auto lods = state.renderer->uvLods(0); !lods.empty()) {
        const UvTargets* uv = lods[0];
        ImGui::TextUnformatted("UV space:");
        ImGui::SameLine();
        button("irradiance");
        button("stretch");
        for (int k = 1; k < uv->plan.levelCount(); ++k) button(fmt::format("blur:{}", k));
        ImGui::NewLine();
    } else if (!textureSpace) {
        ImGui::TextDisabled("UV-space and thin-part views: texture-space only (render.method)");
    } else {
        ImGui::TextDisabled("UV-space views: the first object's profile is none");
    }
    ImGui::Separator();
    ImGui::TextWrapped("%s", state.probe.empty() ? "probe: hover the image" : state.probe.c_str());
    ImGui::End();
}

}  // namespace dermis::viewer::detail
