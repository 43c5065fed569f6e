// The key-table machinery's non-template parts: key paths and value names for messages,
// ParseContext::fail, the ranges and the value readers and writers the fields use.
#include "schema/Schema.h"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>

#include "assets/AssetSearch.h"
#include "dermis/base/Error.h"
#include "dermis/base/MessageText.h"

namespace dermis::scene_detail {

// ---------------------------------------------------------------------------------------
// Messages

std::string joinKey(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

std::string indexKey(const std::string& path, size_t index) {
    return fmt::format("{}[{}]", path, index);
}

std::string describeJson(const json& j) {
    switch (j.type()) {
        case json::value_t::null:
            return "null";
        case json::value_t::boolean:
            return "boolean";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned:
        case json::value_t::number_float:
            return "number";
        case json::value_t::string:
            return "string";
        case json::value_t::object:
            return "object";
        case json::value_t::array:
            if (j.empty()) return "an empty array";
            return fmt::format("an array of {} element{}", j.size(), j.size() == 1 ? "" : "s");
        default:
            return "binary data";
    }
}

std::string oneLine(const std::string& text, size_t maxChars) {
    return base::oneLineText(text, maxChars);
}

std::string quoted(const std::string& text) {
    return "'" + oneLine(text, 80) + "'";
}

static bool isUnder(const std::string& path, const std::string& prefix) {
    return path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
           (path[prefix.size()] == '.' || path[prefix.size()] == '[');
}

void ParseContext::fail(const std::string& keyPath, const std::string& message) const {
    std::string msg = keyPath.empty() ? fmt::format("{}: {}", fileLabel, message)
                                      : fmt::format("{}: {}: {}", fileLabel, keyPath, message);
    // The latest override that touched this key explains a message about a key the file
    // does not contain.
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
        const std::string& p = it->first;
        if (!keyPath.empty() && (keyPath == p || isUnder(keyPath, p) || isUnder(p, keyPath))) {
            msg += fmt::format(" (from --set {})", it->second);
            break;
        }
    }
    throw Error(oneLine(msg, 2000));
}

std::string num(double v) {
    return fmt::format("{}", v);
}

json jsonNumber(float v) {
    return std::strtod(fmt::format("{}", v).c_str(), nullptr);
}
json jsonNumber(double v) {
    return v;
}

std::string displayJson(const json& j) {
    switch (j.type()) {
        case json::value_t::number_float:
            return num(j.get<double>());
        case json::value_t::array: {
            std::string s = "[";
            for (size_t i = 0; i < j.size(); ++i) s += (i ? ", " : "") + displayJson(j[i]);
            return s + "]";
        }
        case json::value_t::object: {
            std::string s = "{";
            bool first = true;
            for (auto it = j.begin(); it != j.end(); ++it, first = false)
                s += (first ? "" : ", ") + json(it.key()).dump() + ": " + displayJson(it.value());
            return s + "}";
        }
        default:
            return j.dump();
    }
}

// ---------------------------------------------------------------------------------------
// Value readers: each checks type, finiteness, float range and the documented range.

Range anyValue() {
    return {};
}
Range closed(double lo, double hi) {
    return {lo, hi, false, false};
}
Range open(double lo, double hi) {
    return {lo, hi, true, true};
}
Range openClosed(double lo, double hi) {
    return {lo, hi, true, false};
}
Range closedOpen(double lo, double hi) {
    return {lo, hi, false, true};
}
Range atLeast(double lo) {
    return {lo, kInf, false, false};
}
Range above(double lo) {
    return {lo, kInf, true, false};
}

double readNumber(const ParseContext& ctx, const json& j, const std::string& path, const Range& r) {
    if (!j.is_number()) ctx.fail(path, fmt::format("expected a number, got {}", describeJson(j)));
    const double v = j.get<double>();
    if (!std::isfinite(v)) ctx.fail(path, fmt::format("must be a finite number, got {}", num(v)));
    // Everything the renderer reads is a 32-bit float on the GPU.
    if (std::abs(v) > FLT_MAX)
        ctx.fail(path, fmt::format("{} does not fit a 32-bit float", num(v)));
    if (!r.contains(v)) ctx.fail(path, r.violation(v));
    return v;
}

int readInt(const ParseContext& ctx, const json& j, const std::string& path, const Range& r) {
    if (!j.is_number()) ctx.fail(path, fmt::format("expected an integer, got {}", describeJson(j)));
    const double v = j.get<double>();
    if (!std::isfinite(v) || v != std::floor(v))
        ctx.fail(path, fmt::format("expected an integer, got {}", num(v)));
    if (!r.contains(v)) ctx.fail(path, r.violation(v));
    return static_cast<int>(v);  // every integer key has a range inside int
}

bool readBool(const ParseContext& ctx, const json& j, const std::string& path) {
    if (!j.is_boolean())
        ctx.fail(path, fmt::format("expected true or false, got {}", describeJson(j)));
    return j.get<bool>();
}

std::string readString(const ParseContext& ctx, const json& j, const std::string& path) {
    if (!j.is_string()) ctx.fail(path, fmt::format("expected a string, got {}", describeJson(j)));
    return j.get<std::string>();
}

std::string vecRange(VecKind k) {
    switch (k) {
        case VecKind::Point:
            return "finite";
        case VecKind::Color:
            return "each >= 0";
        case VecKind::UnitColor:
            return "each in [0, 1]";
        case VecKind::Positive:
            return "each > 0";
        case VecKind::NonZero:
            return "non-zero";
        case VecKind::Direction:
            return "non-zero; normalised on load";
    }
    return {};
}

glm::dvec3 readVec3(const ParseContext& ctx, const json& j, const std::string& path, VecKind kind) {
    if (!j.is_array() || j.size() != 3)
        ctx.fail(path, fmt::format("expected an array of 3 numbers, got {}", describeJson(j)));
    const Range component = kind == VecKind::Color       ? atLeast(0)
                            : kind == VecKind::UnitColor ? closed(0, 1)
                            : kind == VecKind::Positive  ? above(0)
                                                         : anyValue();
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) v[i] = readNumber(ctx, j[i], indexKey(path, i), component);
    if (kind == VecKind::NonZero || kind == VecKind::Direction) {
        const double len = glm::length(v);
        if (!(len > 0.0)) ctx.fail(path, "must be non-zero, got [0, 0, 0]");
        if (kind == VecKind::Direction) v /= len;
    }
    return v;
}

json vecJson(const glm::vec3& v) {
    return json::array({jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)});
}
json vecJson(const glm::dvec3& v) {
    return json::array({v.x, v.y, v.z});
}

std::string unknownValue(const std::string& value, const std::vector<std::string>& names,
                         const std::string& expected) {
    const std::string guess = closestMatch(value, names);
    return fmt::format("unknown value {}{}; expected {}", quoted(value),
                       guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess), expected);
}

std::string readAsset(const ParseContext& ctx, const json& j, const std::string& path,
                      const AssetRule& rule) {
    if (!j.is_string())
        ctx.fail(path, fmt::format("expected a file name, got {}", describeJson(j)));
    const auto name = j.get<std::string>();
    if (name.empty()) {
        if (rule.allowEmpty) return {};
        ctx.fail(path, "expected a file name, got an empty string");
    }
    if (name.starts_with("builtin:")) {
        if (!rule.allowBuiltin)
            ctx.fail(path,
                     fmt::format("{}: built-in meshes are for objects[].mesh only", quoted(name)));
        if (name.size() == 8) ctx.fail(path, "'builtin:' needs a mesh name, e.g. 'builtin:plane'");
        return name;  // the renderer generates these (procedural meshes)
    }
    if (!rule.extensions.empty()) {
        std::string ext = std::filesystem::path(name).extension().string();
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (std::find(rule.extensions.begin(), rule.extensions.end(), ext) ==
            rule.extensions.end()) {
            std::string allowed;
            for (size_t i = 0; i < rule.extensions.size(); ++i)
                allowed += (i == 0                            ? ""
                            : i + 1 == rule.extensions.size() ? " or "
                                                              : ", ") +
                           rule.extensions[i];
            ctx.fail(path, fmt::format("expected a {} file, got {}", allowed, quoted(name)));
        }
    }
    return name;
}

std::string resolveAssetName(const ParseContext& ctx, const std::string& path,
                             const std::string& name) {
    if (name.empty() || name.starts_with("builtin:")) return name;
    std::vector<std::filesystem::path> looked;
    const auto found = findAsset(name, ctx.sceneDir, looked);
    if (!found) ctx.fail(path, assetNotFoundMessage(name, looked));
    return found->string();
}

std::string writeAsset(const std::string& stored, const WriteOptions& opts) {
    if (stored.empty() || stored.starts_with("builtin:") || opts.relativeTo.empty()) return stored;
    // The first of these names that finds the same file again from `relativeTo`: under that
    // folder, then under a DERMIS_ASSET_PATH folder (as the shipped scenes name their
    // assets), then relative with "..". Each is kept only if the search finds `stored` with it.
    const std::filesystem::path file(stored);
    std::vector<std::string> candidates;
    auto under = [&](const std::filesystem::path& dir) {
        const auto rel = file.lexically_relative(dir);
        if (!rel.empty() && *rel.begin() != "..") candidates.push_back(rel.generic_string());
    };
    under(opts.relativeTo);
    for (const auto& dir : assetSearchPath()) under(dir);
    // Outside all of them: the "..". path (under the folder it was the first candidate).
    if (const auto rel = file.lexically_relative(opts.relativeTo);
        !rel.empty() && *rel.begin() == "..")
        candidates.push_back(rel.generic_string());
    std::vector<std::filesystem::path> looked;
    for (const auto& name : candidates)
        if (findAsset(name, opts.relativeTo, looked) == file) return name;
    return stored;
}

}  // namespace dermis::scene_detail
