#pragma once
// The scene keys as ImGui widgets, generated from the key table (sceneKeys(): the table
// that also drives parsing, validation, --help and docs/scene-format.md). Each key's type
// picks the widget, its range bounds the drag, its unit, range, default, source and meaning
// make the tooltip. The editor edits the scene-file document (sceneToJson); the viewer
// parses it after an edit exactly as `dermis render` parses a file, so whatever the GUI
// can reach a scene file can say, and the parser's message is the GUI's error.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dermis/physics/GaussianSum.h"
#include "dermis/scene/SceneLoader.h"

namespace dermis::viewer {

// "materials.skin.specular.lobes[0].roughness" → "materials.NAME.specular.lobes[].roughness",
// the path the key table documents it under.
std::string keyPattern(const std::string& path);

// A profile as the scene file writes a custom one: {"gaussians": [{variance_mm2, weights}]}
// (also what `dermis fit --json` writes).
nlohmann::json profileToJson(const physics::GaussianSum& sum);

class SceneEditor {
public:
    SceneEditor();
    // Draws a widget for every key `doc` holds, in the table's order. Returns true when the
    // user changed `doc` (a drag each frame, text and integers once committed).
    bool draw(nlohmann::json& doc);
    // The key table's entry for a pattern (keyPattern), or null.
    const SceneKeyDoc* find(const std::string& pattern) const;

private:
    bool drawObject(nlohmann::json& obj, const std::string& pattern, const std::string& path);
    bool drawValue(nlohmann::json& value, const SceneKeyDoc& key, const std::string& name,
                   const std::string& path);
    std::map<std::string, const SceneKeyDoc*> mByPattern;
    std::map<std::string, std::vector<const SceneKeyDoc*>> mChildren;  // by parent pattern
    // An integer being dragged, by path: the document is rebuilt every frame and the value
    // is applied only on release, so the drag must carry its own value between frames.
    std::map<std::string, int> mDraggedInt;
    float mLabelColumnPx = 0.0f;  // the widest key name, in pixels (measured on first draw)
};

}  // namespace dermis::viewer
