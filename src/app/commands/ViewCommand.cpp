// dermis view: the interactive viewer (docs/viewer.md); --script replays steps in the
// window for tests and demos.
#include <memory>

#include "AppScene.h"
#include "Commands.h"
#include "dermis/base/Error.h"
#ifdef DERMIS_HAVE_VIEWER
#include "viewer/Viewer.h"
#endif

namespace dermis::app {

namespace {
struct ViewOptions {
    std::string scene;
    std::vector<std::string> overrides;
    std::string script;
    int width = 1280, height = 800;
    bool noVsync = false;
};
}  // namespace

void registerViewCommand(CLI::App& root, CommandAction& action) {
    auto opts = std::make_shared<ViewOptions>();
    CLI::App* cmd = root.add_subcommand(
        "view",
        "Open the interactive viewer (GLFW + Dear ImGui): the scene rendered at the window's\n"
        "size under panels that edit every scene key (generated from the key table), switch\n"
        "to any intermediate (diffuse, specular, r/g/b, irradiance, stretch, blur:K,\n"
        "transmission, thickness) with a value probe under the cursor, show per-pass timings\n"
        "and the profile, and open, save and screenshot files. Without SCENE, opens the\n"
        "default scene as render does. Mouse: left drag orbits, middle (or shift + left)\n"
        "pans, wheel zooms, right drag turns the selected light; F1 lists the shortcuts.\n"
        "Drop a scene, mesh or .hdr/.exr on the window to open it. Needs a display (DISPLAY or\n"
        "Xvfb: xvfb-run -a dermis view --script FILE.json). See docs/viewer.md.");
    cmd->add_option("scene", opts->scene, "Scene file (JSON, docs/scene-format.md)");
    addSetOption(cmd, opts->overrides);
    cmd->add_option("--script", opts->script,
                    "Replay the steps of FILE.json in the window, then quit (set, orbit,\n"
                    "move_light, wait, screenshot, window_screenshot, save_scene, stats, open,\n"
                    "gui, vsync, quit; docs/viewer.md §Scripts). Vsync starts off.");
    cmd->add_option("--width", opts->width,
                    "Window width in pixels; the image renders at the window's size "
                    "(render.width follows it)")
        ->check(CLI::Range(16, 16384));
    cmd->add_option("--height", opts->height, "Window height in pixels")
        ->check(CLI::Range(16, 16384));
    cmd->add_flag("--no-vsync", opts->noVsync, "Start with vsync off (V toggles it)");
    cmd->callback([&action, opts] {
        action = [opts] {
#ifdef DERMIS_HAVE_VIEWER
            viewer::ViewerOptions o;
            o.scene = opts->scene;
            o.overrides = opts->overrides;
            o.script = opts->script;
            o.windowWidth = opts->width;
            o.windowHeight = opts->height;
            o.vsync = !opts->noVsync && opts->script.empty();
            return viewer::runViewer(o);
#else
            throw Error(
                "dermis view: this build has no viewer (configured with "
                "-DDERMIS_BUILD_VIEWER=OFF)");
            return 1;
#endif
        };
    });
}

}  // namespace dermis::app
