#pragma once
// The stretch pass (technique §3.3), once per rigid mesh and irradiance size:
//   in:  the mesh rasterised at its UVs (GpuObject), units_mm
//   out: (UvLayout) stretch level 0, S = 1/|∂P/∂x_tex| in texels per mm along U and V (RG16F; into
//        the stretch scratch when it is dilated afterwards), the chart coverage mask,
//        the mean stretch over the charts (for the uniform-blur comparison) and the
//        nearest-covered-texel map (seam dilation, the composite's sliver fallback)
// Throws dermis::Error when the mesh covers no texel of its UV space.
#include <vector>

#include "dermis/gl/Program.h"
#include "dermis/render/resources/GpuScene.h"
#include "dermis/render/resources/Targets.h"

namespace dermis {

class StretchPass {
public:
    explicit StretchPass(const gl::ShaderLibrary& library);
    // What a layout run read back (size² texels, row 0 = GL's bottom row): the coverage
    // (R) and the undilated stretch level 0 (RG, texels per mm), for the renderer's other
    // per-layout work (the culling's tile reach, the blur chain's interior split).
    struct LayoutReadback {
        std::vector<float> coverage;
        std::vector<float> stretch;
    };
    // Seams::Dilated: stretch level 0 is drawn into the scratch target, for the seam
    // dilation to fill into level 0; Seams::AsDrawn: into level 0 itself.
    enum class Seams { AsDrawn, Dilated };
    // Redraw::Level0Only (a deforming mesh's per-frame rerun): only stretch level 0 is
    // redrawn; coverage, the nearest-covered map and the mean stretch stay those of the
    // layout (the UVs do not move), which also keeps render() free of this pass's
    // readbacks and errors; the readback returned is then empty.
    enum class Redraw { Layout, Level0Only };
    struct Inputs {
        const GpuObject& object;
        double unitsMm;
        const UvPlan& plan;  // the dilation reach of the nearest-covered map
        Seams seams = Seams::AsDrawn;
        Redraw redraw = Redraw::Layout;
    };
    // Writes layout's stretch level 0 (or scratch), coverage, mean stretch and
    // nearest-covered map (with Redraw::Level0Only the stretch alone).
    LayoutReadback run(const Inputs& in, UvLayout& layout);

private:
    gl::Program mStretch;
};

}  // namespace dermis
