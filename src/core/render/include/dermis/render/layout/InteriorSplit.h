#pragma once
// CPU layout maths, part 4: the blur chain's interior split, once per layout. Where every
// tap of an irradiance-chain pass lands inside the charts, seams = "mask" needs no mask:
// those texels take the cheaper unmasked kernel (BlurChainPass, through stencil bits).
#include <cstdint>
#include <vector>

#include "dermis/render/layout/UvPlan.h"

namespace dermis {

struct InteriorSplit {
    // Per texel (row 0 = GL's bottom row): bit 1 + p set where every tap of pass p, and its
    // bilinear footprint, lies inside the charts; 0 outside them. Bit 0 is the culling's.
    std::vector<uint8_t> stencilBits;
    int passes = 0;  // the passes that have a bit: the plan's first min(7, count)
};

// From the coverage (R, size², > 0.5 inside) and per texel the widest stretch any setting
// can space a pass by [texels per mm] (the maximum over the stretch levels and the mean).
InteriorSplit computeInteriorSplit(const std::vector<float>& coverage,
                                   const std::vector<float>& widestTexelsPerMm, int size,
                                   const UvPlan& plan);

}  // namespace dermis
