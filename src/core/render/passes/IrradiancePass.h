#pragma once
// Pass 2: the subsurface irradiance in UV space (technique §4.1–4.2), every frame:
//   in:  the mesh rasterised at its UVs, its material, the frame's lights and shadows,
//        the lookup tables
//   out: Σ_L C_L·s_L·max(N·L,0)·ρdt(N·L) + ambient·AO, times albedo^mix, into irradiance
//        level 0 (or the raw target that seam dilation then fills level 0 from), cleared
//        per the seam mode
#include <glm/vec3.hpp>

#include "core/gl/Program.h"
#include "core/gl/Sampler.h"
#include "core/render/GpuScene.h"
#include "core/render/ShaderUniforms.h"
#include "core/render/Targets.h"

namespace dermis {

class IrradiancePass {
public:
    explicit IrradiancePass(const gl::ShaderLibrary& library);
    // `clearColor`: what texels outside the charts hold with seams = "clear-color".
    void run(const GpuObject& object, const GpuMaterial& gpuMaterial, const MaterialDesc& material,
             const FrameLighting& lighting, const LookupTables& tables, const RenderDesc& render,
             const glm::vec3& clearColor, UvTargets& targets);

private:
    gl::Program mIrradiance;
    gl::Sampler mMaterialSampler;  // trilinear, isotropic, repeat
};

}  // namespace dermis
