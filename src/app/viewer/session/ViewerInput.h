#pragma once
// Internal to the viewer: the mouse and keyboard outside the panels (orbit, pan, zoom, the
// selected light, the key shortcuts), once per interactive frame.
namespace dermis::viewer::detail {

struct ViewerState;

// Mouse drags and the wheel where ImGui does not want the mouse, then the shortcuts where it
// does not want the keyboard.
void handleInput(ViewerState& state);

}  // namespace dermis::viewer::detail
