#pragma once
// `dermis view --script FILE.json`: steps the viewer replays in its window, one frame or
// more each, for tests and demos (docs/viewer.md §Scripts). No GL here: parsing only.
//
//   {"steps": [
//     {"set": ["render.view=diffuse", "lights[0].intensity=2"]},   // or one "k=v" string
//     {"orbit": {"frames": 30, "yaw_deg": 2, "pitch_deg": 0}},       // per frame
//     {"move_light": {"light": 0, "frames": 30, "yaw_deg": 2, "pitch_deg": 0}},
//     {"wait": 3},                                                   // frames
//     {"screenshot": "shot.png"},         // the rendered image, as `dermis render` writes it
//     {"window_screenshot": "ui.png"},    // the whole window, panels included
//     {"save_scene": "scene.json"},       // what `dermis render` reproduces
//     {"stats": "stats.json"},            // frames so far, GL errors, live GL objects
//     {"open": "head.glb"},               // as if the file were dropped on the window
//     {"gui": false},                     // hide (or show) the panels
//     {"vsync": false},
//     {"quit": true}]}
// Paths are relative to the working directory. The viewer quits after the last step.
#include <filesystem>
#include <string>
#include <vector>

namespace dermis::tools::viewer {

struct ScriptStep {
    enum class Kind {
        Set,
        Orbit,
        MoveLight,
        Wait,
        Screenshot,
        WindowScreenshot,
        SaveScene,
        Stats,
        Open,
        Gui,
        Vsync,
        Quit
    };
    Kind kind = Kind::Wait;
    std::vector<std::string> assignments;  // Set: `key.path=value`, as --set takes them
    int frames = 1;                        // Orbit, MoveLight, Wait
    int light = 0;                         // MoveLight
    float yawDeg = 0.0f, pitchDeg = 0.0f;  // Orbit, MoveLight: per frame
    std::string path;                      // Screenshot, WindowScreenshot, SaveScene, Stats, Open
    bool flag = true;                      // Gui, Vsync
    std::string label;                     // "steps[3] (orbit)", for messages and stats
};

// Throws dermis::Error "<file>: steps[i]: <problem>" for anything it does not understand.
std::vector<ScriptStep> loadScript(const std::filesystem::path& file);
std::vector<ScriptStep> parseScript(const std::string& text, const std::string& fileLabel);

}  // namespace dermis::tools::viewer
