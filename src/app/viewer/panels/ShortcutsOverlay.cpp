// The "Shortcuts" overlay (F1 / H): the mouse and key shortcuts ViewerInput.cpp handles.
#include <imgui.h>

#include "viewer/panels/Panels.h"

namespace dermis::viewer::detail {

namespace {

constexpr const char* kShortcuts[][2] = {
    {"left drag", "orbit the camera about its target"},
    {"middle drag / shift + left drag", "pan"},
    {"wheel", "zoom"},
    {"right drag", "turn the selected light (Lights panel)"},
    {"R", "reset the camera to the scene's"},
    {"V", "vsync on / off"},
    {"G", "hide / show the panels"},
    {"F1 / H", "this list"},
    {"1 .. 6", "view: final, diffuse, specular, irradiance, stretch, transmission"},
    {"[ / ]", "previous / next blur level"},
    {"P", "screenshot (the path in Files)"},
    {"Ctrl+S", "save the scene (the path in Files)"},
    {"F5", "reload the scene file"},
    {"Ctrl+Q", "quit"},
};

}  // namespace

void drawShortcutsOverlay(bool& showHelp) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("Shortcuts", &showHelp,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::BeginTable("keys", 2)) {
            for (const auto& [key, what] : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(key);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(what);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace dermis::viewer::detail
