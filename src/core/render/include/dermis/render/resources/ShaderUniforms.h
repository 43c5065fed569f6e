#pragma once
// Not a pass: the uniforms and texture bindings shared by the passes that light the
// surface (irradiance, composite): the frame's lights and shadows, one material's maps
// and parameters, the lookup tables. Units and array sizes: shaders/common/limits.h.
#include <array>
#include <glm/mat4x4.hpp>
#include <vector>

#include "dermis/gl/Program.h"
#include "dermis/gl/Texture.h"
#include "dermis/render/resources/GpuScene.h"
#include "dermis/scene/Limits.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis {

// One shadowed light's map layer and matrices (written by ShadowPass).
struct ShadowView {
    int layer = -1;
    glm::mat4 viewProj{1.0f};        // world → light clip
    glm::mat4 textureMatrix{1.0f};   // world → [0,1]³ shadow texture space
    glm::mat4 planeMatrix{1.0f};     // world planes → shadow texture space: textureMatrix⁻ᵀ
    float normalOffsetWorld = 0.0f;  // receiver offset at grazing light: shadow_bias_texels
    float pcfRadiusTexels = 1.0f;    // shadow_pcf_radius_texels
    float texelWorld = 0.0f;         // one shadow texel in world units (at the scene for spots)
};

// The constant tables every lit pass samples (technique §4.4, §5.2).
struct LookupTables {
    gl::Texture beckmann;  // R16F 512², t = 0.5·P_H^0.1
    gl::Texture rhoDt;     // R16F 64², T_spec(cosθ, m)
    static LookupTables compute();
};

struct FrameLighting {
    const Scene* scene = nullptr;
    std::vector<ShadowView> shadows;           // one per scene light (layer −1: unshadowed)
    const gl::Texture* shadowMaps = nullptr;   // DEPTH32F array
    const gl::Texture* translucent = nullptr;  // RGBA32UI TSM array; null: no transmission
    const gl::Texture* exits = nullptr;        // R32F TSM exit distances
    const std::array<glm::vec3, 9>* environmentSh = nullptr;  // shader-form SH irradiance, or none
    void apply(const gl::Program& program) const;
    // The transmission uniforms and the TSM binding (common/tsm.glsl), for the passes that
    // include it: whether TSMs exist this frame, the shadow texel sizes, units_mm.
    void applyTransmission(const gl::Program& program) const;
};

// Binds the material's maps and the tables (DERMIS_UNIT_*) and sets its uniforms.
void applyMaterial(const gl::Program& program, const GpuMaterial& gpu, const MaterialDesc& desc,
                   const LookupTables& tables, const RenderDesc& render);

}  // namespace dermis
