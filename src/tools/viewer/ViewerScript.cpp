#include "dermis/tools/viewer/ViewerScript.h"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/base/MessageText.h"

namespace dermis::tools::viewer {

using json = nlohmann::json;

namespace {
int frameCount(const json& j, const std::string& where) {
    if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<long long>() > 1000000)
        throw Error("{}: frames must be an integer in [0, 1000000]", where);
    return j.get<int>();
}

float degrees(const json& obj, const char* key, const std::string& where) {
    if (!obj.contains(key)) return 0.0f;
    const json& j = obj[key];
    if (!j.is_number() || !(std::abs(j.get<double>()) <= 360.0))
        throw Error("{}: {} must be a number in [-360, 360]", where, key);
    return j.get<float>();
}

// Above any scene's light count (the scene keys allow far fewer lights).
constexpr int64_t kMaxScriptLightIndex = 1024;

std::string pathOf(const json& j, const std::string& where) {
    if (!j.is_string() || j.get<std::string>().empty())
        throw Error("{}: expected a file name", where);
    return j.get<std::string>();
}
}  // namespace

std::vector<ScriptStep> parseScript(const std::string& text, const std::string& fileLabel) {
    json doc;
    try {
        doc = json::parse(text, nullptr, true, true);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
        throw Error("{}: not valid JSON: {}", fileLabel, e.what());
    }
    if (!doc.is_object() || !doc.contains("steps") || !doc["steps"].is_array())
        throw Error("{}: expected an object {{\"steps\": [...]}}", fileLabel);
    static const std::map<std::string, ScriptStep::Kind> kKinds = {
        {"set", ScriptStep::Kind::Set},
        {"orbit", ScriptStep::Kind::Orbit},
        {"move_light", ScriptStep::Kind::MoveLight},
        {"wait", ScriptStep::Kind::Wait},
        {"screenshot", ScriptStep::Kind::Screenshot},
        {"window_screenshot", ScriptStep::Kind::WindowScreenshot},
        {"save_scene", ScriptStep::Kind::SaveScene},
        {"stats", ScriptStep::Kind::Stats},
        {"open", ScriptStep::Kind::Open},
        {"gui", ScriptStep::Kind::Gui},
        {"vsync", ScriptStep::Kind::Vsync},
        {"quit", ScriptStep::Kind::Quit}};
    std::vector<ScriptStep> steps;
    for (size_t i = 0; i < doc["steps"].size(); ++i) {
        const json& s = doc["steps"][i];
        const std::string where = fmt::format("{}: steps[{}]", fileLabel, i);
        if (!s.is_object() || s.size() != 1)
            throw Error(
                "{}: expected an object with one key (one of: set, orbit, move_light, "
                "wait, screenshot, window_screenshot, save_scene, stats, open, gui, vsync, quit)",
                where);
        const std::string key = s.begin().key();
        const json& v = s.begin().value();
        const auto kind = kKinds.find(key);
        if (kind == kKinds.end()) throw Error("{}: unknown step '{}'", where, key);
        ScriptStep step;
        step.kind = kind->second;
        step.label = fmt::format("steps[{}] ({})", i, key);
        switch (step.kind) {
            case ScriptStep::Kind::Set:
                if (v.is_string()) {
                    step.assignments.push_back(v.get<std::string>());
                } else if (v.is_array()) {
                    for (const auto& a : v) {
                        if (!a.is_string())
                            throw Error("{}: set takes key.path=value strings", where);
                        step.assignments.push_back(a.get<std::string>());
                    }
                } else {
                    throw Error("{}: set takes a key.path=value string or an array of them", where);
                }
                break;
            case ScriptStep::Kind::Orbit:
            case ScriptStep::Kind::MoveLight:
                if (!v.is_object()) throw Error("{}: expected an object", where);
                step.frames = v.contains("frames") ? frameCount(v["frames"], where) : 1;
                step.yawDeg = degrees(v, "yaw_deg", where);
                step.pitchDeg = degrees(v, "pitch_deg", where);
                if (v.contains("light")) {
                    // Read as a 64-bit value: 4294967296 must not wrap to light 0. The
                    // scene's light count is checked when the step runs.
                    const json& l = v["light"];
                    if (!l.is_number_integer() || l.get<int64_t>() < 0 ||
                        l.get<int64_t>() >= kMaxScriptLightIndex)
                        throw Error("{}: light must be a light's index (an integer in [0, {}))",
                                    where, kMaxScriptLightIndex);
                    step.light = static_cast<int>(l.get<int64_t>());
                }
                break;
            case ScriptStep::Kind::Wait:
                step.frames = frameCount(v, where);
                break;
            case ScriptStep::Kind::Screenshot:
            case ScriptStep::Kind::WindowScreenshot: {
                step.path = pathOf(v, where);
                // Screenshots are PNG (as `dermis render`'s 8-bit output): a .jpg name would
                // hold PNG bytes.
                if (base::lowerExtension(step.path) != ".png")
                    throw Error("{}: {}: screenshots are written as PNG; name the file .png", where,
                                base::quotedInput(step.path));
                break;
            }
            case ScriptStep::Kind::SaveScene:
            case ScriptStep::Kind::Stats:
            case ScriptStep::Kind::Open:
                step.path = pathOf(v, where);
                break;
            case ScriptStep::Kind::Gui:
            case ScriptStep::Kind::Vsync:
            case ScriptStep::Kind::Quit:
                if (!v.is_boolean()) throw Error("{}: expected true or false", where);
                step.flag = v.get<bool>();
                break;
        }
        steps.push_back(std::move(step));
    }
    return steps;
}

std::vector<ScriptStep> loadScript(const std::filesystem::path& file) {
    // The one checked reader: a folder, /dev/zero or a FIFO is refused before any read,
    // and a script is a document (at most 256 MiB), not read without end.
    const std::vector<uint8_t> bytes = base::readFileBytes(file, base::kMaxDocumentFileBytes);
    return parseScript(std::string(bytes.begin(), bytes.end()), file.string());
}

}  // namespace dermis::tools::viewer
