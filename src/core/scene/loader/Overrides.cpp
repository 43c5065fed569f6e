// The --set overrides (docs/scene-format.md `--set`): a key.path=value assignment applied to
// the scene document before it is parsed.
#include "loader/Overrides.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "dermis/base/Error.h"
#include "dermis/base/JsonDepth.h"
#include "dermis/scene/SceneLoader.h"
#include "schema/ParseContext.h"

namespace dermis {

using json = nlohmann::json;

namespace scene_detail {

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

std::string applyOverrideTracked(json& doc, const std::string& assignment,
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
    // Nesting beyond base::kMaxJsonDepth is an error, not a string; so is a number that
    // overflows a double (1e999), reported once the key path is known.
    json value;
    std::string overflow;
    const std::string label = fmt::format("{}: {}", what, quoted(assignment));
    try {
        value = base::parseJsonBounded(text, label);
    } catch (const json::out_of_range&) {
        // "[json.exception.out_of_range.406] number overflow parsing '1e999'": JSON with a
        // number too large for a double, if the text parses once each such number is
        // replaced by 0 ("1e999x" does not: it is a string).
        std::string probe = text;
        for (;;) {
            try {
                base::parseJsonBounded(probe, label);
                break;
            } catch (const json::out_of_range& e) {
                std::string token = e.what();
                const size_t open = token.find('\''), close = token.rfind('\'');
                if (open == std::string::npos || close <= open) break;
                token = token.substr(open + 1, close - open - 1);
                const size_t at = probe.find(token);
                if (token.empty() || at == std::string::npos) break;
                if (overflow.empty()) overflow = scene_detail::quoted(token);
                // The (count, char) form: GCC 12 at -O2 warns (-Wrestrict, a false positive)
                // on replace(at, n, "0") once this function is no longer file-local.
                probe.replace(at, token.size(), 1, '0');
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

}  // namespace scene_detail

void applyOverride(json& doc, const std::string& assignment, const std::string& what) {
    scene_detail::applyOverrideTracked(doc, assignment, what);
}

}  // namespace dermis
