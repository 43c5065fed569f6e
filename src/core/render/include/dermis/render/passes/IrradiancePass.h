#pragma once
// Pass 2: the subsurface irradiance in UV space (technique §4.1–4.2), every frame:
//   in:  the mesh rasterised at its UVs, its material, the frame's lights and shadows,
//        the lookup tables
//        and, with transmission, the translucent shadow maps and stretch level 0 (UvLayout)
//   out: Σ_L C_L·s_L·max(N·L,0)·ρdt(N·L) + ambient·AO, times albedo^mix, into irradiance
//        level 0's rgb (UvLevels) (or the raw target that seam dilation then fills level 0 from),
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
    struct Inputs {
        const GpuObject& object;
        int objectId;  // the object's index + 1, as the translucent shadow maps store it
        const GpuMaterial& gpuMaterial;
        const MaterialDesc& material;
        const FrameLighting& lighting;
        const LookupTables& tables;
        const RenderDesc& render;
        glm::vec3 clearColor;    // what texels outside the charts hold with seams = "clear-color"
        const UvPlan& plan;      // whether any level transmits (the thickness is written then)
        const UvLayout& layout;  // stretch level 0: the thickness's UV-to-mm scale
    };
    // Writes levels' irradiance level 0, or its raw target with seams = "dilate".
    void run(const Inputs& in, UvLevels& levels);

private:
    gl::Program mIrradiance;
    gl::Sampler mMaterialSampler;  // trilinear, isotropic, repeat
};

}  // namespace dermis
