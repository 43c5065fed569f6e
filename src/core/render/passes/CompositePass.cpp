#include "core/render/passes/CompositePass.h"

#include "core/gl/Debug.h"
#include "core/scene/Limits.h"

namespace dermis {

CompositePass::CompositePass(const gl::ShaderLibrary& library)
    : mComposite(library, {.label = "composite",
                           .vertex = "composite/composite.vert",
                           .fragment = "composite/composite.frag"}) {}

void CompositePass::run(const std::vector<ObjectInputs>& objects, const CameraMatrices& camera,
                        const FrameLighting& lighting, const LookupTables& tables,
                        const RenderDesc& render, CompositeView view, ScreenTargets& screen) {
    gl::DebugGroup group("composite");
    screen.hdrFb.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);  // open meshes (the ogre) show their inside
    glDisable(GL_BLEND);
    const float bg[4] = {render.background.r, render.background.g, render.background.b, 1.0f};
    glClearNamedFramebufferfv(screen.hdrFb.id(), GL_COLOR, 0, bg);
    const float one = 1.0f;
    glClearNamedFramebufferfv(screen.hdrFb.id(), GL_DEPTH, 0, &one);
    mComposite.use();
    mComposite.set("uViewProj", camera.proj * camera.view);
    mComposite.set("uEyeWorld", camera.eyeWorld);
    mComposite.set("uViewDirWorld",
                   glm::vec4(camera.toCameraWorld, camera.orthographic ? 1.0f : 0.0f));
    mComposite.set("uView", static_cast<int>(view));
    mComposite.set("uSeamRenormalize", render.seams == SeamMode::Mask ? 1 : 0);
    lighting.apply(mComposite);
    for (const auto& o : objects) {
        mComposite.set("uModel", o.object->model);
        mComposite.set("uNormalMatrix", o.object->normalMatrix);
        applyMaterial(mComposite, *o.gpuMaterial, *o.material, tables, render);
        mComposite.set("uRimColor",
                       o.material->rim.color * o.material->rim.intensity);  // rim: screen only
        mComposite.set("uRimPower", o.material->rim.power);
        mComposite.set("uDiffusion", o.uv ? 1 : 0);
        if (o.uv) {
            glBindTextureUnit(DERMIS_UNIT_DIFFUSION, o.uv->diffusion.id());
            glBindTextureUnit(DERMIS_UNIT_NEAREST_COVERED, o.uv->nearestCovered.id());
        }
        o.object->mesh.draw();
    }
    glDisable(GL_DEPTH_TEST);
}

}  // namespace dermis
