#include "dermis/render/passes/CompositePass.h"

#include "dermis/base/Error.h"
#include "dermis/scene/Limits.h"

namespace dermis {

CompositePass::CompositePass(const gl::ShaderLibrary& library)
    : mComposite(library, {.label = "composite",
                           .vertex = "composite/composite.vert",
                           .fragment = "composite/composite.frag"}) {}

void CompositePass::setTransmission(const ObjectInputs& o, int objectId,
                                    const FrameLighting& lighting) {
    constexpr int kMax = kMaxProfileGaussians;
    int levels[kMax] = {}, thickness[kMax] = {};
    glm::vec3 weights[kMax] = {};
    float variances[kMax] = {};
    int count = 0;
    if (o.uv && lighting.translucent && o.material->transmission > 0.0f) {
        for (const auto& term : o.uv->plan.transmitTerms) {
            DERMIS_ASSERT(count < kMax);
            levels[count] = term.level;
            thickness[count] = term.thicknessLevel;
            weights[count] = term.weight;
            variances[count] = term.varianceMm2;
            ++count;
        }
    }
    mComposite.set("uTransmitCount", count);
    mComposite.set("uTransmissionStrength", count > 0 ? o.material->transmission : 0.0f);
    glProgramUniform1iv(mComposite.id(), mComposite.location("uTransmitLevel"), kMax, levels);
    glProgramUniform1iv(mComposite.id(), mComposite.location("uThicknessLevel"), kMax, thickness);
    mComposite.setArray("uTransmitWeight", weights, kMax);
    glProgramUniform1fv(mComposite.id(), mComposite.location("uTransmitVariance"), kMax, variances);
    mComposite.set("uTsmObjectId", objectId);
    mComposite.set("uUvSizeTexels", static_cast<float>(o.uv ? o.uv->sizeTexels : 1));
}

void CompositePass::run(const std::vector<ObjectInputs>& objects, const CameraMatrices& camera,
                        const FrameLighting& lighting, const LookupTables& tables,
                        const RenderDesc& render, CompositeView view, ScreenTargets& screen) {
    const gl::Framebuffer& target = screen.compositeFb();
    target.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);  // open meshes (the ogre) show their inside
    glDisable(GL_BLEND);
    const float bg[4] = {render.background.r, render.background.g, render.background.b, 1.0f};
    glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, bg);
    const float one = 1.0f;
    glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, &one);
    mComposite.use();
    mComposite.set("uViewProj", camera.proj * camera.view);
    mComposite.set("uEyeWorld", camera.eyeWorld);
    mComposite.set("uViewDirWorld",
                   glm::vec4(camera.toCameraWorld, camera.orthographic ? 1.0f : 0.0f));
    mComposite.set("uView", static_cast<int>(view));
    mComposite.set("uSeamRenormalize", render.seams == SeamMode::Mask ? 1 : 0);
    mComposite.set("uSpecularAa", render.specularAa ? 1 : 0);
    lighting.apply(mComposite);
    lighting.applyTransmission(mComposite);
    for (size_t i = 0; i < objects.size(); ++i) {
        const ObjectInputs& o = objects[i];
        mComposite.set("uModel", o.object->model);
        mComposite.set("uNormalMatrix", o.object->normalMatrix);
        applyMaterial(mComposite, *o.gpuMaterial, *o.material, tables, render);
        mComposite.set("uRimColor",
                       o.material->rim.color * o.material->rim.intensity);  // rim: screen only
        mComposite.set("uRimPower", o.material->rim.power);
        mComposite.set("uDiffusion", o.uv ? 1 : 0);
        setTransmission(o, static_cast<int>(i + 1), lighting);
        if (o.uv) {
            glBindTextureUnit(DERMIS_UNIT_DIFFUSION, o.uv->levels.diffusion.id());
            glBindTextureUnit(DERMIS_UNIT_NEAREST_COVERED, o.uv->layout.nearestCovered.id());
            glBindTextureUnit(DERMIS_UNIT_IRRADIANCE_LEVELS, o.uv->levels.irradianceLevels.id());
            glBindTextureUnit(DERMIS_UNIT_COVERAGE, o.uv->layout.coverage.id());
            glBindTextureUnit(DERMIS_UNIT_TSM_STRETCH, o.uv->layout.stretch.back().id());
        }
        o.object->mesh.draw();
    }
    glDisable(GL_DEPTH_TEST);
    screen.resolveComposite();
}

}  // namespace dermis
