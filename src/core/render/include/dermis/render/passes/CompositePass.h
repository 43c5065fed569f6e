#pragma once
// Pass 4: the composite (technique §4.3 final combination, §5), the mesh on screen:
//   in:  per object its diffusion (Σ_levels weight ⊙ level, UV space; UvLevels), coverage
//        and nearest-covered map (seam renormalisation; UvLayout), its material, the frame's
//        lighting; with transmission its irradiance levels (UvLevels), widest stretch level
//        (UvLayout) and the frame's translucent shadow maps (technique §6.4)
//   out: (diffusion + transmitted) × albedo^(1−mix) × ρdt(N·V) + KSK specular + rim →
//        linear HDR (RGBA16F) and depth; with profile "none" the dry baseline albedo·E
// With render.method "pre-integrated" the diffusion comes from the material's
// PreIntegratedTables and the mesh's curvature instead of UV space (a second program,
// composite.frag compiled with DERMIS_PRE_INTEGRATED, built by prepare()).
#include <vector>

#include "dermis/gl/Program.h"
#include "dermis/gl/Sampler.h"
#include "dermis/render/resources/Camera.h"
#include "dermis/render/resources/GpuScene.h"
#include "dermis/render/resources/PreIntegratedTables.h"
#include "dermis/render/resources/ShaderUniforms.h"
#include "dermis/render/resources/Targets.h"

namespace dermis {

// The composite's outputs (composite.frag's VIEW_*).
enum class CompositeView {
    Final = 0,
    Diffuse = 1,
    Specular = 2,
    R = 3,
    G = 4,
    B = 5,
    Transmission = 6,  // the transmitted light alone, as it adds to the final image
    Thickness = 7      // level 0's thickness encoding exp(−k·t), grey
};

class CompositePass {
public:
    explicit CompositePass(const gl::ShaderLibrary& library);
    struct ObjectInputs {
        const GpuObject* object;
        const GpuMaterial* gpuMaterial;
        const MaterialDesc* material;
        const UvTargets* uv;  // null: profile "none" (per-pixel diffuse) or pre-integrated
        // render.method "pre-integrated": the material's tables (null: profile "none").
        const PreIntegratedTables* preIntegrated = nullptr;
    };
    // Builds the program `method` needs, if not built yet (shader errors throw here, not
    // in run()).
    void prepare(RenderMethod method);
    void run(const std::vector<ObjectInputs>& objects, const CameraMatrices& camera,
             const FrameLighting& lighting, const LookupTables& tables, const RenderDesc& render,
             CompositeView view, ScreenTargets& screen);

private:
    void setTransmission(const gl::Program& program, const ObjectInputs& o, int objectId,
                         const FrameLighting& lighting);
    void setPreIntegrated(const ObjectInputs& o, double unitsMm);
    const gl::ShaderLibrary& mLibrary;
    gl::Sampler mIsotropic;  // the per-term normal map reads (pre-integrated)
    gl::Program mComposite;
    gl::Program mPreIntegrated;  // built by prepare(PreIntegrated)
};

}  // namespace dermis
