#pragma once
// The view and projection the composite draws with.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "dermis/scene/SceneDesc.h"

namespace dermis {

struct CameraMatrices {
    glm::mat4 view{1.0f}, proj{1.0f};
    glm::vec3 eyeWorld{0.0f};
    bool orthographic = false;
    glm::vec3 toCameraWorld{0.0f, 0.0f, 1.0f};  // unit, from the target toward the eye
};

// View and projection for `camera` with a near/far range fitted to the scene bounds.
CameraMatrices cameraMatrices(const CameraDesc& camera, float aspect,
                              const glm::vec3& boundsMinWorld, const glm::vec3& boundsMaxWorld);

}  // namespace dermis
