#include "dermis/render/passes/ShadowPass.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace dermis {

ShadowPass::ShadowPass(const gl::ShaderLibrary& library)
    : mDepth(library, {.label = "shadow depth", .vertex = "shadow/depth.vert"}),
      mTranslucency(library) {}

std::vector<ShadowView> ShadowPass::run(const Scene& scene, const GpuScene& gpu,
                                        const ShadowTargets& targets) {
    std::vector<ShadowView> views(scene.lights.size());
    const glm::vec3 centre = 0.5f * (gpu.boundsMinWorld + gpu.boundsMaxWorld);
    const float radius =
        std::max(0.5f * glm::length(gpu.boundsMaxWorld - gpu.boundsMinWorld), 1e-3f);
    const int size = targets.maps.width();
    int layer = 0;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    // Slope-scaled polygon offset covers the bilinear footprint of each lookup (up to a
    // texel from the receiver's point along the caster's slope); common/shadow.glsl's
    // receiver plane covers the filter's spread and its normal offset curved receivers.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    const bool translucent = bool(targets.translucent);
    for (size_t i = 0; i < scene.lights.size() && i < static_cast<size_t>(kMaxSceneLights); ++i) {
        const LightDesc& l = scene.lights[i];
        if (!l.shadow) continue;
        glm::mat4 view, proj;
        float texelWorld;
        if (l.type == LightType::Directional) {
            const glm::vec3 dir = glm::normalize(l.toLight);
            const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            view = glm::lookAt(centre + dir * (2.0f * radius), centre, up);
            proj = glm::ortho(-radius, radius, -radius, radius, radius * 0.999f, radius * 3.001f);
            texelWorld = 2.0f * radius / float(size);
        } else {
            // Point lights are treated as spots aimed at the scene (a single frustum that
            // holds the bounding sphere): exact while the light is outside the objects.
            const glm::vec3 toCentre = centre - l.position;
            const float dist = std::max(glm::length(toCentre), radius * 1.01f);
            const glm::vec3 dir =
                glm::normalize(l.type == LightType::Spot ? l.direction : toCentre);
            const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            float halfAngle = std::asin(std::min(radius / dist, 0.999f));
            if (l.type == LightType::Spot)
                halfAngle = std::min(
                    halfAngle +
                        std::acos(std::clamp(glm::dot(dir, glm::normalize(toCentre)), -1.0f, 1.0f)),
                    glm::radians(l.outerConeDeg));
            view = glm::lookAt(l.position, l.position + dir, up);
            const float nearPlane = std::max(dist - radius, dist * 0.01f);
            proj =
                glm::perspective(2.0f * std::min(halfAngle, 1.5f), 1.0f, nearPlane, dist + radius);
            texelWorld = 2.0f * std::tan(halfAngle) * dist / float(size);
        }
        ShadowView& v = views[i];
        v.layer = layer;
        v.viewProj = proj * view;
        const glm::mat4 bias = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) *
                               glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
        v.textureMatrix = bias * v.viewProj;
        v.planeMatrix = glm::transpose(glm::inverse(v.textureMatrix));
        v.normalOffsetWorld = l.shadowBiasTexels * texelWorld;
        v.pcfRadiusTexels = l.shadowPcfRadiusTexels;
        v.texelWorld = texelWorld;
        if (translucent) {
            mTranslucency.drawLayer(gpu, l, v.viewProj, targets, layer);
        } else {
            const gl::Framebuffer& fb = targets.layerFb.at(layer);
            fb.bind();
            const float one = 1.0f;
            glClearNamedFramebufferfv(fb.id(), GL_DEPTH, 0, &one);
            mDepth.use();
            mDepth.set("uLightViewProj", v.viewProj);
            for (const GpuObject& obj : gpu.objects) {
                mDepth.set("uModel", obj.model);
                obj.mesh.draw();
            }
        }
        ++layer;
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    return views;
}

}  // namespace dermis
