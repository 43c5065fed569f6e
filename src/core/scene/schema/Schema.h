#pragma once
// Internal to dermis_scene: the key-table machinery. The scene file's keys are one table
// (parsing, validation and docs cannot drift apart). Each key is a Field: its name, its
// documentation (type, unit, range, source, meaning) and how it is read, validated and
// written, and what a change to it invalidates. Parsing, the unknown-key check with its
// suggestions, sceneToJson(), describeSceneKeys(), scene::changesBetween() and the table in
// docs/scene-format.md all come from these tables (one file per section in core/scene/keys/);
// a test keeps the document equal to describeSceneKeys(KeyListFormat::Markdown).
#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <glm/vec3.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/scene/ChangeSet.h"
#include "dermis/scene/SceneLoader.h"
#include "dermis/scene/Suggest.h"
#include "schema/ParseContext.h"

namespace dermis::scene_detail {

using json = nlohmann::json;
using scene::Invalidates;

// ---------------------------------------------------------------------------------------
// Messages

// Escapes what would break the one-line rule; clips what would drown the message
// (base::oneLineText, shared with the mesh and image loaders).
std::string oneLine(const std::string& text, size_t maxChars);

std::string num(double v);

// A float as the shortest decimal that reads back as the same float, so 0.02778f is
// written as 0.02778 and not 0.027780000120401382.
json jsonNumber(float v);
json jsonNumber(double v);

// JSON as the key table shows defaults: [0, 0, 10], "final", 0.5.
std::string displayJson(const json& j);

// ---------------------------------------------------------------------------------------
// Value readers: each checks type, finiteness, float range and the documented range.

inline constexpr double kInf = std::numeric_limits<double>::infinity();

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

Range anyValue();
Range closed(double lo, double hi);
Range open(double lo, double hi);
Range openClosed(double lo, double hi);
Range closedOpen(double lo, double hi);
Range atLeast(double lo);
Range above(double lo);

double readNumber(const ParseContext& ctx, const json& j, const std::string& path, const Range& r);
int readInt(const ParseContext& ctx, const json& j, const std::string& path, const Range& r);
bool readBool(const ParseContext& ctx, const json& j, const std::string& path);
std::string readString(const ParseContext& ctx, const json& j, const std::string& path);

// What a vector must satisfy; each kind has its documented range text.
enum class VecKind {
    Point,      // any finite
    Color,      // each >= 0 (linear RGB, HDR allowed)
    UnitColor,  // each in [0, 1]
    Positive,   // each > 0 (scale)
    NonZero,    // not all zero (camera.up)
    Direction,  // not all zero, normalised on load
};

std::string vecRange(VecKind k);
glm::dvec3 readVec3(const ParseContext& ctx, const json& j, const std::string& path, VecKind kind);
json vecJson(const glm::vec3& v);
json vecJson(const glm::dvec3& v);

template <class E>
using EnumTable = std::vector<std::pair<std::string, E>>;

template <class E>
std::string enumNames(const EnumTable<E>& table) {
    std::string s;
    for (const auto& [name, value] : table) s += (s.empty() ? "" : ", ") + name;
    return s;
}

std::string unknownValue(const std::string& value, const std::vector<std::string>& names,
                         const std::string& expected);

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
    bool allowEmpty = true;                 // "" means "no file" (optional maps, no environment)
    bool allowBuiltin = false;              // "builtin:NAME" (procedural meshes)
    std::vector<std::string> extensions{};  // allowed extensions, lower case; empty: any
};

// A file key's value as written: its type, emptiness, "builtin:" and extension are checked
// here; whether the file exists is not (parsing never touches the filesystem).
std::string readAsset(const ParseContext& ctx, const json& j, const std::string& path,
                      const AssetRule& rule);
// The second step, after the whole document parsed (resolveObject below): `name` looked up
// in the scene's folder, then along DERMIS_ASSET_PATH; "" and "builtin:NAME" come back as
// they are. Not found: ctx.fail(path, "'NAME' not found (looked in: …)").
std::string resolveAssetName(const ParseContext& ctx, const std::string& path,
                             const std::string& name);

// ---------------------------------------------------------------------------------------
// The table machinery

struct WriteOptions {
    std::filesystem::path relativeTo;  // asset paths are written relative to this folder
};

std::string writeAsset(const std::string& stored, const WriteOptions& opts);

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
    // What a change to this key invalidates (dermis/scene/ChangeSet.h). Conservative by
    // default: anything not tagged otherwise reruns the view-independent passes.
    Invalidates invalidates = Invalidates::UvWork;
    // What differs from a to b under this key, given its tag: set by the factories (the
    // member compared; objects and arrays recurse). Without it the written values compare.
    std::function<Invalidates(const T& a, const T& b, Invalidates tag)> changes;
    // For keys that name files, or hold keys that do: looks the files up once the whole
    // document parsed (resolveAssetName), failing with this key's path.
    std::function<void(const ParseContext&, const std::string&, T&)> resolve;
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

// A field whose allowed values are fewer than its range's (msaa: powers of two): the text
// the docs and the viewer show instead of the range; the field's own check refuses the rest.
template <class T>
Field<T> withRange(std::string range, Field<T> f) {
    f.range = std::move(range);
    return f;
}

// A field with its invalidation tag: tagged(Invalidates::View, vec3("eye", ...)).
template <class T>
Field<T> tagged(Invalidates what, Field<T> f) {
    f.invalidates = what;
    return f;
}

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

// The asset step: every file key under `path` resolved (the fields' resolve functions).
template <class T>
void resolveObject(const ParseContext& ctx, const std::string& path, const Schema<T>& schema,
                   T& value) {
    for (const auto& f : schema.fields)
        if (f.resolve) f.resolve(ctx, joinKey(path, f.key), value);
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

// What differs from a to b under one key.
template <class T>
Invalidates fieldChanges(const Field<T>& f, const T& a, const T& b) {
    if (f.changes) return f.changes(a, b, f.invalidates);
    if (!f.write) return Invalidates::None;
    // A hand-written key without a comparison: its written values (an alias that is not
    // written back, such as specular.ior, holds nothing of its own).
    return f.write(a, {}) == f.write(b, {}) ? Invalidates::None : f.invalidates;
}

// What differs from a to b, key by key (scene::changesBetween walks the document with it).
template <class T>
Invalidates changesOf(const Schema<T>& schema, const T& a, const T& b) {
    Invalidates out = Invalidates::None;
    for (const auto& f : schema.fields) out |= fieldChanges(f, a, b);
    return out;
}

// The comparison of a key held in one member.
template <class T, class M>
std::function<Invalidates(const T&, const T&, Invalidates)> memberChanges(M T::*member) {
    return [member](const T& a, const T& b, Invalidates tag) {
        return a.*member == b.*member ? Invalidates::None : tag;
    };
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
    f.changes = memberChanges<T>(member);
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
    f.changes = memberChanges<T>(member);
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
    f.changes = memberChanges<T>(member);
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
    f.changes = memberChanges<T>(member);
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
    f.changes = memberChanges<T>(member);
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
    f.changes = memberChanges<T>(member);
    f.resolve = [member](const ParseContext& c, const std::string& p, T& o) {
        o.*member = resolveAssetName(c, p, o.*member);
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
    f.changes = [member, schema](const T& a, const T& b, Invalidates) {
        return changesOf(schema(), a.*member, b.*member);
    };
    f.resolve = [member, schema](const ParseContext& c, const std::string& p, T& o) {
        resolveObject(c, p, schema(), o.*member);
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
    f.changes = [member, schema](const T& a, const T& b, Invalidates tag) {
        const std::vector<U>& va = a.*member;
        const std::vector<U>& vb = b.*member;
        if (va.size() != vb.size()) return tag;
        Invalidates out = Invalidates::None;
        for (size_t i = 0; i < va.size(); ++i) out |= changesOf(schema(), va[i], vb[i]);
        return out;
    };
    f.resolve = [member, schema](const ParseContext& c, const std::string& p, T& o) {
        std::vector<U>& items = o.*member;
        for (size_t i = 0; i < items.size(); ++i)
            resolveObject(c, indexKey(p, i), schema(), items[i]);
    };
    return f;
}

}  // namespace dermis::scene_detail
