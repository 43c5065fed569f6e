#pragma once
// Internal to dermis_scene: where a document came from (ParseContext) and the key paths and
// value names messages use; shared by the key table, the --set overrides and SceneLoader.cpp.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace dermis::scene_detail {

// Where a document came from, for messages and relative asset paths.
struct ParseContext {
    std::string fileLabel;           // "scenes/head.json", or "built-in scene"
    std::filesystem::path sceneDir;  // absolute folder of the scene file; empty: none
    // (key path as messages write it, the --set assignment), in the order applied; an
    // error at or under such a path says "(from --set …)".
    std::vector<std::pair<std::string, std::string>> overrides;

    // Throws dermis::Error "<file>: <keyPath>: <message>", made one line.
    [[noreturn]] void fail(const std::string& keyPath, const std::string& message) const;
};

// Key paths as messages write them: "render.width", "lights[0].color".
std::string joinKey(const std::string& path, const std::string& key);
std::string indexKey(const std::string& path, size_t index);
// The JSON type of `j` as messages name it: "string", "number", "an array of 2 elements".
std::string describeJson(const nlohmann::json& j);
// 'text' for messages: control characters escaped, long strings shortened.
std::string quoted(const std::string& text);

}  // namespace dermis::scene_detail
