#include "viewer/session/SceneEditor.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <regex>

namespace dermis::viewer {

using json = nlohmann::json;

json profileToJson(const physics::GaussianSum& sum) {
    json terms = json::array();
    for (const auto& t : sum.terms)
        terms.push_back(
            {{"variance_mm2", t.varianceMm2},
             {"weights", json::array({t.weightsRgb.x, t.weightsRgb.y, t.weightsRgb.z})}});
    return json{{"gaussians", terms}};
}

std::string keyPattern(const std::string& path) {
    static const std::regex kIndex(R"(\[[0-9]+\])");
    std::string p = std::regex_replace(path, kIndex, "[]");
    // Material names are the user's: the table writes them NAME.
    if (p.starts_with("materials.")) {
        const size_t end = p.find('.', 10);
        p = "materials.NAME" + (end == std::string::npos ? "" : p.substr(end));
    }
    return p;
}

namespace {

std::string parentOf(const std::string& pattern) {
    const size_t dot = pattern.rfind('.');
    return dot == std::string::npos ? std::string() : pattern.substr(0, dot);
}

std::string lastSegment(const std::string& pattern) {
    const size_t dot = pattern.rfind('.');
    return dot == std::string::npos ? pattern : pattern.substr(dot + 1);
}

// Bounds from the table's range text: "[0, 1]", "(0, 180)", ">= 0", "> 0"; open ends are
// kept as closed bounds here and the parser refuses the end itself with its message.
struct Bounds {
    double lo = -DBL_MAX, hi = DBL_MAX;
    bool bounded() const { return lo > -DBL_MAX && hi < DBL_MAX; }
};

Bounds parseBounds(const std::string& range) {
    Bounds b;
    const char* s = range.c_str();
    if (range.starts_with("[") || range.starts_with("(")) {
        char* end = nullptr;
        b.lo = std::strtod(s + 1, &end);
        if (end && *end == ',') b.hi = std::strtod(end + 1, nullptr);
    } else if (range.starts_with(">=")) {
        b.lo = std::strtod(s + 2, nullptr);
    } else if (range.starts_with(">")) {
        b.lo = std::strtod(s + 1, nullptr);
    } else if (range == "each in [0, 1]") {
        b = {0.0, 1.0};
    } else if (range.starts_with("each >=") || range.starts_with("each >")) {
        b.lo = 0.0;
    }
    return b;
}

// "one of: a, b, c" (up to a ';'), without the entries that are patterns ("blur:K (…)").
std::vector<std::string> choices(const std::string& range) {
    std::vector<std::string> out;
    if (!range.starts_with("one of: ")) return out;
    std::string list = range.substr(8);
    list = list.substr(0, list.find(';'));
    size_t start = 0;
    while (start < list.size()) {
        size_t comma = list.find(", ", start);
        if (comma == std::string::npos) comma = list.size();
        const std::string item = list.substr(start, comma - start);
        if (item.find(' ') == std::string::npos && item.find(':') == std::string::npos)
            out.push_back(item);
        start = comma + 2;
    }
    return out;
}

void tooltip(const SceneKeyDoc& key, const json* value = nullptr) {
    if (!ImGui::IsItemHovered()) return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
    ImGui::TextUnformatted(key.path.c_str());
    // A file path is longer than its field: the whole value.
    if (value && value->is_string() && !value->get<std::string>().empty())
        ImGui::TextUnformatted(value->get<std::string>().c_str());
    ImGui::Separator();
    ImGui::TextUnformatted(key.meaning.c_str());
    ImGui::Text("type: %s   unit: %s", key.type.c_str(), key.unit.c_str());
    ImGui::Text("range: %s", key.range.c_str());
    ImGui::Text("default: %s   source: %s", key.defaultValue.c_str(), key.source.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

bool isColour(const SceneKeyDoc& key) {
    return key.type.find("[r, g, b]") != std::string::npos;
}

}  // namespace

SceneEditor::SceneEditor() {
    for (const SceneKeyDoc& k : sceneKeys()) {
        mByPattern[k.path] = &k;
        mChildren[parentOf(k.path)].push_back(&k);
    }
}

const SceneKeyDoc* SceneEditor::find(const std::string& pattern) const {
    const auto it = mByPattern.find(pattern);
    return it == mByPattern.end() ? nullptr : it->second;
}

bool SceneEditor::draw(json& doc) {
    // The widgets leave room on their right for the longest key name the table has
    // ("shadow_pcf_radius_texels"), so no label is cut at the panel's edge; tree nodes
    // indent from the left, so the labels stay in one column. Measured once: the table
    // and the font do not change.
    if (mLabelColumnPx <= 0.0f)
        for (const auto& [pattern, key] : mByPattern)
            mLabelColumnPx =
                std::max(mLabelColumnPx, ImGui::CalcTextSize(lastSegment(pattern).c_str()).x);
    ImGui::PushItemWidth(-(mLabelColumnPx + ImGui::GetStyle().ItemInnerSpacing.x));
    const bool changed = drawObject(doc, "", "");
    ImGui::PopItemWidth();
    return changed;
}

bool SceneEditor::drawObject(json& obj, const std::string& pattern, const std::string& path) {
    bool changed = false;
    const auto it = mChildren.find(pattern);
    if (it == mChildren.end() || !obj.is_object()) return false;
    for (const SceneKeyDoc* key : it->second) {
        const std::string name = lastSegment(key->path);
        // Keys the document does not hold are aliases the writer never writes
        // (specular.ior is written as f0) or belong to the other form of a key (a profile
        // preset has no gaussians).
        if (!obj.contains(name)) continue;
        const std::string childPath = path.empty() ? name : path + "." + name;
        ImGui::PushID(name.c_str());
        changed |= drawValue(obj[name], *key, name, childPath);
        ImGui::PopID();
    }
    return changed;
}

bool SceneEditor::drawValue(json& v, const SceneKeyDoc& key, const std::string& name,
                            const std::string& path) {
    bool changed = false;
    const std::string pattern = keyPattern(path);
    if (v.is_object()) {
        // The materials open at start: the keys a user tunes first.
        const bool open =
            ImGui::TreeNodeEx(name.c_str(), pattern == "materials" ? ImGuiTreeNodeFlags_DefaultOpen
                                                                   : ImGuiTreeNodeFlags_None);
        tooltip(key);
        if (!open) return false;
        if (pattern == "materials") {
            for (auto m = v.begin(); m != v.end(); ++m) {
                ImGui::PushID(m.key().c_str());
                if (ImGui::TreeNodeEx(m.key().c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
                    changed |= drawObject(m.value(), "materials.NAME", path + "." + m.key());
                    ImGui::TreePop();
                }
                ImGui::PopID();
            }
        } else {
            if (pattern.ends_with(".profile") && ImGui::SmallButton("use a preset")) {
                v = "gpu-gems-3";
                changed = true;
            } else {
                changed |= drawObject(v, pattern, path);
            }
        }
        ImGui::TreePop();
        return changed;
    }
    if (v.is_array() && key.type.starts_with("array of objects")) {
        const std::string title = name + " (" + std::to_string(v.size()) + ")";
        const bool open = ImGui::TreeNode(name.c_str(), "%s", title.c_str());
        tooltip(key);
        if (!open) return false;
        int remove = -1;
        for (size_t i = 0; i < v.size(); ++i) {
            ImGui::PushID(int(i));
            const std::string item = "[" + std::to_string(i) + "]";
            const bool itemOpen = ImGui::TreeNode(item.c_str());
            ImGui::SameLine();
            if (ImGui::SmallButton("remove")) remove = int(i);
            if (itemOpen) {
                changed |= drawObject(v[i], pattern + "[]", path + item);
                ImGui::TreePop();
            }
            ImGui::PopID();
        }
        if (remove >= 0) {
            v.erase(size_t(remove));
            changed = true;
        }
        // A new element copies the last (its required keys included); the parser says
        // when the count is over the key's range.
        if (ImGui::SmallButton("add")) {
            json element = v.empty() ? json::object() : v.back();
            if (v.empty() && pattern == "objects") element = {{"mesh", "builtin:plane"}};
            v.push_back(element);
            changed = true;
        }
        ImGui::TreePop();
        return changed;
    }
    const Bounds b = parseBounds(key.range);
    if (v.is_array() && v.size() == 3 && v[0].is_number()) {
        if (isColour(key) && b.lo >= 0.0) {
            float c[3] = {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
            const ImGuiColorEditFlags flags =
                ImGuiColorEditFlags_Float |
                (b.hi <= 1.0 ? ImGuiColorEditFlags_None : ImGuiColorEditFlags_HDR);
            if (ImGui::ColorEdit3(name.c_str(), c, flags)) {
                for (int i = 0; i < 3; ++i)
                    v[i] = std::strtod(std::to_string(c[i]).c_str(), nullptr);
                changed = true;
            }
        } else {
            double d[3] = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
            const float speed = float(std::max(
                0.001, 0.005 * std::max({std::abs(d[0]), std::abs(d[1]), std::abs(d[2]), 1.0})));
            if (ImGui::DragScalarN(name.c_str(), ImGuiDataType_Double, d, 3, speed, &b.lo, &b.hi,
                                   "%.4g")) {
                for (int i = 0; i < 3; ++i) v[i] = d[i];
                changed = true;
            }
        }
        tooltip(key);
        return changed;
    }
    if (v.is_boolean()) {
        bool x = v.get<bool>();
        if (ImGui::Checkbox(name.c_str(), &x)) {
            v = x;
            changed = true;
        }
    } else if (const std::vector<std::string> allowed = v.is_number() && key.type == "integer"
                                                            ? choices(key.range)
                                                            : std::vector<std::string>{};
               !allowed.empty()) {
        // Integers with a list of allowed values (render.msaa: 1, 2, 4, 8, 16): a list, so
        // the panel never offers a value the parser refuses.
        const std::string s = std::to_string(v.get<int>());
        if (ImGui::BeginCombo(name.c_str(), s.c_str())) {
            for (const auto& o : allowed) {
                if (ImGui::Selectable(o.c_str(), o == s) && o != s) {
                    v = std::stoi(o);
                    changed = true;
                }
            }
            ImGui::EndCombo();
        }
    } else if (v.is_number() && key.type == "integer") {
        const auto dragged = mDraggedInt.find(path);
        int x = dragged != mDraggedInt.end() ? dragged->second : v.get<int>();
        const int lo = b.lo > -DBL_MAX ? int(b.lo) : INT32_MIN / 2;
        const int hi = b.hi < DBL_MAX ? int(b.hi) : INT32_MAX / 2;
        ImGui::DragInt(name.c_str(), &x, std::max(1.0f, float(hi - lo) / 2000.0f), lo, hi, "%d",
                       ImGuiSliderFlags_AlwaysClamp);
        // Sizes reallocate targets: shown while dragging, applied when the drag or the
        // typing ends.
        if (ImGui::IsItemActive()) mDraggedInt[path] = x;
        if (ImGui::IsItemDeactivated()) {
            mDraggedInt.erase(path);
            if (x != v.get<int>()) {
                v = x;
                changed = true;
            }
        }
    } else if (v.is_number()) {
        double x = v.get<double>();
        const float speed = b.bounded() ? float((b.hi - b.lo) / 1000.0)
                                        : float(std::max(0.001, std::abs(x) * 0.01));
        if (ImGui::DragScalar(name.c_str(), ImGuiDataType_Double, &x, speed, &b.lo, &b.hi, "%.5g",
                              ImGuiSliderFlags_AlwaysClamp)) {
            v = x;
            changed = true;
        }
    } else if (v.is_string()) {
        std::string s = v.get<std::string>();
        const std::vector<std::string> options = choices(key.range);
        if (!options.empty()) {
            if (ImGui::BeginCombo(name.c_str(), s.c_str())) {
                for (const auto& o : options) {
                    if (ImGui::Selectable(o.c_str(), o == s) && o != s) {
                        v = o;
                        changed = true;
                    }
                }
                ImGui::EndCombo();
            }
            // Values the list cannot hold ("blur:3") are typed, in a field under the list
            // (beside it, it would pass the panel's edge).
            if (key.range.find("blur:K") != std::string::npos) {
                tooltip(key);
                std::string typed = v.get<std::string>();
                if (ImGui::InputText("typed: blur:K", &typed,
                                     ImGuiInputTextFlags_EnterReturnsTrue)) {
                    v = typed;
                    changed = true;
                }
            }
            if (pattern.ends_with(".profile") && s != "none") {
                tooltip(key);
                if (ImGui::SmallButton("the preset as terms")) {
                    // The preset's table as editable Gaussians (technique §2.7).
                    v = profileToJson(s == "gdc-2007" ? physics::gdc2007SkinProfile()
                                                      : physics::gpuGems3SkinProfile());
                    changed = true;
                }
            }
        } else {
            if (ImGui::InputText(name.c_str(), &s, ImGuiInputTextFlags_EnterReturnsTrue)) {
                v = s;
                changed = true;
            }
        }
    } else {
        ImGui::Text("%s: %s", name.c_str(), v.dump().c_str());
    }
    tooltip(key, &v);
    return changed;
}

}  // namespace dermis::viewer
