// The "Error" window: the last error the viewer reported, at the bottom, until dismissed.
#include <imgui.h>

#include <algorithm>

#include "viewer/panels/Panels.h"

namespace dermis::viewer::detail {

void drawErrorPanel(std::string& error) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y - 8), ImGuiCond_Always,
                            ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(std::min(io.DisplaySize.x - 16, 720.0f), 0));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.45f, 0.08f, 0.08f, 0.92f));
    ImGui::Begin("Error", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextWrapped("%s", error.c_str());
    if (ImGui::SmallButton("dismiss")) error.clear();
    ImGui::End();
    ImGui::PopStyleColor();
}

}  // namespace dermis::viewer::detail
