// The "Timings" panel: each pass's time and whether it ran this frame, the first object's
// culling, the frame and render times plotted, live GL objects and GL errors.
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <string_view>
#include <vector>

#include "dermis/gl/Object.h"
#include "dermis/render/PassTimer.h"
#include "dermis/render/Renderer.h"
#include "viewer/panels/Panels.h"
#include "viewer/session/Diagnostics.h"

namespace dermis::viewer::detail {

void drawTimingsPanel(const PassTimer& timer, const Renderer& renderer, const FrameStats& stats) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 348, 196), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 350), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Timings")) {
        ImGui::End();
        return;
    }
    ImGui::TextWrapped("%s", timer.stalling()
                                 ? "CPU time around glFinish per pass (this driver's timer "
                                   "queries read 0; as dermis bench)"
                                 : "GL timer queries, a ring of 4 frames (read without waiting)");
    double total = 0.0;
    if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("ms");
        ImGui::TableSetupColumn("this frame");
        ImGui::TableHeadersRow();
        // The passes every full frame runs, and those only some frames need (animated
        // meshes, culling) when they ran.
        for (const PassId pass : kPassIds) {
            const auto& frame = timer.frame();
            const auto it =
                std::find_if(frame.begin(), frame.end(),
                             [&](const PassTimer::Sample& s) { return s.pass == pass; });
            if (passIsOccasional(pass) && !timer.ran(pass)) continue;
            const std::string_view name = passName(pass);
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(name.data(), name.data() + name.size());
            ImGui::TableNextColumn();
            if (it != frame.end()) {
                ImGui::Text("%.2f", it->ms());
                total += it->ms();
            } else {
                ImGui::TextDisabled("-");
            }
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(timer.ran(pass) ? "ran" : "reused");
        }
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted("total");
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", total);
        ImGui::EndTable();
    }
    // Culling and LOD of the first object as the last frame used them (a small readback).
    if (renderer.uvTargets(0)) {
        const Renderer::CullStats c = renderer.cullStats(0);
        ImGui::TextWrapped("object 0: irradiance %d², %.0f %% of its texels shaded",
                           c.lodSizeTexels, 100.0 * c.shadedFraction);
    }
    const std::vector<float>& frameMs = stats.frameMsHistory;
    const std::vector<float>& renderMs = stats.renderMsHistory;
    if (!frameMs.empty()) {
        const float last = frameMs.back();
        const float maxMs = *std::max_element(frameMs.begin(), frameMs.end());
        ImGui::PlotLines(
            "##frame", frameMs.data(), int(frameMs.size()), 0,
            fmt::format("frame {:.1f} ms ({:.1f} fps)", last, last > 0 ? 1000.0f / last : 0.0f)
                .c_str(),
            0.0f, maxMs * 1.1f, ImVec2(ImGui::GetContentRegionAvail().x, 60));
        ImGui::PlotLines("##render", renderMs.data(), int(renderMs.size()), 0,
                         fmt::format("render {:.1f} ms", renderMs.back()).c_str(), 0.0f,
                         maxMs * 1.1f, ImVec2(ImGui::GetContentRegionAvail().x, 40));
    }
    ImGui::Text("live GL objects (wrappers): %ld   GL errors: %d", gl::liveObjectCount(),
                glErrorCount());
    ImGui::End();
}

}  // namespace dermis::viewer::detail
