// The asset search (docs/scene-format.md): a scene's file names looked up in the scene's
// folder and along DERMIS_ASSET_PATH, and the message when a file is not found.
#include "assets/AssetSearch.h"

#include <fmt/format.h>

#include <cstdlib>
#include <sstream>

#include "dermis/base/Error.h"
#include "dermis/scene/SceneLoader.h"

namespace dermis {

namespace fs = std::filesystem;

namespace scene_detail {

static bool isRegularFile(const fs::path& p) {
    std::error_code ec;  // an unreadable folder on the way is "not found", not a crash
    return fs::is_regular_file(p, ec);
}

fs::path absoluteNormal(const fs::path& p) {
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

}  // namespace dermis
