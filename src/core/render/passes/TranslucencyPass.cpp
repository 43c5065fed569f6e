#include "dermis/render/passes/TranslucencyPass.h"

#include "dermis/gl/Debug.h"

namespace dermis {

namespace {
// lightPathDistance's light (common/tsm.glsl): a point (w = 1) or the direction of travel.
glm::vec4 lightPath(const LightDesc& l) {
    return l.type == LightType::Directional ? glm::vec4(-glm::normalize(l.toLight), 0.0f)
                                            : glm::vec4(l.position, 1.0f);
}
}  // namespace

TranslucencyPass::TranslucencyPass(const gl::ShaderLibrary& library)
    : mDepthAndTsm(library, {.label = "shadow depth + tsm",
                             .vertex = "shadow/tsm.vert",
                             .fragment = "shadow/tsm.frag"}),
      mExits(
          library,
          {.label = "tsm exits", .vertex = "shadow/tsm.vert", .fragment = "shadow/tsm_exit.frag"}) {
}

void TranslucencyPass::drawLayer(const GpuScene& gpu, const LightDesc& light,
                                 const glm::mat4& viewProj, const ShadowTargets& targets,
                                 int layer) {
    gl::DebugGroup group("translucent shadow map");
    // Depth and TSM together: the depth test keeps the surface nearest the light.
    const gl::Framebuffer& fb = targets.layerFb.at(layer);
    fb.bind();
    const float one = 1.0f;
    glClearNamedFramebufferfv(fb.id(), GL_DEPTH, 0, &one);
    const GLuint none[4] = {0, 0, 0, 0};  // w = 0: no surface
    glClearNamedFramebufferuiv(fb.id(), GL_COLOR, 0, none);
    mDepthAndTsm.use();
    mDepthAndTsm.set("uLightViewProj", viewProj);
    mDepthAndTsm.set("uLightPath", lightPath(light));
    for (size_t o = 0; o < gpu.objects.size(); ++o) {
        const GpuObject& obj = gpu.objects[o];
        mDepthAndTsm.set("uModel", obj.model);
        mDepthAndTsm.set("uNormalMatrix", obj.normalMatrix);
        mDepthAndTsm.set("uTsmObjectId", static_cast<int>(o + 1));
        obj.mesh.draw();
    }

    // Every surface facing away from the light, no depth test, keeping the nearest
    // distance with a min blend: where the light's path first leaves the tissue.
    const gl::Framebuffer& exits = targets.exitFb.at(layer);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_BLEND);
    glBlendEquation(GL_MIN);
    exits.bind();
    const float far[4] = {3.0e38f, 0.0f, 0.0f, 0.0f};
    glClearNamedFramebufferfv(exits.id(), GL_COLOR, 0, far);
    mExits.use();
    mExits.set("uLightViewProj", viewProj);
    mExits.set("uLightPath", lightPath(light));
    for (const GpuObject& obj : gpu.objects) {
        mExits.set("uModel", obj.model);
        mExits.set("uNormalMatrix", obj.normalMatrix);
        obj.mesh.draw();
    }
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace dermis
