#include "dermis/render/resources/Camera.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

namespace dermis {

CameraMatrices cameraMatrices(const CameraDesc& camera, float aspect, const glm::vec3& boundsMin,
                              const glm::vec3& boundsMax) {
    CameraMatrices m;
    m.eyeWorld = camera.eye;
    m.orthographic = camera.projection == Projection::Orthographic;
    m.toCameraWorld = glm::normalize(camera.eye - camera.target);
    m.view = glm::lookAt(camera.eye, camera.target, camera.up);
    const glm::vec3 centre = 0.5f * (boundsMin + boundsMax);
    const float radius = std::max(0.5f * glm::length(boundsMax - boundsMin), 1e-3f);
    const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
    const float centreDepth = glm::dot(centre - camera.eye, forward);
    // Tight near/far around the scene's bounding sphere keep depth precision.
    float farPlane = std::max(centreDepth + radius * 1.05f, 1e-2f);
    if (camera.projection == Projection::Perspective) {
        float nearPlane = std::max(centreDepth - radius * 1.05f, farPlane * 1e-4f);
        m.proj = glm::perspective(glm::radians(camera.fovYDeg), aspect, nearPlane, farPlane);
    } else {
        const float h = 0.5f * camera.orthoHeight;
        const float nearPlane = centreDepth - radius * 1.05f;
        m.proj = glm::ortho(-h * aspect, h * aspect, -h, h, nearPlane, farPlane);
    }
    return m;
}

}  // namespace dermis
