#include "dermis/render/resources/ShaderUniforms.h"

#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>

#include "dermis/base/Error.h"
#include "dermis/physics/Luts.h"

namespace dermis {

namespace {
gl::Texture tableTexture(const std::vector<float>& values, int size, const char* label) {
    gl::Texture t({.internalFormat = GL_R16F, .width = size, .height = size}, label);
    // Row 0 of the table is the smallest y: GL's t = 0 row, so it uploads as is.
    t.upload(GL_RED, GL_FLOAT, values.data());
    t.setFilter(GL_LINEAR, GL_LINEAR);
    t.setWrap(GL_CLAMP_TO_EDGE);
    return t;
}
}  // namespace

LookupTables LookupTables::compute() {
    LookupTables t;
    constexpr int kBeckmannSize = 512, kRhoDtSize = 64;
    // The CPU tables are the same for every renderer in the process: compute them once.
    static const std::vector<float> beckmann = physics::computeBeckmannLut(kBeckmannSize);
    // 48² quadrature nodes per entry: ~1e-4 relative (physics/Luts.h), and a fifth of the
    // start-up time of the default 128².
    static const std::vector<float> rhoDt = physics::computeRhoDtTable(kRhoDtSize, 0.02778, 48, 48);
    t.beckmann = tableTexture(beckmann, kBeckmannSize, "beckmann lut");
    t.rhoDt = tableTexture(rhoDt, kRhoDtSize, "rho_dt table");
    return t;
}

void FrameLighting::apply(const gl::Program& p) const {
    const auto& lights = scene->lights;
    const int n = std::min<int>(static_cast<int>(lights.size()), kMaxSceneLights);
    int types[kMaxSceneLights] = {};
    int layers[kMaxSceneLights];
    glm::vec3 vectors[kMaxSceneLights], colors[kMaxSceneLights], spotDirs[kMaxSceneLights];
    glm::vec2 spotCos[kMaxSceneLights];
    glm::mat4 shadowMatrices[kMaxSceneLights], shadowPlanes[kMaxSceneLights];
    float offsets[kMaxSceneLights] = {}, pcfRadii[kMaxSceneLights] = {};
    for (int i = 0; i < kMaxSceneLights; ++i) {
        layers[i] = -1;
        vectors[i] = colors[i] = spotDirs[i] = glm::vec3(0.0f);
        spotCos[i] = glm::vec2(0.0f);
        shadowMatrices[i] = shadowPlanes[i] = glm::mat4(1.0f);
    }
    for (int i = 0; i < n; ++i) {
        const LightDesc& l = lights[i];
        types[i] = static_cast<int>(l.type);
        vectors[i] = l.type == LightType::Directional ? glm::normalize(l.toLight) : l.position;
        colors[i] = l.color * l.intensity;
        spotDirs[i] = glm::normalize(l.direction);
        spotCos[i] = {std::cos(glm::radians(l.innerConeDeg)),
                      std::cos(glm::radians(l.outerConeDeg))};
        if (i < static_cast<int>(shadows.size()) && shadowMaps) {
            layers[i] = shadows[i].layer;
            shadowMatrices[i] = shadows[i].textureMatrix;
            shadowPlanes[i] = shadows[i].planeMatrix;
            offsets[i] = shadows[i].normalOffsetWorld;
            pcfRadii[i] = shadows[i].pcfRadiusTexels;
        }
    }
    p.set("uLightCount", n);
    glProgramUniform1iv(p.id(), p.location("uLightType"), kMaxSceneLights, types);
    p.setArray("uLightVector", vectors, kMaxSceneLights);
    p.setArray("uLightColor", colors, kMaxSceneLights);
    p.setArray("uLightSpotDir", spotDirs, kMaxSceneLights);
    glProgramUniform2fv(p.id(), p.location("uLightSpotCos"), kMaxSceneLights, &spotCos[0].x);
    glProgramUniform1iv(p.id(), p.location("uShadowLayer"), kMaxSceneLights, layers);
    p.setArray("uShadowMatrix", shadowMatrices, kMaxSceneLights);
    p.setArray("uShadowPlaneMatrix", shadowPlanes, kMaxSceneLights);
    p.setArray("uShadowNormalOffset", offsets, kMaxSceneLights);
    p.setArray("uShadowPcfRadius", pcfRadii, kMaxSceneLights);
    p.set("uAmbient", scene->ambient);
    static const std::array<glm::vec3, 9> kNoEnvironment{};
    p.setArray("uShIrradiance", (environmentSh ? *environmentSh : kNoEnvironment).data(), 9);
    if (shadowMaps) glBindTextureUnit(DERMIS_UNIT_SHADOW_MAPS, shadowMaps->id());
}

void FrameLighting::applyTransmission(const gl::Program& p) const {
    float texels[kMaxSceneLights] = {};
    for (size_t i = 0; i < shadows.size() && i < size_t(kMaxSceneLights); ++i)
        texels[i] = shadows[i].texelWorld;
    p.set("uTransmissionOn", translucent ? 1 : 0);
    glProgramUniform1fv(p.id(), p.location("uShadowTexelWorld"), kMaxSceneLights, texels);
    p.set("uUnitsMm", static_cast<float>(scene->unitsMm));
    if (translucent) glBindTextureUnit(DERMIS_UNIT_TSM, translucent->id());
    if (exits) glBindTextureUnit(DERMIS_UNIT_TSM_EXITS, exits->id());
}

void applyMaterial(const gl::Program& p, const GpuMaterial& gpu, const MaterialDesc& desc,
                   const LookupTables& tables, const RenderDesc& render) {
    glBindTextureUnit(DERMIS_UNIT_ALBEDO, gpu.albedo.id());
    glBindTextureUnit(DERMIS_UNIT_NORMAL, gpu.normal.id());
    glBindTextureUnit(DERMIS_UNIT_SPECULAR, gpu.specular.id());
    glBindTextureUnit(DERMIS_UNIT_AO, gpu.ao.id());
    glBindTextureUnit(DERMIS_UNIT_BECKMANN_LUT, tables.beckmann.id());
    glBindTextureUnit(DERMIS_UNIT_RHO_DT, tables.rhoDt.id());
    glBindTextureUnit(DERMIS_UNIT_ROUGHNESS, gpu.roughness.id());
    glBindTextureUnit(DERMIS_UNIT_DETAIL_TILES, gpu.detailTiles.id());
    // The key table caps the counts at the shaders' array sizes (scene/Limits.h).
    const int detailCount = static_cast<int>(desc.detail.tiles.size());
    DERMIS_ASSERT(detailCount <= kMaxDetailTiles);
    glm::vec2 detail[kMaxDetailTiles] = {};
    for (int i = 0; i < detailCount; ++i)
        detail[i] = {desc.detail.tiles[i].scale, desc.detail.tiles[i].weight};
    p.set("uDetailCount", detailCount);
    glProgramUniform2fv(p.id(), p.location("uDetailTiles"), kMaxDetailTiles, &detail[0].x);
    p.set("uDetailStrength", desc.detail.strength);
    p.set("uDetailAverageNormals", desc.detail.combine == DetailCombine::Normals ? 1 : 0);
    p.set("uAlbedoFactor", gpu.albedoFactor);
    p.set("uMix", desc.mix);
    p.set("uHasNormalMap", gpu.hasNormalMap ? 1 : 0);
    const SpecularDesc& s = desc.specular;
    p.set("uSpecModel", static_cast<int>(s.model));
    const int lobeCount = static_cast<int>(s.lobes.size());
    DERMIS_ASSERT(lobeCount <= kMaxSpecularLobes);
    glm::vec2 lobes[kMaxSpecularLobes] = {};
    for (int j = 0; j < lobeCount; ++j) {
        float second = s.lobes[j].roughness;
        // Blinn-Phong/Phong take an exponent matched to the Beckmann roughness m:
        // n = 2/m² − 2 (the usual correspondence of the two lobes' widths).
        if (s.model == SpecularModel::BlinnPhong || s.model == SpecularModel::Phong)
            second = std::max(2.0f / (second * second) - 2.0f, 1.0f);
        lobes[j] = {s.lobes[j].weight, second};
    }
    p.set("uLobeCount", lobeCount);
    glProgramUniform2fv(p.id(), p.location("uLobes"), kMaxSpecularLobes, &lobes[0].x);
    p.set("uRhoS", s.rhoS);
    p.set("uF0", s.f0);
    p.set("uBeckmannFromLut", s.lut ? 1 : 0);
    p.set("uEnergyConservation", render.energyConservation ? 1 : 0);
}

}  // namespace dermis
