// The "Profile" panel: a material's diffusion profile R(r) plotted per channel with its
// terms, the terms edited, a preset turned into terms, a `dermis fit --json` profile loaded.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/physics/GaussianSum.h"
#include "dermis/render/Renderer.h"
#include "viewer/panels/Panels.h"
#include "viewer/session/SceneEditor.h"
#include "viewer/session/ViewerActions.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer::detail {

using json = nlohmann::json;

void drawProfilePanel(ViewerState& state) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 348, 554), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, std::max(160.0f, io.DisplaySize.y - 562)),
                             ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Profile")) {
        ImGui::End();
        return;
    }
    const Scene& scene = state.renderer->scene();
    std::string& material = state.profileMaterial;
    if (!scene.materials.count(material)) material = scene.objects.at(0).material;
    if (ImGui::BeginCombo("material", material.c_str())) {
        for (const auto& [name, m] : scene.materials)
            if (ImGui::Selectable(name.c_str(), name == material)) material = name;
        ImGui::EndCombo();
    }
    const physics::GaussianSum sum = scene.materials.at(material).profile.gaussians();
    if (sum.terms.empty()) {
        ImGui::TextDisabled("profile none: no subsurface blur");
    } else {
        // R(r) per channel (thick) and each term w_i G(v_i, r) (thin, its channel's colour),
        // log scale, r from 0 to 3 sigma of the widest term.
        const double rMax = 3.0 * std::sqrt(sum.terms.back().varianceMm2);
        const ImVec2 p0 = ImGui::GetCursorScreenPos();
        const ImVec2 size(ImGui::GetContentRegionAvail().x, 110);
        ImGui::InvisibleButton("plot", size);
        ImDrawList* dl = ImGui::GetWindowDrawList();
        dl->AddRectFilled(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(25, 25, 30, 255));
        const glm::dvec3 top = sum.evaluate(0.0);
        const double yMax = std::log10(std::max({top.x, top.y, top.z, 1e-12}));
        const double yMin = yMax - 5.0;
        auto toScreen = [&](double r, double value) {
            const double y = (std::log10(std::max(value, 1e-30)) - yMin) / (yMax - yMin);
            return ImVec2(p0.x + float(r / rMax) * size.x,
                          p0.y + size.y - float(std::clamp(y, 0.0, 1.0)) * size.y);
        };
        const ImU32 colours[3] = {IM_COL32(255, 90, 90, 255), IM_COL32(90, 230, 90, 255),
                                  IM_COL32(100, 140, 255, 255)};
        const int n = 96;
        for (int c = 0; c < 3; ++c) {
            for (const auto& t : sum.terms) {
                ImVec2 prev =
                    toScreen(0, t.weightsRgb[c] * physics::GaussianSum::gaussian(t.varianceMm2, 0));
                for (int i = 1; i <= n; ++i) {
                    const double r = rMax * i / n;
                    const ImVec2 p = toScreen(
                        r, t.weightsRgb[c] * physics::GaussianSum::gaussian(t.varianceMm2, r));
                    dl->AddLine(prev, p, (colours[c] & 0x00FFFFFF) | 0x50000000, 1.0f);
                    prev = p;
                }
            }
            ImVec2 prev = toScreen(0, sum.evaluate(0)[c]);
            for (int i = 1; i <= n; ++i) {
                const double r = rMax * i / n;
                const ImVec2 p = toScreen(r, sum.evaluate(r)[c]);
                dl->AddLine(prev, p, colours[c], 2.0f);
                prev = p;
            }
        }
        ImGui::TextWrapped("R(r), mm^-2, log10 %.1f .. %.1f; r 0 .. %.2f mm", yMin, yMax, rMax);
        const glm::dvec3 rd = sum.totalReflectance();
        ImGui::Text("R_d = (%.3f, %.3f, %.3f), %zu terms", rd.x, rd.y, rd.z, sum.terms.size());
    }
    json& profile = state.doc["materials"][material]["profile"];
    if (profile.is_object() && profile.contains("gaussians")) {
        bool changed = false;
        json& terms = profile["gaussians"];
        for (size_t i = 0; i < terms.size(); ++i) {
            ImGui::PushID(int(i));
            double v = terms[i]["variance_mm2"].get<double>();
            ImGui::SetNextItemWidth(80);
            const double lo = 1e-6, hi = 100.0;
            if (ImGui::DragScalar("v mm2", ImGuiDataType_Double, &v,
                                  float(std::max(v * 0.01, 1e-5)), &lo, &hi, "%.4g",
                                  ImGuiSliderFlags_AlwaysClamp)) {
                terms[i]["variance_mm2"] = v;
                changed = true;
            }
            ImGui::SameLine();
            double w[3] = {terms[i]["weights"][0].get<double>(),
                           terms[i]["weights"][1].get<double>(),
                           terms[i]["weights"][2].get<double>()};
            const double wlo = 0.0, whi = 10.0;
            if (ImGui::DragScalarN("w", ImGuiDataType_Double, w, 3, 0.002f, &wlo, &whi, "%.3f",
                                   ImGuiSliderFlags_AlwaysClamp)) {
                terms[i]["weights"] = {w[0], w[1], w[2]};
                changed = true;
            }
            ImGui::PopID();
        }
        if (changed) applyDoc(state, "profile term");
    } else if (profile.is_string() && profile.get<std::string>() != "none") {
        if (ImGui::Button("edit the preset's terms")) {
            profile = profileToJson(sum);
            applyDoc(state, "profile as terms");
        }
    }
    // The path field leaves the button's width on its right.
    const char* kLoad = "load fit --json";
    ImGui::SetNextItemWidth(-(ImGui::CalcTextSize(kLoad).x + 2 * ImGui::GetStyle().FramePadding.x +
                              ImGui::GetStyle().ItemSpacing.x));
    ImGui::InputText("##fit", &state.fitPath);
    ImGui::SameLine();
    if (ImGui::Button(kLoad)) {
        const json before = state.doc;
        try {
            const std::vector<uint8_t> text =
                base::readFileBytes(state.fitPath, base::kMaxDocumentFileBytes);
            json j;
            try {
                j = json::parse(text.begin(), text.end(), nullptr, true, true);
            } catch (const json::exception& e) {
                throw Error("{}: not valid JSON ({})", state.fitPath, e.what());
            }
            if (!j.is_object() || !j.contains("gaussians"))
                throw Error("{}: not a `dermis fit --json` profile (no \"gaussians\")",
                            state.fitPath);
            state.doc["materials"][material]["profile"] = j;
            if (!applyDoc(state, state.fitPath)) state.doc = before;
        } catch (const std::exception& e) {
            reportError(state, e.what());
        }
    }
    ImGui::End();
}

}  // namespace dermis::viewer::detail
