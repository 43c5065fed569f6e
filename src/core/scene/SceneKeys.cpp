// The scene file's keys as one table (parsing, validation and docs cannot drift apart). Each key is
// a Field: its name, its documentation (type, unit, range, source, meaning) and how it is read,
// validated and written. Parsing, the unknown-key check with its suggestions, sceneToJson(),
// describeSceneKeys() and the table in docs/scene-format.md all come from here; a test
// keeps the document equal to describeSceneKeys(KeyListFormat::Markdown).
#include "core/scene/SceneKeys.h"

#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <functional>
#include <glm/geometric.hpp>
#include <limits>
#include <map>

#include "core/io/MessageText.h"
#include "core/physics/Error.h"
#include "core/scene/Rig.h"
#include "core/scene/SceneLoader.h"
#include "core/scene/Suggest.h"
#include "core/scene/View.h"

namespace dermis::scene_detail {

using json = nlohmann::json;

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

// Escapes what would break the one-line rule; clips what would drown the message
// (io::oneLineText, shared with the mesh and image loaders).
static std::string oneLine(const std::string& text, size_t maxChars) {
    return io::oneLineText(text, maxChars);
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

static std::string num(double v) {
    return fmt::format("{}", v);
}

// A float as the shortest decimal that reads back as the same float, so 0.02778f is
// written as 0.02778 and not 0.027780000120401382.
static json jsonNumber(float v) {
    return std::strtod(fmt::format("{}", v).c_str(), nullptr);
}
static json jsonNumber(double v) {
    return v;
}

// JSON as the key table shows defaults: [0, 0, 10], "final", 0.5.
static std::string displayJson(const json& j) {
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

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
    double lo = -kInf, hi = kInf;
    bool loOpen = false, hiOpen = false;

    bool contains(double v) const {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    std::string str() const {
        const bool hasLo = lo > -kInf, hasHi = hi < kInf;
        if (!hasLo && !hasHi) return "finite";
        if (!hasHi) return fmt::format("{} {}", loOpen ? ">" : ">=", num(lo));
        if (!hasLo) return fmt::format("{} {}", hiOpen ? "<" : "<=", num(hi));
        return fmt::format("{}{}, {}{}", loOpen ? "(" : "[", num(lo), num(hi), hiOpen ? ")" : "]");
    }
    std::string violation(double v) const {
        const bool bounded = lo > -kInf && hi < kInf;
        return fmt::format("must be {}{}, got {}", bounded ? "in " : "", str(), num(v));
    }
};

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

const Range kTextureSize = closed(1, kMaxTextureSizeTexels);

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

// What a vector must satisfy; each kind has its documented range text.
enum class VecKind {
    Point,      // any finite
    Color,      // each >= 0 (linear RGB, HDR allowed)
    UnitColor,  // each in [0, 1]
    Positive,   // each > 0 (scale)
    NonZero,    // not all zero (camera.up)
    Direction,  // not all zero, normalised on load
};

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

template <class E>
using EnumTable = std::vector<std::pair<std::string, E>>;

template <class E>
std::string enumNames(const EnumTable<E>& table) {
    std::string s;
    for (const auto& [name, value] : table) s += (s.empty() ? "" : ", ") + name;
    return s;
}

std::string unknownValue(const std::string& value, const std::vector<std::string>& names,
                         const std::string& expected) {
    const std::string guess = closestMatch(value, names);
    return fmt::format("unknown value {}{}; expected {}", quoted(value),
                       guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess), expected);
}

template <class E>
E readEnum(const ParseContext& ctx, const json& j, const std::string& path,
           const EnumTable<E>& table) {
    if (!j.is_string())
        ctx.fail(path, fmt::format("expected a string (one of: {}), got {}", enumNames(table),
                                   describeJson(j)));
    const auto s = j.get<std::string>();
    std::vector<std::string> names;
    for (const auto& [name, value] : table) {
        if (name == s) return value;
        names.push_back(name);
    }
    ctx.fail(path, unknownValue(s, names, "one of: " + enumNames(table)));
}

template <class E>
std::string enumName(const EnumTable<E>& table, E value) {
    for (const auto& [name, v] : table)
        if (v == value) return name;
    DERMIS_ASSERT(false && "enum value missing from its table");
    return {};
}

struct AssetRule {
    bool allowEmpty = true;           // "" means "no file" (optional maps, no environment)
    bool allowBuiltin = false;        // "builtin:NAME" (procedural meshes)
    const char* extension = nullptr;  // required extension, lower case, e.g. ".hdr"
};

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
    if (rule.extension) {
        std::string ext = std::filesystem::path(name).extension().string();
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (ext != rule.extension)
            ctx.fail(path, fmt::format("expected a {} file, got {}", rule.extension, quoted(name)));
    }
    std::vector<std::filesystem::path> looked;
    const auto found = findAsset(name, ctx.sceneDir, looked);
    if (!found) ctx.fail(path, assetNotFoundMessage(name, looked));
    return found->string();
}

// ---------------------------------------------------------------------------------------
// The table machinery

struct WriteOptions {
    std::filesystem::path relativeTo;  // asset paths are written relative to this folder
};

std::string writeAsset(const std::string& stored, const WriteOptions& opts) {
    if (stored.empty() || stored.starts_with("builtin:") || opts.relativeTo.empty()) return stored;
    const auto rel = std::filesystem::path(stored).lexically_relative(opts.relativeTo);
    return rel.empty() ? stored : rel.generic_string();
}

template <class T>
struct Field {
    std::string key, type, unit, range, source, meaning;
    bool required = false;
    std::string defaultText;  // prose shown instead of the written default, e.g. "[] (none)"
    std::function<void(const ParseContext&, const json&, const std::string&, T&)> read;
    // nullopt: an alias that is not written back (specular.ior is written as f0)
    std::function<std::optional<json>(const T&, const WriteOptions&)> write;
    // For keys that hold objects: documents their keys under this one's path.
    std::function<void(const T& defaults, const std::string& path, std::vector<SceneKeyDoc>&)>
        describeChildren;
};

template <class T>
struct Schema {
    std::vector<Field<T>> fields;
    // Checks across keys once all are read (eye vs. target, f0 vs. ior, ...).
    std::function<void(const ParseContext&, const json&, const std::string&, T&)> check;

    const Field<T>* find(const std::string& key) const {
        for (const auto& f : fields)
            if (f.key == key) return &f;
        return nullptr;
    }
    std::vector<std::string> keyNames() const {
        std::vector<std::string> names;
        for (const auto& f : fields) names.push_back(f.key);
        return names;
    }
};

template <class T>
Field<T> field(std::string key, std::string type, std::string unit, std::string range,
               std::string source, std::string meaning) {
    Field<T> f;
    f.key = std::move(key);
    f.type = std::move(type);
    f.unit = std::move(unit);
    f.range = std::move(range);
    f.source = std::move(source);
    f.meaning = std::move(meaning);
    return f;
}

template <class T>
void readObject(const ParseContext& ctx, const json& j, const std::string& path,
                const Schema<T>& schema, T& out) {
    if (!j.is_object())
        ctx.fail(path, fmt::format("expected {}, got {}",
                                   path.empty() ? "a JSON object at the top level" : "an object",
                                   describeJson(j)));
    // Every key must mean something: a misspelt key silently ignored is the worst bug a
    // scene file can have.
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (schema.find(it.key())) continue;
        const std::string guess = closestMatch(it.key(), schema.keyNames());
        std::string names;
        for (const auto& n : schema.keyNames()) names += (names.empty() ? "" : ", ") + n;
        ctx.fail(joinKey(path, oneLine(it.key(), 64)),
                 guess.empty() ? fmt::format("unknown key (keys here: {})", names)
                               : fmt::format("unknown key (did you mean '{}'?)", guess));
    }
    for (const auto& f : schema.fields) {
        const auto it = j.find(f.key);
        if (it != j.end())
            f.read(ctx, *it, joinKey(path, f.key), out);
        else if (f.required)
            ctx.fail(joinKey(path, f.key), "required key is missing");
    }
    if (schema.check) schema.check(ctx, j, path, out);
}

template <class T>
json writeObject(const Schema<T>& schema, const T& value, const WriteOptions& opts) {
    json out = json::object();
    for (const auto& f : schema.fields) {
        if (!f.write) continue;
        if (auto v = f.write(value, opts)) out[f.key] = std::move(*v);
    }
    return out;
}

template <class T>
void describeSchema(const Schema<T>& schema, const T& defaults, const std::string& prefix,
                    std::vector<SceneKeyDoc>& out) {
    for (const auto& f : schema.fields) {
        SceneKeyDoc d{
            joinKey(prefix, f.key), f.type, f.unit, f.range, {}, false, f.source, f.meaning};
        if (f.required) {
            d.defaultValue = "required";
        } else if (!f.defaultText.empty()) {
            d.defaultValue = f.defaultText;
        } else if (f.write) {
            if (auto v = f.write(defaults, {})) {
                d.defaultValue = displayJson(*v);
                d.defaultIsValue = true;
            }
        }
        out.push_back(std::move(d));
        if (f.describeChildren) f.describeChildren(defaults, joinKey(prefix, f.key), out);
    }
}

// --- field factories ---------------------------------------------------------------------

template <class T, class M>
Field<T> number(std::string key, M T::*member, Range r, std::string unit, std::string source,
                std::string meaning) {
    auto f = field<T>(std::move(key), "number", std::move(unit), r.str(), std::move(source),
                      std::move(meaning));
    f.read = [member, r](const ParseContext& c, const json& j, const std::string& p, T& o) {
        o.*member = static_cast<M>(readNumber(c, j, p, r));
    };
    f.write = [member](const T& o, const WriteOptions&) -> std::optional<json> {
        return jsonNumber(o.*member);
    };
    return f;
}

template <class T>
Field<T> integer(std::string key, int T::*member, Range r, std::string unit, std::string source,
                 std::string meaning) {
    auto f = field<T>(std::move(key), "integer", std::move(unit), r.str(), std::move(source),
                      std::move(meaning));
    f.read = [member, r](const ParseContext& c, const json& j, const std::string& p, T& o) {
        o.*member = readInt(c, j, p, r);
    };
    f.write = [member](const T& o, const WriteOptions&) -> std::optional<json> {
        return o.*member;
    };
    return f;
}

template <class T>
Field<T> boolean(std::string key, bool T::*member, std::string source, std::string meaning) {
    auto f = field<T>(std::move(key), "boolean", "—", "true, false", std::move(source),
                      std::move(meaning));
    f.read = [member](const ParseContext& c, const json& j, const std::string& p, T& o) {
        o.*member = readBool(c, j, p);
    };
    f.write = [member](const T& o, const WriteOptions&) -> std::optional<json> {
        return o.*member;
    };
    return f;
}

template <class T, class V>
Field<T> vec3(std::string key, V T::*member, VecKind kind, std::string unit, std::string source,
              std::string meaning) {
    const bool colour = kind == VecKind::Color || kind == VecKind::UnitColor;
    auto f = field<T>(std::move(key), colour ? "[r, g, b]" : "[x, y, z]", std::move(unit),
                      vecRange(kind), std::move(source), std::move(meaning));
    f.read = [member, kind](const ParseContext& c, const json& j, const std::string& p, T& o) {
        o.*member = V(readVec3(c, j, p, kind));
    };
    f.write = [member](const T& o, const WriteOptions&) -> std::optional<json> {
        return vecJson(o.*member);
    };
    return f;
}

template <class T, class E>
Field<T> enumeration(std::string key, E T::*member, EnumTable<E> table, std::string source,
                     std::string meaning) {
    auto f = field<T>(std::move(key), "string", "—", "one of: " + enumNames(table),
                      std::move(source), std::move(meaning));
    f.read = [member, table](const ParseContext& c, const json& j, const std::string& p, T& o) {
        o.*member = readEnum(c, j, p, table);
    };
    f.write = [member, table](const T& o, const WriteOptions&) -> std::optional<json> {
        return enumName(table, o.*member);
    };
    return f;
}

template <class T>
Field<T> asset(std::string key, std::string T::*member, AssetRule rule, std::string range,
               std::string source, std::string meaning) {
    auto f = field<T>(std::move(key), "file", "—", std::move(range), std::move(source),
                      std::move(meaning));
    f.read = [member, rule](const ParseContext& c, const json& j, const std::string& p, T& o) {
        o.*member = readAsset(c, j, p, rule);
    };
    f.write = [member](const T& o, const WriteOptions& w) -> std::optional<json> {
        return writeAsset(o.*member, w);
    };
    return f;
}

// A key holding one object of type U, read by U's schema.
template <class T, class U>
Field<T> object(std::string key, U T::*member, const Schema<U>& (*schema)(), std::string source,
                std::string meaning) {
    auto f = field<T>(std::move(key), "object", "—", "keys below", std::move(source),
                      std::move(meaning));
    f.defaultText = "see keys below";
    f.read = [member, schema](const ParseContext& c, const json& j, const std::string& p, T& o) {
        readObject(c, j, p, schema(), o.*member);
    };
    f.write = [member, schema](const T& o, const WriteOptions& w) -> std::optional<json> {
        return writeObject(schema(), o.*member, w);
    };
    f.describeChildren = [member, schema](const T& d, const std::string& p,
                                          std::vector<SceneKeyDoc>& out) {
        describeSchema(schema(), d.*member, p, out);
    };
    return f;
}

// A key holding an array of objects of type U, with at least `minCount`, at most `maxCount`.
template <class T, class U>
Field<T> array(std::string key, std::vector<U> T::*member, const Schema<U>& (*schema)(),
               size_t minCount, size_t maxCount, std::string source, std::string meaning) {
    const std::string range = maxCount == SIZE_MAX
                                  ? fmt::format(">= {} elements", minCount)
                                  : fmt::format("{} to {} elements", minCount, maxCount);
    auto f = field<T>(std::move(key), "array of objects", "—", range, std::move(source),
                      std::move(meaning));
    f.read = [member, schema, minCount, maxCount, range](const ParseContext& c, const json& j,
                                                         const std::string& p, T& o) {
        if (!j.is_array())
            c.fail(p, fmt::format("expected an array of objects, got {}", describeJson(j)));
        if (j.size() < minCount || j.size() > maxCount)
            c.fail(p, fmt::format("must have {}, got {}", range, j.size()));
        std::vector<U> items(j.size());
        for (size_t i = 0; i < j.size(); ++i)
            readObject(c, j[i], indexKey(p, i), schema(), items[i]);
        o.*member = std::move(items);
    };
    f.write = [member, schema](const T& o, const WriteOptions& w) -> std::optional<json> {
        json a = json::array();
        for (const auto& item : o.*member) a.push_back(writeObject(schema(), item, w));
        return a;
    };
    f.describeChildren = [schema](const T&, const std::string& p, std::vector<SceneKeyDoc>& out) {
        describeSchema(schema(), U{}, p + "[]", out);
    };
    return f;
}

// --- enum tables -------------------------------------------------------------------------

const EnumTable<Projection> kProjections{{"perspective", Projection::Perspective},
                                         {"orthographic", Projection::Orthographic}};
const EnumTable<LightType> kLightTypes{{"directional", LightType::Directional},
                                       {"point", LightType::Point},
                                       {"spot", LightType::Spot}};
const EnumTable<SpecularModel> kSpecularModels{{"ksk", SpecularModel::Ksk},
                                               {"blinn-phong", SpecularModel::BlinnPhong},
                                               {"phong", SpecularModel::Phong},
                                               {"none", SpecularModel::None}};
const EnumTable<SeamMode> kSeamModes{{"mask", SeamMode::Mask},
                                     {"dilate", SeamMode::Dilate},
                                     {"clear-color", SeamMode::ClearColor},
                                     {"none", SeamMode::None}};
const EnumTable<DetailCombine> kDetailCombines{{"heights", DetailCombine::Heights},
                                               {"normals", DetailCombine::Normals}};
const EnumTable<Tonemap> kTonemaps{
    {"none", Tonemap::None}, {"reinhard", Tonemap::Reinhard}, {"aces", Tonemap::Aces}};
// Presets only; the object form {"gaussians": [...]} is ProfileKind::Custom.
const EnumTable<ProfileKind> kProfilePresets{{"gpu-gems-3", ProfileKind::GpuGems3},
                                             {"gdc-2007", ProfileKind::Gdc2007},
                                             {"none", ProfileKind::None}};

// --- the schemas, leaves first -------------------------------------------------------------

const Schema<CameraDesc>& cameraSchema() {
    static const Schema<CameraDesc> s{
        {
            enumeration("projection", &CameraDesc::projection, kProjections, "dermis",
                        "Perspective (uses fov_y_deg) or orthographic (uses ortho_height)."),
            vec3("eye", &CameraDesc::eye, VecKind::Point, "scene units", "dermis",
                 "Camera position."),
            vec3("target", &CameraDesc::target, VecKind::Point, "scene units", "dermis",
                 "The point the camera looks at; must differ from eye."),
            vec3("up", &CameraDesc::up, VecKind::NonZero, "—", "dermis",
                 "Up direction of the image; must not be parallel to eye - target."),
            number("fov_y_deg", &CameraDesc::fovYDeg, open(0, 180), "degrees", "dermis",
                   "Full vertical field of view of the perspective camera."),
            number("ortho_height", &CameraDesc::orthoHeight, above(0), "scene units", "dermis",
                   "Full visible height of the orthographic camera."),
        },
        [](const ParseContext& c, const json&, const std::string& p, CameraDesc& cam) {
            const glm::dvec3 view = glm::dvec3(cam.eye) - glm::dvec3(cam.target);
            if (!(glm::length(view) > 0.0))
                c.fail(joinKey(p, "eye"), "must differ from camera.target");
            const glm::dvec3 side =
                glm::cross(glm::normalize(glm::dvec3(cam.up)), glm::normalize(view));
            // sin of the angle between them; below 1e-4 (0.006°) the basis is degenerate.
            if (glm::length(side) < 1e-4)
                c.fail(joinKey(p, "up"), "must not be parallel to eye - target");
        }};
    return s;
}

const Schema<LightDesc>& lightSchema() {
    static const Schema<LightDesc> s{
        {
            enumeration("type", &LightDesc::type, kLightTypes, "dermis",
                        "Light kind; the keys a kind does not use are kept but ignored."),
            vec3("to_light", &LightDesc::toLight, VecKind::Direction, "—", "dermis",
                 "Directional: from the surface toward the light."),
            vec3("position", &LightDesc::position, VecKind::Point, "scene units", "dermis",
                 "Point and spot: light position."),
            vec3("direction", &LightDesc::direction, VecKind::Direction, "—", "dermis",
                 "Spot: the direction the spot points to."),
            number("inner_cone_deg", &LightDesc::innerConeDeg, closedOpen(0, 90), "degrees",
                   "dermis", "Spot: full intensity inside this half-angle; <= outer_cone_deg."),
            number("outer_cone_deg", &LightDesc::outerConeDeg, open(0, 90), "degrees", "dermis",
                   "Spot: no light outside this half-angle."),
            vec3("color", &LightDesc::color, VecKind::Color, "linear RGB", "dermis",
                 "Light colour C."),
            number("intensity", &LightDesc::intensity, atLeast(0), "—", "dermis",
                   "I: directional lights deliver irradiance C*I facing the light; point and "
                   "spot lights C*I/d^2 at d scene units."),
            boolean("shadow", &LightDesc::shadow, "technique §7",
                    "Cast shadows (evaluated in the irradiance pass, so they are diffused)."),
        },
        [](const ParseContext& c, const json&, const std::string& p, LightDesc& l) {
            if (l.innerConeDeg > l.outerConeDeg)
                c.fail(joinKey(p, "inner_cone_deg"),
                       fmt::format("must be <= outer_cone_deg ({}), got {}", num(l.outerConeDeg),
                                   num(l.innerConeDeg)));
        }};
    return s;
}

const Schema<TransformDesc>& transformSchema() {
    static const Schema<TransformDesc> s = [] {
        Schema<TransformDesc> t{
            {
                vec3("translate", &TransformDesc::translate, VecKind::Point, "scene units",
                     "dermis", "Translation, applied after rotation and scale."),
                vec3("rotate_deg", &TransformDesc::rotateDeg, VecKind::Point, "degrees", "dermis",
                     "Euler angles, applied X, then Y, then Z."),
            },
            {}};
        // A number scales uniformly. Zero and negative scales are refused: a mirrored mesh
        // flips its winding and tangent frames, which the passes do not handle.
        auto f = field<TransformDesc>("scale", "number or [x, y, z]", "—", "each > 0", "dermis",
                                      "Scale factors; a number scales uniformly.");
        f.read = [](const ParseContext& c, const json& j, const std::string& p, TransformDesc& o) {
            if (j.is_number())
                o.scale = glm::vec3(static_cast<float>(readNumber(c, j, p, above(0))));
            else if (j.is_array())
                o.scale = glm::vec3(readVec3(c, j, p, VecKind::Positive));
            else
                c.fail(p, fmt::format("expected a number or an array of 3 numbers, got {}",
                                      describeJson(j)));
        };
        f.write = [](const TransformDesc& o, const WriteOptions&) -> std::optional<json> {
            if (o.scale.x == o.scale.y && o.scale.y == o.scale.z) return jsonNumber(o.scale.x);
            return vecJson(o.scale);
        };
        t.fields.push_back(std::move(f));
        return t;
    }();
    return s;
}

const Schema<AnimationDesc>& animationSchema() {
    static const Schema<AnimationDesc> s = [] {
        Schema<AnimationDesc> a{
            {
                number("time", &AnimationDesc::time, anyValue(), "s", "glTF 2.0 §3.11",
                       "Clip time at scene time 0 (dermis render --time T adds speed * T)."),
                number("speed", &AnimationDesc::speed, anyValue(), "—", "dermis",
                       "Clip seconds per scene second; 0 holds the clip at time."),
                boolean("loop", &AnimationDesc::loop, "dermis",
                        "Wrap the clip time into its duration; false clamps it to the clip."),
            },
            {}};
        auto f = field<AnimationDesc>(
            "clip", "string or integer", "—", "a glTF animation's name or index", "glTF 2.0 §3.11",
            "The mesh's animation to play; \"\" plays none (the rest pose, or objects[].pose).");
        f.read = [](const ParseContext& c, const json& j, const std::string& p, AnimationDesc& o) {
            if (j.is_number_integer() || j.is_number_unsigned()) {
                const long long v = j.get<long long>();
                if (v < 0) c.fail(p, fmt::format("expected an animation index >= 0, got {}", v));
                o.clip = std::to_string(v);
            } else if (j.is_string()) {
                o.clip = j.get<std::string>();
            } else {
                c.fail(p,
                       fmt::format("expected an animation name or index, got {}", describeJson(j)));
            }
        };
        f.write = [](const AnimationDesc& o, const WriteOptions&) -> std::optional<json> {
            return o.clip;
        };
        a.fields.insert(a.fields.begin(), std::move(f));
        return a;
    }();
    return s;
}

const Schema<JointPoseDesc>& jointPoseSchema() {
    static const Schema<JointPoseDesc> s = [] {
        Schema<JointPoseDesc> j{
            {
                vec3("rotate_deg", &JointPoseDesc::rotateDeg, VecKind::Point, "degrees", "dermis",
                     "Euler angles (X, then Y, then Z) about the joint's own axes, after its rest "
                     "or animated rotation."),
                vec3("translate", &JointPoseDesc::translate, VecKind::Point, "glTF units", "dermis",
                     "Added to the joint's rest or animated local translation."),
            },
            {}};
        auto f = field<JointPoseDesc>("joint", "string", "—", "a glTF node name", "glTF 2.0 §3.7.3",
                                      "The joint (node) this edit poses.");
        f.required = true;
        f.read = [](const ParseContext& c, const json& v, const std::string& p, JointPoseDesc& o) {
            o.joint = readString(c, v, p);
            if (o.joint.empty()) c.fail(p, "expected a joint name, got an empty string");
        };
        f.write = [](const JointPoseDesc& o, const WriteOptions&) -> std::optional<json> {
            return o.joint;
        };
        j.fields.insert(j.fields.begin(), std::move(f));
        return j;
    }();
    return s;
}

const Schema<ObjectDesc>& objectSchema() {
    static const Schema<ObjectDesc> s = [] {
        Schema<ObjectDesc> o{{
                                 asset("mesh", &ObjectDesc::mesh, AssetRule{false, true, nullptr},
                                       "file or builtin:NAME", "dermis",
                                       "Mesh with UVs (.glb, .gltf, .obj), or a procedural mesh "
                                       "such as builtin:plane."),
                                 object("transform", &ObjectDesc::transform, &transformSchema,
                                        "dermis", "Object to scene transform."),
                                 boolean("flip_v", &ObjectDesc::flipV, "src/core/scene/Mesh.h",
                                         "The mesh's UVs have v = 0 at the bottom of its images "
                                         "(OpenGL convention); flip v on load."),
                             },
                             {}};
        o.fields[0].required = true;
        auto m = field<ObjectDesc>("material", "string", "—", "a key of materials", "dermis",
                                   "Name of the material the object uses.");
        m.read = [](const ParseContext& c, const json& j, const std::string& p, ObjectDesc& d) {
            d.material = readString(c, j, p);
            if (d.material.empty()) c.fail(p, "expected a material name, got an empty string");
        };
        m.write = [](const ObjectDesc& d, const WriteOptions&) -> std::optional<json> {
            return d.material;
        };
        o.fields.push_back(std::move(m));
        o.fields.push_back(object("animation", &ObjectDesc::animation, &animationSchema,
                                  "glTF 2.0 §3.11", "The glTF animation the mesh plays."));
        o.fields.push_back(array("pose", &ObjectDesc::pose, &jointPoseSchema, 0, size_t(kMaxJoints),
                                 "glTF 2.0 §3.7.3",
                                 "Joint edits on top of the animation or rest pose."));
        auto w = field<ObjectDesc>("morph_weights", "array of numbers", "—",
                                   fmt::format("finite, at most {}", kMaxMorphTargets),
                                   "glTF 2.0 §3.7.2.2",
                                   "Morph target weights in the mesh's target order; they "
                                   "override the file's and the animation's.");
        w.defaultText = "[] (the file's)";
        w.read = [](const ParseContext& c, const json& j, const std::string& p, ObjectDesc& d) {
            if (!j.is_array())
                c.fail(p, fmt::format("expected an array of numbers, got {}", describeJson(j)));
            if (j.size() > size_t(kMaxMorphTargets))
                c.fail(p, fmt::format("at most {} weights, got {}", kMaxMorphTargets, j.size()));
            d.morphWeights.clear();
            for (size_t i = 0; i < j.size(); ++i)
                d.morphWeights.push_back(
                    static_cast<float>(readNumber(c, j[i], indexKey(p, i), anyValue())));
        };
        w.write = [](const ObjectDesc& d, const WriteOptions&) -> std::optional<json> {
            json a = json::array();
            for (float v : d.morphWeights) a.push_back(jsonNumber(v));
            return a;
        };
        o.fields.push_back(std::move(w));
        return o;
    }();
    return s;
}

const Schema<physics::GaussianTerm>& gaussianTermSchema() {
    static const Schema<physics::GaussianTerm> s = [] {
        Schema<physics::GaussianTerm> g{
            {
                number("variance_mm2", &physics::GaussianTerm::varianceMm2, above(0), "mm²",
                       "technique §2.5", "Variance v of this Gaussian; sigma = sqrt(v)."),
                vec3("weights", &physics::GaussianTerm::weightsRgb, VecKind::Color, "—",
                     "technique §2.7",
                     "Per-channel weights; each channel is renormalised to sum 1 (technique §4.3), "
                     "so "
                     "each channel needs a weight > 0 in some term."),
            },
            {}};
        for (auto& f : g.fields) f.required = true;
        return g;
    }();
    return s;
}

// The object form of a profile: {"gaussians": [...]}.
const Schema<ProfileDesc>& profileObjectSchema() {
    static const Schema<ProfileDesc> s = [] {
        Schema<ProfileDesc> p{
            {}, [](const ParseContext&, const json&, const std::string&, ProfileDesc& d) {
                d.kind = ProfileKind::Custom;
                d.custom.sortByVariance();  // the blur chain walks up in variance
            }};
        auto f = field<ProfileDesc>(
            "gaussians", "array of objects", "—",
            fmt::format("1 to {} elements", kMaxProfileGaussians), "technique §2.7",
            "A custom sum of Gaussians, one blur level each; sorted by variance on load.");
        f.required = true;
        f.read = [](const ParseContext& c, const json& j, const std::string& path, ProfileDesc& d) {
            if (!j.is_array())
                c.fail(path, fmt::format("expected an array of objects, got {}", describeJson(j)));
            if (j.empty() || j.size() > static_cast<size_t>(kMaxProfileGaussians))
                c.fail(path, fmt::format("must have 1 to {} elements, got {}", kMaxProfileGaussians,
                                         j.size()));
            d.custom.terms.assign(j.size(), {});
            for (size_t i = 0; i < j.size(); ++i)
                readObject(c, j[i], indexKey(path, i), gaussianTermSchema(), d.custom.terms[i]);
            // A channel whose weights are all 0 cannot be renormalised to white: its
            // diffuse light would be 0, silently.
            for (int ch = 0; ch < 3; ++ch) {
                double sum = 0.0;
                for (const auto& t : d.custom.terms) sum += t.weightsRgb[ch];
                if (!(sum > 0.0))
                    c.fail(path, fmt::format("every {} weight is 0; each channel is renormalised "
                                             "to sum 1, so it needs a weight > 0 in some term",
                                             ch == 0   ? "red"
                                             : ch == 1 ? "green"
                                                       : "blue"));
            }
        };
        f.write = [](const ProfileDesc& d, const WriteOptions& w) -> std::optional<json> {
            json a = json::array();
            for (const auto& t : d.custom.terms)
                a.push_back(writeObject(gaussianTermSchema(), t, w));
            return a;
        };
        f.describeChildren = [](const ProfileDesc&, const std::string& path,
                                std::vector<SceneKeyDoc>& out) {
            describeSchema(gaussianTermSchema(), physics::GaussianTerm{}, path + "[]", out);
        };
        p.fields.push_back(std::move(f));
        return p;
    }();
    return s;
}

const Schema<SpecularLobe>& lobeSchema() {
    static const Schema<SpecularLobe> s{
        {
            number("weight", &SpecularLobe::weight, atLeast(0), "—", "technique §5.4",
                   "Relative lobe weight; the talk's four lobes sum to 1.1."),
            number("roughness", &SpecularLobe::roughness, openClosed(0, 1), "—", "technique §5.3",
                   "Beckmann roughness m (skin average 0.3)."),
        },
        {}};
    return s;
}

const Schema<SpecularDesc>& specularSchema() {
    static const Schema<SpecularDesc> s = [] {
        Schema<SpecularDesc> sp{
            {
                enumeration("model", &SpecularDesc::model, kSpecularModels, "technique §5.1",
                            "Specular BRDF: Kelemen/Szirmay-Kalos with Beckmann and Schlick, or a "
                            "comparison model, or none."),
                number("rho_s", &SpecularDesc::rhoS, atLeast(0), "—", "technique §5.3",
                       "Specular intensity; multiplied by specular_map where one is given."),
                number("f0", &SpecularDesc::f0, closed(0, 1), "—", "technique §5.1",
                       "Fresnel reflectance at normal incidence; 0.02778 is IOR 1.4."),
            },
            {}};
        // ior is another way to write f0, so it is read but never written back.
        auto ior = field<SpecularDesc>("ior", "number", "—", ">= 1", "technique §5.1",
                                       "Index of refraction; sets f0 = ((n-1)/(n+1))^2. Give "
                                       "f0 or ior, not both.");
        ior.defaultText = "1.4 (the f0 default)";
        ior.read = [](const ParseContext& c, const json& j, const std::string& p, SpecularDesc& d) {
            const double n = readNumber(c, j, p, atLeast(1));
            d.f0 = static_cast<float>(std::pow((n - 1.0) / (n + 1.0), 2.0));
        };
        sp.fields.push_back(std::move(ior));
        sp.fields.push_back(array("lobes", &SpecularDesc::lobes, &lobeSchema, 1,
                                  static_cast<size_t>(kMaxSpecularLobes), "technique §5.4",
                                  "KSK lobes summed as sum_j w_j KSK(m_j); the talk used four."));
        sp.fields.push_back(boolean("lut", &SpecularDesc::lut, "technique §5.2",
                                    "Beckmann term from the 512² lookup texture; false: "
                                    "evaluated analytically."));
        sp.check = [](const ParseContext& c, const json& j, const std::string& p, SpecularDesc&) {
            if (j.contains("f0") && j.contains("ior"))
                c.fail(joinKey(p, "ior"), "give either f0 or ior, not both");
        };
        return sp;
    }();
    return s;
}

const Schema<RimDesc>& rimSchema() {
    static const Schema<RimDesc> s{
        {
            number("intensity", &RimDesc::intensity, atLeast(0), "—", "technique §7",
                   "Rim light strength; 0 turns it off. Radiance C·I·(1 − N·V)^power, "
                   "scaled by the AO map."),
            vec3("color", &RimDesc::color, VecKind::Color, "linear RGB", "technique §7",
                 "Rim light colour."),
            number("power", &RimDesc::power, atLeast(1), "—", "technique §7",
                   "Falloff exponent of (1 − N·V): higher is a thinner rim."),
        },
        {}};
    return s;
}

const Schema<DetailTileDesc>& detailTileSchema() {
    static const Schema<DetailTileDesc> s{
        {
            number("scale", &DetailTileDesc::scale, above(0), "repeats per UV unit", "technique §7",
                   "How many times the tile repeats across the texture."),
            number("weight", &DetailTileDesc::weight, atLeast(0), "—", "technique §7",
                   "Weight of this tile's height in the sum."),
        },
        {}};
    return s;
}

const Schema<DetailDesc>& detailSchema() {
    static const Schema<DetailDesc> s{
        {
            array("tiles", &DetailDesc::tiles, &detailTileSchema, 0,
                  static_cast<size_t>(kMaxDetailTiles), "technique §7",
                  "Procedural pore tiles whose heights are summed before one normal is derived; "
                  "empty: no detail bumps. The talk used four."),
            number("strength", &DetailDesc::strength, above(0), "heights per UV unit",
                   "technique §7",
                   "K of the talk's normal (h_c − h_o, s·(h_c − h_u), |ddx uv|·K): larger is "
                   "flatter."),
            integer("seed", &DetailDesc::seed, closed(0, 1000000), "—", "physics/DetailBumps.h",
                    "Pattern of the first tile; tile i uses seed + i."),
            integer("tile_size", &DetailDesc::tileSizeTexels, closed(16, 2048), "texels",
                    "physics/DetailBumps.h", "Side of each generated tile."),
            enumeration("combine", &DetailDesc::combine, kDetailCombines, "technique §7",
                        "heights: sum the tiles' heights, then derive one normal (the talk's "
                        "method); normals: average each tile's own normal, which flattens the "
                        "bumps (for the comparison only)."),
        },
        {}};
    return s;
}

const Schema<MaterialDesc>& materialSchema() {
    static const Schema<MaterialDesc> s = [] {
        Schema<MaterialDesc> m;
        auto albedo = field<MaterialDesc>(
            "albedo", "file or [r, g, b]", "sRGB file or linear RGB", "a file, or each in [0, 1]",
            "technique §4.3", "Diffuse colour: an sRGB colour map, or a linear constant.");
        albedo.read = [](const ParseContext& c, const json& j, const std::string& p,
                         MaterialDesc& d) {
            if (j.is_string()) {
                d.albedoMap = readAsset(c, j, p, AssetRule{});
            } else if (j.is_array()) {
                d.albedo = glm::vec3(readVec3(c, j, p, VecKind::UnitColor));
                d.albedoMap.clear();
            } else {
                c.fail(p, fmt::format("expected a file name or an array of 3 numbers, got {}",
                                      describeJson(j)));
            }
        };
        albedo.write = [](const MaterialDesc& d, const WriteOptions& w) -> std::optional<json> {
            if (!d.albedoMap.empty()) return writeAsset(d.albedoMap, w);
            return vecJson(d.albedo);
        };
        m.fields.push_back(std::move(albedo));
        m.fields.push_back(asset("normal_map", &MaterialDesc::normalMap, AssetRule{}, "\"\": none",
                                 "technique §7",
                                 "Tangent-space normal map (linear); needs tangents."));
        m.fields.push_back(asset("specular_map", &MaterialDesc::specularMap, AssetRule{},
                                 "\"\": none", "technique §5.3",
                                 "Grey rho_s multiplier map (linear)."));
        m.fields.push_back(
            asset("ao_map", &MaterialDesc::aoMap, AssetRule{}, "\"\": none", "technique §7",
                  "Ambient occlusion (linear); scales ambient and environment light only."));
        m.fields.push_back(asset("roughness_map", &MaterialDesc::roughnessMap, AssetRule{},
                                 "\"\": none", "technique §5.3",
                                 "Grey map (linear) multiplying every lobe's roughness m, e.g. "
                                 "painted per facial region (Weyrich et al. 2006)."));
        m.fields.push_back(number("mix", &MaterialDesc::mix, closed(0, 1), "—", "technique §4.3",
                                  "Pre-scatter exponent: albedo^mix before the blurs, "
                                  "albedo^(1-mix) after (0 post-scatter, 1 pre-scatter)."));
        auto profile = field<MaterialDesc>(
            "profile", "string or object", "—",
            "one of: " + enumNames(kProfilePresets) + "; or {\"gaussians\": [...]}",
            "technique §2.7",
            "Diffusion profile: a preset table or a custom sum of Gaussians; none: no "
            "subsurface blur.");
        profile.read = [](const ParseContext& c, const json& j, const std::string& p,
                          MaterialDesc& d) {
            const std::string expected =
                "one of: " + enumNames(kProfilePresets) + ", or an object {\"gaussians\": [...]}";
            if (j.is_string()) {
                const auto name = j.get<std::string>();
                for (const auto& [preset, kind] : kProfilePresets) {
                    if (preset == name) {
                        d.profile = ProfileDesc{kind, {}};
                        return;
                    }
                }
                std::vector<std::string> names;
                for (const auto& entry : kProfilePresets) names.push_back(entry.first);
                c.fail(p, unknownValue(name, names, expected));
            }
            if (!j.is_object())
                c.fail(p, fmt::format("expected {}, got {}", expected, describeJson(j)));
            ProfileDesc custom;
            readObject(c, j, p, profileObjectSchema(), custom);
            d.profile = std::move(custom);
        };
        profile.write = [](const MaterialDesc& d, const WriteOptions& w) -> std::optional<json> {
            if (d.profile.kind == ProfileKind::Custom)
                return writeObject(profileObjectSchema(), d.profile, w);
            return enumName(kProfilePresets, d.profile.kind);
        };
        profile.describeChildren = [](const MaterialDesc&, const std::string& p,
                                      std::vector<SceneKeyDoc>& out) {
            describeSchema(profileObjectSchema(), ProfileDesc{ProfileKind::Custom, {}}, p, out);
        };
        m.fields.push_back(std::move(profile));
        m.fields.push_back(
            number("transmission", &MaterialDesc::transmission, atLeast(0), "—", "technique §6",
                   "Scales the light transmitted through thin parts (ears, nostrils); 1 is the "
                   "profile's physical amount, 0 none for this material."));
        m.fields.push_back(object("specular", &MaterialDesc::specular, &specularSchema,
                                  "technique §5", "Surface reflection, never blurred."));
        m.fields.push_back(object("rim", &MaterialDesc::rim, &rimSchema, "technique §7",
                                  "Optional rim light, off by default."));
        m.fields.push_back(
            object("detail", &MaterialDesc::detail, &detailSchema, "technique §7",
                   "Tileable detail bumps (summed heights, one normal), off by default."));
        return m;
    }();
    return s;
}

const Schema<RenderDesc>& renderSchema() {
    static const Schema<RenderDesc> s = [] {
        Schema<RenderDesc> r{
            {
                integer("width", &RenderDesc::width, kTextureSize, "pixels", "dermis",
                        "Output image width (--width overrides it)."),
                integer("height", &RenderDesc::height, kTextureSize, "pixels", "dermis",
                        "Output image height (--height overrides it)."),
                integer("irradiance_size", &RenderDesc::irradianceSize, kTextureSize, "texels",
                        "technique §1.3",
                        "Side of the square UV-space irradiance, stretch and blur targets."),
                integer("shadow_size", &RenderDesc::shadowSize, kTextureSize, "texels",
                        "technique §7", "Side of each light's shadow map."),
                boolean(
                    "stretch_correction", &RenderDesc::stretchCorrection, "technique §3.3",
                    "Scale blur taps by the stretch map; false: one average stretch everywhere."),
                boolean("blurred_stretch", &RenderDesc::blurredStretch, "technique §3.4",
                        "Level k's taps use the stretch map blurred like level k; false: every "
                        "level uses the raw stretch map (faceting on the wide levels; for "
                        "comparisons)."),
                boolean("energy_conservation", &RenderDesc::energyConservation, "technique §4.4",
                        "Weight diffuse light by rho_dt, the energy the specular did not reflect."),
                boolean(
                    "gamma", &RenderDesc::gamma, "technique §7",
                    "Linearise sRGB maps and encode the output; false: neither (for comparisons)."),
                boolean("transmission", &RenderDesc::transmission, "technique §6",
                        "Light through thin parts from every shadowed light (translucent "
                        "shadow maps); false: no TSM pass and no thickness."),
                enumeration("seams", &RenderDesc::seams, kSeamModes, "technique §3.5",
                            "How UV seams are kept out of the blurs."),
                boolean("culling", &RenderDesc::culling, "Jimenez & Gutierrez 2008",
                        "Shade and blur only the UV texels this view reads (and those within "
                        "the blur chain's reach of them); false: every texel."),
                boolean("lod", &RenderDesc::lod, "Jimenez & Gutierrez 2008",
                        "Irradiance resolution follows the object's size on screen (up to three "
                        "halvings of irradiance_size, none below 128); false: always "
                        "irradiance_size."),
                number("lod_texels_per_pixel", &RenderDesc::lodTexelsPerPixel, closed(0.25, 16.0),
                       "texels per pixel", "dermis",
                       "With lod: the least irradiance texels per output pixel across, at the mean "
                       "UV density and the depth of the object's centre."),
                number(
                    "exposure", &RenderDesc::exposure, anyValue(), "EV stops", "dermis",
                    "Scales radiance by 2^exposure before tone mapping (PNG only; EXR is linear)."),
                enumeration("tonemap", &RenderDesc::tonemap, kTonemaps, "dermis",
                            "Tone curve after exposure (PNG only)."),
            },
            {}};
        static const std::string views = "one of: " + viewGrammar();
        auto view = field<RenderDesc>(
            "view", "string", "—", views, "dermis",
            "What to output: the final image or an intermediate (--view overrides it).");
        view.read = [](const ParseContext& c, const json& j, const std::string& p, RenderDesc& d) {
            const std::string v = readString(c, j, p);
            std::string why;
            if (!parseView(v, &why)) c.fail(p, why);
            d.view = v;
        };
        view.write = [](const RenderDesc& d, const WriteOptions&) -> std::optional<json> {
            return d.view;
        };
        r.fields.push_back(std::move(view));
        r.fields.push_back(vec3("background", &RenderDesc::background, VecKind::Color, "linear RGB",
                                "dermis", "Radiance behind the objects."));
        return r;
    }();
    return s;
}

const Schema<Scene>& sceneSchema() {
    static const Schema<Scene> s = [] {
        Schema<Scene> sc{
            {
                number("units_mm", &Scene::unitsMm, above(0), "mm per scene unit", "dermis",
                       "Millimetres per scene unit: converts mesh lengths for the profile's mm² "
                       "variances."),
                object("camera", &Scene::camera, &cameraSchema, "dermis", "The view."),
                array("lights", &Scene::lights, &lightSchema, 0,
                      static_cast<size_t>(kMaxSceneLights), "dermis",
                      "Direct lights; their irradiance is summed in one irradiance pass."),
                vec3("ambient", &Scene::ambient, VecKind::Color, "linear RGB irradiance",
                     "technique §7", "Constant irradiance from all directions, times the AO map."),
                asset("environment", &Scene::environment, AssetRule{true, false, ".hdr"},
                      "an .hdr file; \"\": none", "technique §7",
                      "Equirectangular HDR environment for diffuse light, times the AO map."),
                number("environment_intensity", &Scene::environmentIntensity, atLeast(0), "—",
                       "technique §7", "Scale of the environment's radiance."),
                number("environment_rotation_deg", &Scene::environmentRotationDeg,
                       closed(-360, 360), "degrees", "docs/environment.md",
                       "Turns the environment about +Y (counter-clockwise seen from above); at 0 "
                       "the image centre faces -Z."),
                array("objects", &Scene::objects, &objectSchema, 0, SIZE_MAX, "dermis",
                      "The meshes to render."),
            },
            {}};
        sc.fields[1].defaultText = "see keys below";
        sc.fields[2].defaultText = "[] (no lights)";
        sc.fields[7].defaultText = "[] (parses; dermis render needs one)";

        auto materials = field<Scene>("materials", "object", "—", "NAME: material object", "dermis",
                                      "Materials by name; objects refer to them.");
        materials.defaultText = "{\"skin\": defaults below} when empty or absent";
        materials.read = [](const ParseContext& c, const json& j, const std::string& p, Scene& d) {
            if (!j.is_object())
                c.fail(p, fmt::format("expected an object of NAME: material, got {}",
                                      describeJson(j)));
            d.materials.clear();
            for (auto it = j.begin(); it != j.end(); ++it) {
                if (it.key().empty()) c.fail(p, "a material name must not be empty");
                readObject(c, it.value(), joinKey(p, it.key()), materialSchema(),
                           d.materials[it.key()]);
            }
        };
        materials.write = [](const Scene& d, const WriteOptions& w) -> std::optional<json> {
            json out = json::object();
            for (const auto& [name, m] : d.materials)
                out[name] = writeObject(materialSchema(), m, w);
            return out;
        };
        materials.describeChildren = [](const Scene&, const std::string& p,
                                        std::vector<SceneKeyDoc>& out) {
            describeSchema(materialSchema(), MaterialDesc{}, p + ".NAME", out);
        };
        sc.fields.push_back(std::move(materials));
        sc.fields.push_back(object("render", &Scene::render, &renderSchema, "dermis",
                                   "Output and technique switches."));

        sc.check = [](const ParseContext& c, const json&, const std::string&, Scene& d) {
            // A scene without materials still renders skin: the documented default material.
            if (d.materials.empty()) d.materials["skin"] = MaterialDesc{};
            std::vector<std::string> names;
            for (const auto& entry : d.materials) names.push_back(entry.first);
            for (size_t i = 0; i < d.objects.size(); ++i) {
                const std::string& m = d.objects[i].material;
                if (d.materials.count(m)) continue;
                const std::string guess = closestMatch(m, names);
                std::string defined;
                for (const auto& n : names) defined += (defined.empty() ? "" : ", ") + n;
                c.fail(joinKey(indexKey("objects", i), "material"),
                       fmt::format("{} is not defined in materials{} (defined: {})", quoted(m),
                                   guess.empty() ? "" : fmt::format(", did you mean '{}'?", guess),
                                   defined));
            }
        };
        return sc;
    }();
    return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Entry points

Scene readScene(const json& doc, const ParseContext& ctx) {
    Scene scene;
    readObject(ctx, doc, "", sceneSchema(), scene);
    return scene;
}

json writeScene(const Scene& scene, const std::filesystem::path& relativeTo) {
    return writeObject(sceneSchema(), scene, WriteOptions{relativeTo});
}

}  // namespace dermis::scene_detail

namespace dermis {

const std::vector<SceneKeyDoc>& sceneKeys() {
    static const std::vector<SceneKeyDoc> keys = [] {
        std::vector<SceneKeyDoc> out;
        scene_detail::describeSchema(scene_detail::sceneSchema(), Scene{}, "", out);
        return out;
    }();
    return keys;
}

static std::string markdownCell(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|')
            out += "\\|";
        else
            out += c;
    }
    return out;
}

std::string describeSceneKeys(KeyListFormat format) {
    std::string out;
    if (format == KeyListFormat::Markdown) {
        out += "| key | type | unit | range | default | source | meaning |\n";
        out += "|---|---|---|---|---|---|---|\n";
        for (const auto& k : sceneKeys()) {
            const std::string def = k.defaultIsValue ? "`" + k.defaultValue + "`" : k.defaultValue;
            out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", k.path,
                               markdownCell(k.type), markdownCell(k.unit), markdownCell(k.range),
                               markdownCell(def), k.source, markdownCell(k.meaning));
        }
        return out;
    }
    for (const auto& k : sceneKeys()) {
        out += fmt::format("{}  ({}{}; {}; default {}; {})\n    {}\n", k.path, k.type,
                           k.unit == "—" ? "" : ", " + k.unit, k.range, k.defaultValue, k.source,
                           k.meaning);
    }
    return out;
}

}  // namespace dermis
