// The "Files" panel: the scene file and its reload-on-change, open a file, save the scene,
// take a screenshot.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>
#include <string>

#include "viewer/panels/Panels.h"
#include "viewer/session/Screenshot.h"
#include "viewer/session/ViewerActions.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer::detail {

namespace {

// The scene file as the panel shows it: relative to the current folder when it lies under
// it (as it was most likely typed), else absolute; "built-in" without a file.
std::string sceneLabel(const std::filesystem::path& file) {
    if (file.empty()) return "built-in";
    std::error_code ec;
    const std::filesystem::path cwd = std::filesystem::current_path(ec);
    if (ec) return file.string();
    const std::filesystem::path rel = file.lexically_relative(cwd);
    return rel.empty() || *rel.begin() == ".." ? file.string() : rel.string();
}

}  // namespace

void drawFilesPanel(ViewerState& state) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(8, io.DisplaySize.y - 178), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 170), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Files")) {
        ImGui::End();
        return;
    }
    ImGui::TextWrapped("scene: %s", sceneLabel(state.sceneFile).c_str());
    ImGui::Checkbox("reload when the file changes", &state.watch);
    // The path fields leave the widest button's width on their right (buttons aligned).
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::PushItemWidth(
        -(ImGui::CalcTextSize("save scene").x + 2 * style.FramePadding.x + style.ItemSpacing.x));
    ImGui::InputText("##open", &state.openPath);
    ImGui::SameLine();
    if (ImGui::Button("open") && !state.openPath.empty()) openFile(state, state.openPath);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "a scene or fit profile (.json), mesh (.glb .gltf .obj) or HDR\n"
            "(.hdr .exr); or drop the file on the window");
    ImGui::InputText("##save", &state.savePath);
    ImGui::SameLine();
    if (ImGui::Button("save scene")) saveScene(state, state.savePath);
    ImGui::InputText("##shot", &state.shotPath);
    ImGui::SameLine();
    if (ImGui::Button("screenshot")) screenshot(state, state.shotPath);
    ImGui::PopItemWidth();
    ImGui::End();
}

}  // namespace dermis::viewer::detail
