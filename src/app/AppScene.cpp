#include "AppScene.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "DefaultScenes.h"  // generated: kHeadSceneJson (scenes/head.json)
#include "dermis/base/Error.h"
#include "dermis/base/MessageText.h"
#include "dermis/scene/SceneLoader.h"

namespace dermis::app {

namespace {
void ensureAssetPath() {
    if (std::getenv("DERMIS_ASSET_PATH")) return;
    const std::filesystem::path src = DERMIS_SOURCE_DIR;
    const std::string fallback =
        (src / "assets").string() + ":" + (src / ".." / "shared" / "assets").string();
    setenv("DERMIS_ASSET_PATH", fallback.c_str(), 0);
}
}  // namespace

void addSetOption(CLI::App* cmd, std::vector<std::string>& overrides) {
    cmd->add_option(
           "--set", overrides,
           "Override a scene key, KEY.PATH=VALUE (repeatable), e.g. --set materials.skin.mix=1 "
           "--set render.irradiance_size=512 --set lights.0.intensity=2; see docs/scene-format.md")
        ->take_all()
        ->allow_extra_args(false);
}

void addOutputSizeOptions(CLI::App* cmd, int& width, int& height) {
    cmd->add_option("--width", width, "Output width in pixels (overrides render.width)")
        ->check(CLI::Range(1, 16384));
    cmd->add_option("--height", height, "Output height in pixels (overrides render.height)")
        ->check(CLI::Range(1, 16384));
}

void appendOutputSizeOverrides(int width, int height, std::vector<std::string>& overrides) {
    if (width > 0) overrides.push_back("render.width=" + std::to_string(width));
    if (height > 0) overrides.push_back("render.height=" + std::to_string(height));
}

CLI::Validator finiteNumber() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            double v = 0.0;
            if (!CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a number";
            if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
            return {};
        },
        "FINITE");
}

namespace {

// A --set of materials.NAME.… that no object uses changes nothing in the image: say so
// (the ogre's material is "ogre", not "skin"), naming the materials the objects use.
void warnUnusedMaterialOverrides(const Scene& scene, const std::vector<std::string>& overrides) {
    std::set<std::string> used;
    for (const ObjectDesc& o : scene.objects) used.insert(o.material);
    for (const std::string& ov : overrides) {
        const size_t eq = ov.find('=');
        const std::string key = ov.substr(0, eq);
        if (key.rfind("materials.", 0) != 0) continue;
        const size_t end = key.find_first_of(".[", 10);
        const std::string name = key.substr(10, end == std::string::npos ? end : end - 10);
        if (name.empty() || used.count(name)) continue;
        std::string names;
        for (const std::string& u : used) names += (names.empty() ? "'" : ", '") + u + "'";
        std::fprintf(stderr, "dermis: warning: --set %s: no object uses material '%s' (%s)\n",
                     base::oneLineText(ov, 200).c_str(), base::oneLineText(name, 80).c_str(),
                     used.empty() ? "the scene has no objects"
                                  : ("the objects use " + base::oneLineText(names, 200)).c_str());
    }
}

}  // namespace

LoadedScene loadCommandScene(const std::string& file, const std::vector<std::string>& overrides) {
    LoadedScene out = loadCommandSceneQuietly(file, overrides);
    warnUnusedMaterialOverrides(out.scene, overrides);
    return out;
}

LoadedScene loadCommandSceneQuietly(const std::string& file,
                                    const std::vector<std::string>& overrides) {
    ensureAssetPath();
    LoadedScene out;
    if (!file.empty()) {
        out.scene = loadScene(file, overrides);
        out.description = file;
        out.sourceName = file;
        return out;
    }
    out.sourceName = "built-in scene";
    bool haveHead = true;
    try {
        resolveAsset("lee-perry-smith/LeePerrySmith.glb", {}, "default scene");
    } catch (const Error&) {
        haveHead = false;
    }
    if (haveHead) {
        // Relative paths in the built-in head scene (its baked AO map) resolve as if it
        // were scenes/head.json in the source tree; a binary away from the tree without
        // that map renders the head without AO rather than failing.
        const std::filesystem::path sceneFile =
            std::filesystem::path(DERMIS_SOURCE_DIR) / "scenes" / "head.json";
        nlohmann::json doc = nlohmann::json::parse(kHeadSceneJson, nullptr, true, true);
        auto& skin = doc["materials"]["skin"];
        if (skin.contains("ao_map") &&
            !std::filesystem::exists(sceneFile.parent_path() / skin["ao_map"].get<std::string>())) {
            std::fprintf(stderr,
                         "dermis: the head's baked AO map is not beside this build's sources; "
                         "rendering without it\n");
            skin.erase("ao_map");
        }
        out.scene = parseScene(doc, sceneFile, overrides);
        out.description = "built-in head scene (Lee Perry-Smith, scenes/head.json)";
    } else {
        out.scene = parseScene(nlohmann::json::parse(kProceduralSceneJson, nullptr, true, true), {},
                               overrides);
        out.description = "built-in procedural scene (head assets not found on DERMIS_ASSET_PATH)";
    }
    std::fprintf(stderr, "dermis: no scene given; using the %s\n", out.description.c_str());
    return out;
}

}  // namespace dermis::app
