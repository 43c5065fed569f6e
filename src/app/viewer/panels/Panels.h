#pragma once
// Internal to the viewer: what it draws with ImGui, one file each in panels/: the rendered
// image under the windows, the Scene, Views, Timings, Profile and Files panels, the Shortcuts
// overlay and the Error window. Each draws from the state it is given and applies the user's
// changes through ViewerActions.h.
#include <string>

namespace dermis {
class PassTimer;
class Renderer;
}  // namespace dermis

namespace dermis::viewer::detail {

struct ViewerState;
struct FrameStats;

// ImageView.cpp: the output image, centred in the framebuffer, behind the panels; and the
// probe line (ViewerState::probe) for the pixel under the cursor.
void drawImage(ViewerState& state, int fbWidth, int fbHeight);
// ScenePanel.cpp: "Scene": vsync, camera reset, the lights' direction spheres and the
// scene keys (SceneEditor).
void drawScenePanel(ViewerState& state);
// ViewsPanel.cpp: "Views": the screen, thin-part and UV-space views, and the probe.
void drawViewsPanel(ViewerState& state);
// TimingsPanel.cpp: "Timings": the passes' times, culling, frame-time plots, GL counts.
void drawTimingsPanel(const PassTimer& timer, const Renderer& renderer, const FrameStats& stats);
// ProfilePanel.cpp: "Profile": a material's diffusion profile plotted, its terms edited.
void drawProfilePanel(ViewerState& state);
// FilesPanel.cpp: "Files": the scene file, open, save scene, screenshot.
void drawFilesPanel(ViewerState& state);
// ShortcutsOverlay.cpp: "Shortcuts": the mouse and key shortcuts.
void drawShortcutsOverlay(bool& showHelp);
// ErrorPanel.cpp: "Error": `error` (not empty), until its "dismiss" button clears it.
void drawErrorPanel(std::string& error);

}  // namespace dermis::viewer::detail
