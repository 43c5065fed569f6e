#pragma once
// Scene files (docs/scene-format.md, docs/scene-format.md): JSON in, a validated `Scene` out.
//
//   Scene s = loadScene("scenes/head.json", {"materials.skin.mix=1", "render.width=512"});
//
// The order is fixed: read the file, apply the `--set` overrides to the JSON, then parse
// and validate every key (so an override is checked exactly like the file), then, as a
// step of its own, resolve the asset files the keys name (parseSceneUnresolved and
// resolveSceneAssets below are the two steps apart). Every failure is a dermis::Error whose message
// is one line naming the file and the key path, e.g. "head.json: materials.skin.mix: must be in [0,
// 1], got 1.5".
//
// One table of keys (core/scene/keys/) drives parsing, validation, the "did you mean"
// suggestions, sceneToJson(), describeSceneKeys() and the key table in
// docs/scene-format.md (a unit test compares the two), so the words never drift.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dermis/scene/Limits.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis {

// The counts and sizes scene keys accept (kMaxSceneLights, kMaxProfileGaussians, ...) are
// in core/scene/Limits.h, shared with the shaders; the renderer checks the GL limits later.

// Reads, overrides, validates and resolves a scene file. Errors: "<file>: cannot open
// scene file", "<file>: not valid JSON: <parser message>", and the key errors above.
// `//` and `/* */` comments are allowed in scene files (they are stripped on read).
Scene loadScene(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// As loadScene, for a document already in memory. `sourceFile` names the document in
// messages and anchors relative asset paths; empty for built-in scenes (messages then
// say "built-in scene" and assets are searched along DERMIS_ASSET_PATH only).
Scene parseScene(const nlohmann::json& doc, const std::filesystem::path& sourceFile,
                 const std::vector<std::string>& overrides = {});

// The two steps of parseScene apart. parseSceneUnresolved reads and validates every key
// without touching the filesystem: file keys (objects[].mesh, the material maps,
// environment) keep their names as written, and scene.sourcePath is `sourceFile`.
// resolveSceneAssets then looks each file up as resolveAsset does, from the folder of
// scene.sourcePath; a missing one is "<file>: materials.skin.normal_map: 'n.png' not found
// (looked in: …)". parseScene(d, f, o) is parseSceneUnresolved(d, f, o), then
// resolveSceneAssets (with "(from --set …)" on a file an override named).
Scene parseSceneUnresolved(const nlohmann::json& doc, const std::filesystem::path& sourceFile,
                           const std::vector<std::string>& overrides = {});
void resolveSceneAssets(Scene& scene);

// As loadScene, for scene-file text already in memory (e.g. a scene compiled into the
// binary): comments allowed, duplicate keys refused, "<file>: not valid JSON: …".
Scene parseSceneText(const std::string& text, const std::filesystem::path& sourceFile,
                     const std::vector<std::string>& overrides = {});

// Applies one `key.path=value` assignment to `doc` (docs/scene-format.md `--set`):
//  - the value is parsed as JSON when it parses (numbers, true/false, [1,0,0], {...},
//    "quoted"), else it is taken as a string (`materials.skin.profile=none`);
//  - array elements are addressed by index, `lights.0.intensity=2` or `lights[0].intensity=2`;
//    index == size appends an element;
//  - missing intermediate objects are created (an array when the next segment is an index).
// Keys are not checked here: parsing afterwards names any unknown key by its path.
// `what` names the source in messages, e.g. "--set". Throws dermis::Error for an
// assignment without '=', an empty key segment, or a path through a non-container.
void applyOverride(nlohmann::json& doc, const std::string& assignment, const std::string& what);

// Finds an asset: an absolute path is used as it is; a relative one is looked up in
// `sceneDir` (skipped when empty), then in each folder of DERMIS_ASSET_PATH
// (colon-separated), first hit wins. "builtin:NAME" is returned unchanged (procedural
// meshes). Not found: Error "<what>: 'NAME' not found (looked in: <dirs>; set
// DERMIS_ASSET_PATH)". Returns an absolute, lexically normal path.
std::filesystem::path resolveAsset(const std::string& name, const std::filesystem::path& sceneDir,
                                   const std::string& what = {});

// The folders of DERMIS_ASSET_PATH, in order, empty entries dropped.
std::vector<std::filesystem::path> assetSearchPath();

// The scene as a complete scene-file document (every key, defaults included), such that
// parseScene(sceneToJson(s), file) == s. Asset paths are written as stored (absolute after
// loading), or, when `relativeTo` is given (the folder the file is saved in), as the
// first of these names that finds the same file from there: under that folder, else under a
// DERMIS_ASSET_PATH folder, else relative with ".." (docs/scene-format.md "Writing scenes
// back").
nlohmann::json sceneToJson(const Scene& scene, const std::filesystem::path& relativeTo = {});

// One documented key, e.g. {"materials.NAME.mix", "number", "—", "[0, 1]", "0.5",
// "technique §4.3", "pre-scatter exponent ..."}. Paths use `[]` for array elements and `NAME`
// for the user's material names.
struct SceneKeyDoc {
    std::string path;
    std::string type;
    std::string unit;
    std::string range;
    std::string defaultValue;     // "required", a value as JSON, or prose
    bool defaultIsValue = false;  // defaultValue is JSON (shown as code in the docs)
    std::string source;           // the technique section the key comes from, or "dermis"
    std::string meaning;
};

// Every key the parser accepts, in document order.
const std::vector<SceneKeyDoc>& sceneKeys();

enum class KeyListFormat { Text, Markdown };
// All keys as plain text (for `--help`) or as the Markdown table of docs/scene-format.md.
std::string describeSceneKeys(KeyListFormat format = KeyListFormat::Text);

}  // namespace dermis
