// Scene files: reading and parsing (docs/scene-format.md). The --set overrides are in
// Overrides.cpp, the asset search in AssetSearch.cpp, and the keys themselves, their checks
// and their documentation in keys/ (the machinery in schema/) and KeyDocs.cpp.
#include "dermis/scene/SceneLoader.h"

#include <fmt/format.h>

#include <set>

#include "assets/AssetSearch.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/base/JsonDepth.h"
#include "dermis/base/MessageText.h"
#include "keys/SceneKeys.h"
#include "loader/Overrides.h"

namespace dermis {

using json = nlohmann::json;
namespace fs = std::filesystem;

namespace scene_detail {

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

namespace {

scene_detail::ParseContext contextFor(const fs::path& sourceFile) {
    scene_detail::ParseContext ctx;
    ctx.fileLabel = sourceFile.empty() ? "built-in scene" : sourceFile.string();
    if (!sourceFile.empty()) ctx.sceneDir = scene_detail::absoluteNormal(sourceFile).parent_path();
    return ctx;
}

enum class Assets { Resolve, AsWritten };

Scene parse(const json& doc, const fs::path& sourceFile, const std::vector<std::string>& overrides,
            Assets assets) {
    scene_detail::ParseContext ctx = contextFor(sourceFile);
    try {
        json d = doc;
        for (const auto& o : overrides)
            ctx.overrides.emplace_back(scene_detail::applyOverrideTracked(d, o, "--set"), o);
        Scene scene = scene_detail::readScene(d, ctx);
        scene.sourcePath = sourceFile;
        // The second step: the files, once every key is known to be well formed.
        if (assets == Assets::Resolve) scene_detail::resolveScene(ctx, scene);
        return scene;
    } catch (const json::exception& e) {
        // The readers check types before they convert, so this is a bug; still a message,
        // not a crash.
        throw Error("{}: {}", ctx.fileLabel, e.what());
    } catch (const fs::filesystem_error& e) {
        throw Error("{}: {}", ctx.fileLabel, e.what());
    }
}

}  // namespace

Scene parseScene(const json& doc, const fs::path& sourceFile,
                 const std::vector<std::string>& overrides) {
    return parse(doc, sourceFile, overrides, Assets::Resolve);
}

Scene parseSceneUnresolved(const json& doc, const fs::path& sourceFile,
                           const std::vector<std::string>& overrides) {
    return parse(doc, sourceFile, overrides, Assets::AsWritten);
}

void resolveSceneAssets(Scene& scene) {
    const scene_detail::ParseContext ctx = contextFor(scene.sourcePath);
    try {
        scene_detail::resolveScene(ctx, scene);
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
                base::checkJsonDepth(depth, e, label);  // before the level is built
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
        throw Error("{}: not valid JSON: {}", label, base::oneLineText(msg, 300));
    }
    if (!dup.duplicate.empty()) throw Error("{}: {}: duplicate key", label, dup.duplicate);
    return parseScene(doc, sourceFile, overrides);
}

Scene loadScene(const fs::path& file, const std::vector<std::string>& overrides) {
    // A regular file of at most base::kMaxDocumentFileBytes: /dev/zero or a FIFO is refused
    // before it is read, not read until memory runs out.
    std::vector<uint8_t> bytes;
    try {
        bytes = base::readFileBytes(file, base::kMaxDocumentFileBytes);
    } catch (const Error&) {
        std::error_code ec;
        const fs::file_status st = fs::status(file, ec);
        if (!fs::exists(st) || fs::is_directory(st))
            throw Error("{}: cannot open scene file", base::displayPath(file));
        throw;
    }
    return parseSceneText(std::string(bytes.begin(), bytes.end()), file, overrides);
}

json sceneToJson(const Scene& scene, const fs::path& relativeTo) {
    return scene_detail::writeScene(
        scene, relativeTo.empty() ? fs::path{} : scene_detail::absoluteNormal(relativeTo));
}

}  // namespace dermis
