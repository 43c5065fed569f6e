#pragma once
// Internal to the viewer: the edits its parts apply (the panels, the input, the script).
// Every edit goes through the scene-file document (ViewerState::doc), parsed as `dermis
// render` parses a file; files are opened, reloaded and saved; errors are reported in the
// GUI and on stderr.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dermis::viewer::detail {

struct ViewerState;

// Shows `message` in the Error window, keeps it for the stats (the last 20) and prints it.
void reportError(ViewerState& state, const std::string& message);
// The renderer's scene as the editor's document, its file names as the scene file would
// write them (relative to its folder or to DERMIS_ASSET_PATH; absolute without a file).
nlohmann::json sceneDocument(const ViewerState& state);
// Parses the document and hands the scene to the renderer; on an error reports it (naming
// `what`) and returns false, the previous scene still rendering. With fatalInScript, a
// script's run throws the message instead (printed once, by the caller's caller: exit 1).
bool applyDoc(ViewerState& state, const std::string& what, bool fatalInScript = false);
// A `key.path=value` assignment, as --set takes it (a script's "set" step).
void setKey(ViewerState& state, const std::string& assignment);
// The image renders at the window's size: an edited render.width/height resizes the
// window. ForTheResize waits for the framebuffer to take the size (a script's steps after
// it must see it) and reports, naming `what`, when the window manager refuses it; the
// panel does not wait (the next frames follow the window).
enum class Wait { No, ForTheResize };
void resizeWindowTo(ViewerState& state, int width, int height, Wait wait, const std::string& what);
void setView(ViewerState& state, const std::string& view);
void loadSceneFile(ViewerState& state, const std::filesystem::path& file,
                   const std::vector<std::string>& overrides);
void openFile(ViewerState& state, const std::string& path);
void saveScene(ViewerState& state, const std::filesystem::path& file);
// Renders at the framebuffer's size (UV-space views square).
void fitRenderSize(ViewerState& state, int fbWidth, int fbHeight);
// Reloads the scene file when it changed on disk (checked every 500 ms).
void watchFile(ViewerState& state);

}  // namespace dermis::viewer::detail
