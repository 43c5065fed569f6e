#include "dermis/render/passes/CompositePass.h"

#include <algorithm>
#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/scene/Limits.h"

namespace dermis {

CompositePass::CompositePass(const gl::ShaderLibrary& library)
    : mLibrary(library),
      mIsotropic(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, "composite blurred normals"),
      mComposite(library, {.label = "composite",
                           .vertex = "composite/composite.vert",
                           .fragment = "composite/composite.frag"}) {}

void CompositePass::prepare(RenderMethod method) {
    if (method == RenderMethod::PreIntegrated && mPreIntegrated.id() == 0)
        mPreIntegrated = gl::Program(mLibrary, {.label = "composite (pre-integrated)",
                                                .vertex = "composite/composite.vert",
                                                .fragment = "composite/composite.frag",
                                                .defines = {"DERMIS_PRE_INTEGRATED"}});
}

void CompositePass::setPreIntegrated(const ObjectInputs& o, double unitsMm) {
    const PreIntegratedTables* t = o.preIntegrated;
    const gl::Program& p = mPreIntegrated;
    if (!t) return;
    glBindTextureUnit(DERMIS_UNIT_PRE_INTEGRATED, t->ring.id());
    glBindTextureUnit(DERMIS_UNIT_NORMAL_BLURRED, o.gpuMaterial->normal.id());
    glBindSampler(DERMIS_UNIT_NORMAL_BLURRED, mIsotropic.id());
    glBindTextureUnit(DERMIS_UNIT_PENUMBRA, t->penumbra.id());
    p.set("uMaxCurvaturePerMm", float(PreIntegratedTables::kMaxCurvaturePerMm));
    p.set("uPenumbraScaleMm", t->penumbraScaleMm);
    // UV units per mm on this object (GpuObject::uvTexelsPerUnit is per scene unit, for a
    // 1-texel texture).
    const double uvPerMm = o.object->uvTexelsPerUnit / unitsMm;
    // Each term's mip of the normal map: the level whose texels span its 2σ (a level-k
    // texel averages 2^k texels, and with the bilinear footprint that is a width of
    // ~2^(k−1)), and its weight per channel, normalised to white.
    const physics::GaussianSum& profile = t->profile;
    constexpr int kMax = kMaxProfileGaussians;
    float lods[kMax] = {};
    glm::vec3 weights[kMax] = {};
    glm::dvec3 sum(0.0);
    for (const auto& term : profile.terms) sum += term.weightsRgb;
    const double texelsPerMm = uvPerMm * std::max(o.gpuMaterial->normal.width(), 1);
    const int count = std::min<int>(int(profile.terms.size()), kMax);
    for (int i = 0; i < count; ++i) {
        const auto& term = profile.terms[size_t(i)];
        lods[i] = float(std::log2(std::max(2.0 * std::sqrt(term.varianceMm2) * texelsPerMm, 1e-6)));
        for (int c = 0; c < 3; ++c)
            weights[i][c] =
                sum[c] > 0.0 ? float(term.weightsRgb[c] / sum[c]) : (i == 0 ? 1.0f : 0.0f);
    }
    p.set("uTermCount", count);
    glProgramUniform1fv(p.id(), p.location("uTermNormalLod"), kMax, lods);
    p.setArray("uTermWeight", weights, kMax);
    // The detail bumps each channel keeps: the profile's transfer at each tile's period,
    // weighted by the tiles' height weights.
    glm::vec3 gain(1.0f);
    double tileWeights = 0.0;
    glm::dvec3 kept(0.0);
    for (const DetailTileDesc& tile : o.material->detail.tiles) {
        const double periodMm = tile.scale > 0.0f ? 1.0 / (double(tile.scale) * uvPerMm) : 0.0;
        kept += double(tile.weight) * glm::dvec3(scatteringTransfer(profile, periodMm));
        tileWeights += tile.weight;
    }
    if (tileWeights > 0.0) gain = glm::vec3(kept / tileWeights);
    p.set("uDetailGainRgb", gain);
}

void CompositePass::setTransmission(const gl::Program& program, const ObjectInputs& o, int objectId,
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
    const gl::Program& p = program;
    p.set("uTransmitCount", count);
    p.set("uTransmissionStrength", count > 0 ? o.material->transmission : 0.0f);
    glProgramUniform1iv(p.id(), p.location("uTransmitLevel"), kMax, levels);
    glProgramUniform1iv(p.id(), p.location("uThicknessLevel"), kMax, thickness);
    p.setArray("uTransmitWeight", weights, kMax);
    glProgramUniform1fv(p.id(), p.location("uTransmitVariance"), kMax, variances);
    p.set("uTsmObjectId", objectId);
    p.set("uUvSizeTexels", static_cast<float>(o.uv ? o.uv->sizeTexels : 1));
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
    const bool preIntegrated = render.method == RenderMethod::PreIntegrated;
    DERMIS_ASSERT(!preIntegrated || mPreIntegrated.id() != 0);  // prepare() built it
    const gl::Program& p = preIntegrated ? mPreIntegrated : mComposite;
    p.use();
    p.set("uViewProj", camera.proj * camera.view);
    p.set("uEyeWorld", camera.eyeWorld);
    p.set("uViewDirWorld", glm::vec4(camera.toCameraWorld, camera.orthographic ? 1.0f : 0.0f));
    p.set("uView", static_cast<int>(view));
    p.set("uSeamRenormalize", render.seams == SeamMode::Mask ? 1 : 0);
    p.set("uSpecularAa", render.specularAa ? 1 : 0);
    lighting.apply(p);
    lighting.applyTransmission(p);
    for (size_t i = 0; i < objects.size(); ++i) {
        const ObjectInputs& o = objects[i];
        p.set("uModel", o.object->model);
        p.set("uNormalMatrix", o.object->normalMatrix);
        applyMaterial(p, *o.gpuMaterial, *o.material, tables, render);
        p.set("uRimColor",
              o.material->rim.color * o.material->rim.intensity);  // rim: screen only
        p.set("uRimPower", o.material->rim.power);
        p.set("uDiffusion", o.uv || o.preIntegrated ? 1 : 0);
        setTransmission(p, o, static_cast<int>(i + 1), lighting);
        if (preIntegrated) setPreIntegrated(o, lighting.scene->unitsMm);
        if (o.uv) {
            glBindTextureUnit(DERMIS_UNIT_DIFFUSION, o.uv->levels.diffusion.id());
            glBindTextureUnit(DERMIS_UNIT_NEAREST_COVERED, o.uv->layout.nearestCovered.id());
            glBindTextureUnit(DERMIS_UNIT_IRRADIANCE_LEVELS, o.uv->levels.irradianceLevels.id());
            glBindTextureUnit(DERMIS_UNIT_COVERAGE, o.uv->layout.coverage.id());
            glBindTextureUnit(DERMIS_UNIT_TSM_STRETCH, o.uv->layout.stretch.back().id());
        }
        o.object->mesh.draw();
    }
    glBindSampler(DERMIS_UNIT_NORMAL_BLURRED, 0);
    glDisable(GL_DEPTH_TEST);
    screen.resolveComposite();
}

}  // namespace dermis
