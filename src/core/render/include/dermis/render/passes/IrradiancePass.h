#pragma once
// Pass 2: the subsurface irradiance in UV space (technique §4.1–4.2), every frame:
//   in:  the mesh rasterised at its UVs, its material, the frame's lights and shadows,
//        the lookup tables
//        and, with transmission, the translucent shadow maps and stretch level 0
//   out: Σ_L C_L·s_L·max(N·L,0)·ρdt(N·L) + ambient·AO, times albedo^mix, into irradiance
//        level 0's rgb (or the raw target that seam dilation then fills level 0 from),
//        cleared per the seam mode; alpha = exp(−k·t) of the thinnest path any light takes
//        through the object to the texel (technique §6.3)
#include <glm/vec3.hpp>

#include "dermis/gl/Program.h"
#include "dermis/gl/Sampler.h"
#include "dermis/render/resources/GpuScene.h"
#include "dermis/render/resources/ShaderUniforms.h"
#include "dermis/render/resources/Targets.h"

namespace dermis {

class IrradiancePass {
public:
    explicit IrradiancePass(const gl::ShaderLibrary& library);
    // `clearColor`: what texels outside the charts hold with seams = "clear-color";
    // `objectId`: the object's index + 1, as the translucent shadow maps store it.
    void run(const GpuObject& object, int objectId, const GpuMaterial& gpuMaterial,
             const MaterialDesc& material, const FrameLighting& lighting,
             const LookupTables& tables, const RenderDesc& render, const glm::vec3& clearColor,
             UvTargets& targets);

private:
    gl::Program mIrradiance;
    gl::Sampler mMaterialSampler;  // trilinear, isotropic, repeat
};

}  // namespace dermis
