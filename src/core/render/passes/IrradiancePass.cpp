#include "dermis/render/passes/IrradiancePass.h"

namespace dermis {

IrradiancePass::IrradiancePass(const gl::ShaderLibrary& library)
    : mIrradiance(library, {.label = "irradiance",
                            .vertex = "irradiance/uv_space.vert",
                            .fragment = "irradiance/irradiance.frag"}),
      mMaterialSampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, "uv-space material") {}

void IrradiancePass::run(const Inputs& in, UvLevels& levels) {
    const GpuObject& object = in.object;
    const MaterialDesc& material = in.material;
    const RenderDesc& render = in.render;
    const UvLayout& layout = in.layout;
    const bool dilate = render.seams == SeamMode::Dilate;
    const gl::Framebuffer& target = dilate ? levels.irradianceRawFb : levels.irradianceFb[0];
    target.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    const glm::vec3 c = render.seams == SeamMode::ClearColor ? in.clearColor : glm::vec3(0.0f);
    const float clear[4] = {c.r, c.g, c.b, 0.0f};
    glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, clear);
    mIrradiance.use();
    mIrradiance.set("uModel", object.model);
    mIrradiance.set("uNormalMatrix", object.normalMatrix);
    applyMaterial(mIrradiance, in.gpuMaterial, material, in.tables, render);
    in.lighting.apply(mIrradiance);
    in.lighting.applyTransmission(mIrradiance);
    // Thickness only where the composite will use it (technique §6.3).
    if (material.transmission <= 0.0f || in.plan.transmitTerms.empty())
        mIrradiance.set("uTransmissionOn", 0);
    mIrradiance.set("uTsmObjectId", in.objectId);
    mIrradiance.set("uUvSizeTexels", static_cast<float>(layout.coverage.width()));
    target.checkNotSampling({&layout.stretch[0]});
    glBindTextureUnit(DERMIS_UNIT_TSM_STRETCH, layout.stretch[0].id());
    // One fragment per texel: an anisotropic footprint would blur the maps by up to a
    // texel before the diffusion even starts, so the material maps use an isotropic sampler.
    static constexpr GLuint kMaterialUnits[] = {DERMIS_UNIT_ALBEDO, DERMIS_UNIT_NORMAL,
                                                DERMIS_UNIT_SPECULAR, DERMIS_UNIT_AO,
                                                DERMIS_UNIT_ROUGHNESS};
    for (GLuint unit : kMaterialUnits) glBindSampler(unit, mMaterialSampler.id());
    object.mesh.draw();
    for (GLuint unit : kMaterialUnits) glBindSampler(unit, 0);
}

}  // namespace dermis
