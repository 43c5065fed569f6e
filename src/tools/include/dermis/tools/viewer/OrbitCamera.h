#pragma once
// Camera and light moves of the viewer as plain functions on the scene's structs (no GL,
// no GLFW), so the script replays exactly what the mouse does and a unit test can check them.
#include <glm/vec3.hpp>

#include "dermis/scene/SceneDesc.h"

namespace dermis::tools::viewer {

// Turns the eye about the target: yaw about camera.up, pitch about the camera's right axis.
// Pitch stops 1° short of the up axis so eye - target never becomes parallel to up (the
// scene loader refuses that camera).
void orbit(CameraDesc& camera, float yawDeg, float pitchDeg);
// Moves eye and target together in the image plane; dx, dy in pixels of a viewport
// `heightPx` high, so the point under the cursor follows it (perspective: at the target's
// depth).
void pan(CameraDesc& camera, float dxPx, float dyPx, int heightPx);
// Multiplies the eye's distance to the target (perspective) or the ortho height by
// exp(-steps · 0.1); steps > 0 zooms in. The distance stays above 1e-3 scene units.
void zoom(CameraDesc& camera, float steps);
// Turns a direction about the camera's axes: yaw about camera.up, pitch about its right
// axis (a light's to_light dragged in the viewport). Returns a unit vector.
glm::vec3 turnDirection(const CameraDesc& camera, glm::vec3 dir, float yawDeg, float pitchDeg);

}  // namespace dermis::tools::viewer
