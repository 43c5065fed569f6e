#include "dermis/tools/viewer/OrbitCamera.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

namespace dermis::tools::viewer {

namespace {
glm::vec3 rightAxis(const CameraDesc& c) {
    const glm::vec3 forward = glm::normalize(c.target - c.eye);
    return glm::normalize(glm::cross(forward, glm::normalize(c.up)));
}
}  // namespace

void orbit(CameraDesc& camera, float yawDeg, float pitchDeg) {
    const glm::vec3 up = glm::normalize(camera.up);
    glm::vec3 offset = camera.eye - camera.target;
    const float dist = glm::length(offset);
    offset = glm::angleAxis(glm::radians(-yawDeg), up) * offset;
    // Current elevation above the plane normal to up, clamped to ±89°.
    const float elevation = std::asin(std::clamp(glm::dot(offset, up) / dist, -1.0f, 1.0f));
    const float limit = glm::radians(89.0f);
    const float target = std::clamp(elevation + glm::radians(pitchDeg), -limit, limit);
    const glm::vec3 right = glm::normalize(glm::cross(up, offset));
    offset = glm::angleAxis(-(target - elevation), right) * offset;
    camera.eye = camera.target + glm::normalize(offset) * dist;
}

void pan(CameraDesc& camera, float dxPx, float dyPx, int heightPx) {
    const glm::vec3 right = rightAxis(camera);
    const glm::vec3 upImage = glm::cross(right, glm::normalize(camera.target - camera.eye));
    const float visibleHeight = camera.projection == Projection::Orthographic
                                    ? camera.orthoHeight
                                    : 2.0f * glm::length(camera.target - camera.eye) *
                                          std::tan(glm::radians(camera.fovYDeg) * 0.5f);
    const float unitsPerPx = visibleHeight / float(std::max(heightPx, 1));
    const glm::vec3 move = (-dxPx * right + dyPx * upImage) * unitsPerPx;
    camera.eye += move;
    camera.target += move;
}

void zoom(CameraDesc& camera, float steps) {
    const float f = std::exp(-steps * 0.1f);
    if (camera.projection == Projection::Orthographic) {
        camera.orthoHeight = std::max(camera.orthoHeight * f, 1e-3f);
        return;
    }
    const glm::vec3 offset = camera.eye - camera.target;
    const float dist = std::max(glm::length(offset) * f, 1e-3f);
    camera.eye = camera.target + glm::normalize(offset) * dist;
}

glm::vec3 turnDirection(const CameraDesc& camera, glm::vec3 dir, float yawDeg, float pitchDeg) {
    const glm::vec3 up = glm::normalize(camera.up);
    dir = glm::angleAxis(glm::radians(yawDeg), up) * dir;
    dir = glm::angleAxis(glm::radians(-pitchDeg), rightAxis(camera)) * dir;
    return glm::normalize(dir);
}

}  // namespace dermis::tools::viewer
