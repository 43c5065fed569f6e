// Scene files: reading, --set overrides and the asset search (docs/scene-format.md). The keys
// themselves, their checks and their documentation are in SceneKeys.cpp.
#include "core/scene/SceneLoader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/io/Image.h"
#include "core/io/JsonDepth.h"
#include "core/io/MessageText.h"
#include "core/physics/Error.h"
#include "core/scene/SceneKeys.h"

namespace dermis {

using json = nlohmann::json;
namespace fs = std::filesystem;

namespace scene_detail {

static bool isRegularFile(const fs::path& p) {
    std::error_code ec;  // an unreadable folder on the way is "not found", not a crash
    return fs::is_regular_file(p, ec);
}

static fs::path absoluteNormal(const fs::path& p) {
    std::error_code ec;
    const fs::path abs = fs::absolute(p, ec);
    return (ec ? p : abs).lexically_normal();
}

std::optional<fs::path> findAsset(const std::string& name, const fs::path& sceneDir,
                                  std::vector<fs::path>& looked) {
    looked.clear();
    const fs::path p(name);
    if (p.is_absolute())
        return isRegularFile(p) ? std::optional(p.lexically_normal()) : std::nullopt;
    if (!sceneDir.empty()) {
        looked.push_back(sceneDir);
        if (isRegularFile(sceneDir / p)) return absoluteNormal(sceneDir / p);
    }
    for (const auto& dir : assetSearchPath()) {
        looked.push_back(dir);
        if (isRegularFile(dir / p)) return absoluteNormal(dir / p);
    }
    return std::nullopt;
}

// File names are quoted whole (never shortened: the message must name the file), on one line.
std::string quotedPath(std::string name) {
    for (auto& c : name)
        if (c == '\n' || c == '\r') c = ' ';
    return "'" + name + "'";
}

// What a path that exists but is no regular file is ("a directory", "a device", ...), or "".
static std::string notRegularKind(const fs::path& p) {
    std::error_code ec;
    const fs::file_status st = fs::status(p, ec);  // follows symlinks, as opening would
    if (ec || !fs::exists(st)) return "";
    switch (st.type()) {
        case fs::file_type::directory:
            return "a directory";
        case fs::file_type::character:
        case fs::file_type::block:
            return "a device";
        case fs::file_type::fifo:
            return "a pipe";
        case fs::file_type::socket:
            return "a socket";
        default:
            return "a special file";
    }
}

std::string assetNotFoundMessage(const std::string& name, const std::vector<fs::path>& looked) {
    // A name that exists but cannot be an asset (a symlink to /dev/zero, a folder) is
    // reported as what it is, not as missing.
    const fs::path p(name);
    for (const fs::path& candidate : p.is_absolute() ? std::vector<fs::path>{p} : [&] {
             std::vector<fs::path> c;
             for (const auto& d : looked) c.push_back(d / p);
             return c;
         }()) {
        const std::string kind = notRegularKind(candidate);
        if (!kind.empty())
            return fmt::format("{} is {}, not a regular file",
                               quotedPath(candidate.lexically_normal().string()), kind);
    }
    if (p.is_absolute()) return fmt::format("{} not found", quotedPath(name));
    if (looked.empty())
        return fmt::format(
            "{} not found (no scene folder and DERMIS_ASSET_PATH is empty; set "
            "DERMIS_ASSET_PATH)",
            quotedPath(name));
    std::string dirs;
    for (const auto& d : looked) dirs += (dirs.empty() ? "" : ", ") + d.string();
    return fmt::format("{} not found (looked in: {}; set DERMIS_ASSET_PATH)", quotedPath(name),
                       dirs);
}

// "lights[0].color" or "lights.0.color" → {"lights", "0", "color"}.
static std::vector<std::string> splitKeyPath(const std::string& key, const std::string& what,
                                             const std::string& assignment) {
    std::vector<std::string> segments;
    std::string cur;
    auto bad = [&](const char* why) { throw Error("{}: {}: {}", what, quoted(assignment), why); };
    for (size_t i = 0; i <= key.size(); ++i) {
        const char c = i < key.size() ? key[i] : '.';
        if (c == '.') {
            // "a..b", ".a" and "a." are typos; in "a[0].b" the index is already pushed.
            if (cur.empty()) {
                const bool afterIndex = i > 0 && key[i - 1] == ']';
                const bool trailingDot = i + 1 == key.size();
                if (!afterIndex || trailingDot) bad("empty key in the path");
            }
            if (!cur.empty()) segments.push_back(cur);
            cur.clear();
        } else if (c == '[') {
            const size_t close = key.find(']', i);
            if (close == std::string::npos || close == i + 1) bad("'[' without an index and ']'");
            if (!cur.empty())
                segments.push_back(cur);
            else if (segments.empty())
                bad("an index needs a key before it");
            cur.clear();
            segments.push_back(key.substr(i + 1, close - i - 1));
            i = close;
            if (i + 1 < key.size() && key[i + 1] != '.' && key[i + 1] != '[')
                bad("expected '.' after ']'");
        } else {
            cur += c;
        }
    }
    return segments;
}

static bool isIndex(const std::string& s) {
    return !s.empty() && s.size() <= 9 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF), what
// the JSON parser demands of a scene file and what nlohmann::json::dump() needs to write it.
static bool isValidUtf8(const std::string& text) {
    size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        size_t n = 0;
        unsigned char lo = 0x80, hi = 0xbf;  // the range of the second byte
        if (c < 0x80) {
            ++i;
            continue;
        } else if (c >= 0xc2 && c <= 0xdf) {
            n = 1;
        } else if (c >= 0xe0 && c <= 0xef) {
            n = 2;
            if (c == 0xe0) lo = 0xa0;
            if (c == 0xed) hi = 0x9f;
        } else if (c >= 0xf0 && c <= 0xf4) {
            n = 3;
            if (c == 0xf0) lo = 0x90;
            if (c == 0xf4) hi = 0x8f;
        } else {
            return false;
        }
        if (text.size() - i <= n) return false;
        for (size_t k = 1; k <= n; ++k) {
            const auto b = static_cast<unsigned char>(text[i + k]);
            if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xbf)) return false;
        }
        i += n + 1;
    }
    return true;
}

// applyOverride, returning the key path as messages write it ("lights[0].intensity").
static std::string applyOverrideTracked(json& doc, const std::string& assignment,
                                        const std::string& what) {
    // A value taken as text must be as valid as a scene file's strings (fuzzing found
    // `--set objects.0.mesh=<invalid UTF-8>` accepted, and sceneToJson(...).dump() throwing).
    if (!isValidUtf8(assignment))
        throw Error("{}: {}: not valid UTF-8 text", what, quoted(assignment));
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos)
        throw Error("{}: {}: expected key.path=value", what, quoted(assignment));
    const std::string key = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    if (key.empty()) throw Error("{}: {}: empty key before '='", what, quoted(assignment));
    const auto segments = splitKeyPath(key, what, assignment);

    // JSON if it parses, else the text itself: `profile=none` needs no shell quoting.
    // Nesting beyond io::kMaxJsonDepth is an error, not a string; so is a number that
    // overflows a double (1e999), reported once the key path is known.
    json value;
    std::string overflow;
    const std::string label = fmt::format("{}: {}", what, quoted(assignment));
    try {
        value = io::parseJsonBounded(text, label);
    } catch (const json::out_of_range&) {
        // "[json.exception.out_of_range.406] number overflow parsing '1e999'": JSON with a
        // number too large for a double, if the text parses once each such number is
        // replaced by 0 ("1e999x" does not: it is a string).
        std::string probe = text;
        for (;;) {
            try {
                io::parseJsonBounded(probe, label);
                break;
            } catch (const json::out_of_range& e) {
                std::string token = e.what();
                const size_t open = token.find('\''), close = token.rfind('\'');
                if (open == std::string::npos || close <= open) break;
                token = token.substr(open + 1, close - open - 1);
                const size_t at = probe.find(token);
                if (token.empty() || at == std::string::npos) break;
                if (overflow.empty()) overflow = scene_detail::quoted(token);
                probe.replace(at, token.size(), "0");
            } catch (const json::exception&) {
                overflow.clear();
                break;
            }
        }
        if (overflow.empty()) value = text;
    } catch (const json::exception&) {
        value = text;
    }

    json* cur = &doc;
    std::string path;
    for (const auto& seg : segments) {
        // Missing containers are created: an array when the segment is an index.
        if (cur->is_null()) *cur = isIndex(seg) ? json::array() : json::object();
        if (cur->is_object()) {
            path = joinKey(path, seg);
            cur = &(*cur)[seg];
        } else if (cur->is_array()) {
            if (!isIndex(seg))
                throw Error("{}: {}: {} is an array; address its elements by index, e.g. {}", what,
                            quoted(assignment), path.empty() ? "the document" : path,
                            path.empty() ? "0" : path + ".0");
            const size_t index = std::stoul(seg);
            if (index > cur->size())
                throw Error("{}: {}: {} has {} element{}; index {} would leave a gap", what,
                            quoted(assignment), path, cur->size(), cur->size() == 1 ? "" : "s",
                            index);
            if (index == cur->size()) cur->push_back(nullptr);
            path = indexKey(path, index);
            cur = &(*cur)[index];
        } else {
            throw Error("{}: {}: {} is a {}, so it has no key '{}'", what, quoted(assignment),
                        path.empty() ? "the document" : path, describeJson(*cur), seg);
        }
    }
    if (!overflow.empty())
        throw Error("{}: {}: {}: number {} is out of range (it overflows a double, |x| > {:g})",
                    what, quoted(assignment), path.empty() ? "the document" : path, overflow,
                    std::numeric_limits<double>::max());
    *cur = std::move(value);
    return path;
}

// Finds the first duplicate key while parsing: JSON allows them and the parser keeps the
// last, which would silently drop the first.
struct DuplicateKeyFinder {
    struct Frame {
        bool isArray = false;
        size_t index = 0;
        std::string path, key;
        std::set<std::string> keys;
    };
    std::vector<Frame> stack;
    std::string duplicate;

    std::string childPath() const {
        if (stack.empty()) return {};
        const Frame& f = stack.back();
        return f.isArray ? indexKey(f.path, f.index) : joinKey(f.path, f.key);
    }
    void endValue() {
        if (!stack.empty() && stack.back().isArray) ++stack.back().index;
    }
    bool event(json::parse_event_t e, const json& parsed) {
        switch (e) {
            case json::parse_event_t::object_start:
            case json::parse_event_t::array_start: {
                Frame f;
                f.isArray = e == json::parse_event_t::array_start;
                f.path = childPath();
                stack.push_back(std::move(f));
                break;
            }
            case json::parse_event_t::key: {
                Frame& f = stack.back();
                f.key = parsed.get<std::string>();
                if (!f.keys.insert(f.key).second && duplicate.empty())
                    duplicate = joinKey(f.path, f.key);
                break;
            }
            case json::parse_event_t::object_end:
            case json::parse_event_t::array_end:
                if (!stack.empty()) stack.pop_back();
                endValue();
                break;
            case json::parse_event_t::value:
                endValue();
                break;
        }
        return true;
    }
};

}  // namespace scene_detail

std::vector<fs::path> assetSearchPath() {
    std::vector<fs::path> dirs;
    const char* env = std::getenv("DERMIS_ASSET_PATH");
    if (!env) return dirs;
    std::stringstream ss(env);
    std::string dir;
    while (std::getline(ss, dir, ':'))
        if (!dir.empty()) dirs.push_back(scene_detail::absoluteNormal(dir));
    return dirs;
}

fs::path resolveAsset(const std::string& name, const fs::path& sceneDir, const std::string& what) {
    const std::string prefix = what.empty() ? "" : what + ": ";
    if (name.starts_with("builtin:")) return name;
    if (name.empty()) throw Error("{}expected a file name, got an empty string", prefix);
    std::vector<fs::path> looked;
    const fs::path dir = sceneDir.empty() ? fs::path{} : scene_detail::absoluteNormal(sceneDir);
    if (auto found = scene_detail::findAsset(name, dir, looked)) return *found;
    throw Error("{}{}", prefix, scene_detail::assetNotFoundMessage(name, looked));
}

void applyOverride(json& doc, const std::string& assignment, const std::string& what) {
    scene_detail::applyOverrideTracked(doc, assignment, what);
}

Scene parseScene(const json& doc, const fs::path& sourceFile,
                 const std::vector<std::string>& overrides) {
    scene_detail::ParseContext ctx;
    ctx.fileLabel = sourceFile.empty() ? "built-in scene" : sourceFile.string();
    if (!sourceFile.empty()) ctx.sceneDir = scene_detail::absoluteNormal(sourceFile).parent_path();
    try {
        json d = doc;
        for (const auto& o : overrides)
            ctx.overrides.emplace_back(scene_detail::applyOverrideTracked(d, o, "--set"), o);
        Scene scene = scene_detail::readScene(d, ctx);
        scene.sourcePath = sourceFile;
        return scene;
    } catch (const json::exception& e) {
        // The readers check types before they convert, so this is a bug; still a message,
        // not a crash.
        throw Error("{}: {}", ctx.fileLabel, e.what());
    } catch (const fs::filesystem_error& e) {
        throw Error("{}: {}", ctx.fileLabel, e.what());
    }
}

Scene parseSceneText(const std::string& text, const fs::path& sourceFile,
                     const std::vector<std::string>& overrides) {
    const std::string label = sourceFile.empty() ? "built-in scene" : sourceFile.string();
    scene_detail::DuplicateKeyFinder dup;
    json doc;
    try {
        doc = json::parse(
            text,
            [&dup, &label](int depth, json::parse_event_t e, json& parsed) {
                io::checkJsonDepth(depth, e, label);  // before the level is built
                return dup.event(e, parsed);
            },
            /*allow_exceptions=*/true, /*ignore_comments=*/true);
    } catch (const json::exception& e) {
        // "[json.exception.parse_error.101] parse error at line 3, column 5: …" without the tag.
        std::string msg = e.what();
        if (const size_t tag = msg.find("] ");
            msg.starts_with("[json.exception") && tag != std::string::npos)
            msg = msg.substr(tag + 2);
        for (char& c : msg)
            if (c == '\n' || c == '\r') c = ' ';
        // The parser quotes the token it stopped at whole: clip a 1 MB number.
        throw Error("{}: not valid JSON: {}", label, io::oneLineText(msg, 300));
    }
    if (!dup.duplicate.empty()) throw Error("{}: {}: duplicate key", label, dup.duplicate);
    return parseScene(doc, sourceFile, overrides);
}

Scene loadScene(const fs::path& file, const std::vector<std::string>& overrides) {
    // A regular file of at most io::kMaxDocumentFileBytes: /dev/zero or a FIFO is refused
    // before it is read, not read until memory runs out.
    std::vector<uint8_t> bytes;
    try {
        bytes = io::readFileBytes(file, io::kMaxDocumentFileBytes);
    } catch (const Error&) {
        std::error_code ec;
        const fs::file_status st = fs::status(file, ec);
        if (!fs::exists(st) || fs::is_directory(st))
            throw Error("{}: cannot open scene file", io::displayPath(file));
        throw;
    }
    return parseSceneText(std::string(bytes.begin(), bytes.end()), file, overrides);
}

json sceneToJson(const Scene& scene, const fs::path& relativeTo) {
    return scene_detail::writeScene(
        scene, relativeTo.empty() ? fs::path{} : scene_detail::absoluteNormal(relativeTo));
}

}  // namespace dermis
