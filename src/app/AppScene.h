#pragma once
// Scene loading shared by render, bench and view: a scene file with --set overrides,
// or the built-in default (the head when its assets are found, else a procedural scene).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis::app {

struct LoadedScene {
    Scene scene;
    std::string description;  // e.g. "scenes/head.json" or "built-in head (Lee Perry-Smith)"
    std::string sourceName;   // for messages: the file as given, or "built-in scene"
};

// Empty `file`: the built-in default, announced on stderr. When DERMIS_ASSET_PATH is
// unset, the checkout's assets/ (scripts/fetch-assets) and ../shared/assets are searched.
LoadedScene loadCommandScene(const std::string& file, const std::vector<std::string>& overrides);
// The same without the warning for a --set of a material no object uses (the gallery's own
// per-panel sets).
LoadedScene loadCommandSceneQuietly(const std::string& file,
                                    const std::vector<std::string>& overrides);

// Runs `f`; a dermis::Error from it is rethrown prefixed with the scene's name (the file,
// or "built-in scene"), so errors the renderer finds in scene values name the scene.
template <typename F>
auto withSceneContext(const LoadedScene& loaded, F&& f) -> decltype(f());

// Adds the --set option (repeatable) to a command.
void addSetOption(CLI::App* cmd, std::vector<std::string>& overrides);
// Adds --width and --height (1 to 16384 pixels, overriding render.width / render.height), as
// render, bench and reference take them; 0 (not given) keeps the scene's.
void addOutputSizeOptions(CLI::App* cmd, int& width, int& height);
// The --set assignments those options stand for, appended to `overrides`.
void appendOutputSizeOverrides(int width, int height, std::vector<std::string>& overrides);

// A check for number options: a finite number (CLI::Range and CLI::NonNegativeNumber let
// "nan" through, and "1e999" reads as infinity). Combine with a range: ->check(finiteNumber())
// ->check(CLI::Range(a, b)).
CLI::Validator finiteNumber();

template <typename F>
auto withSceneContext(const LoadedScene& loaded, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const Error& e) {
        throw Error("{}: {}", loaded.sourceName, e.what());
    }
}

}  // namespace dermis::app
