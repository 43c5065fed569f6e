#include "dermis/render/layout/InteriorSplit.h"

#include <algorithm>

#include "dermis/base/Error.h"
#include "dermis/physics/BlurKernel.h"
#include "dermis/render/layout/NearestCovered.h"

namespace dermis {

InteriorSplit computeInteriorSplit(const std::vector<float>& coverage,
                                   const std::vector<float>& widestTexelsPerMm, int size,
                                   const UvPlan& plan) {
    DERMIS_ASSERT(size > 0 && coverage.size() == size_t(size) * size &&
                  widestTexelsPerMm.size() == coverage.size());
    // Texels from each covered texel to the nearest uncovered one (0 outside).
    std::vector<float> uncovered(coverage.size());
    for (size_t i = 0; i < coverage.size(); ++i) uncovered[i] = coverage[i] > 0.5f ? 0.0f : 1.0f;
    const std::vector<float> toUncovered = computeNearestCovered(uncovered, size, 0.0);
    InteriorSplit out;
    out.passes = std::min(int(plan.passes.size()), 7);
    out.stencilBits.assign(coverage.size(), 0);
    for (size_t i = 0; i < coverage.size(); ++i) {
        if (coverage[i] <= 0.5f) continue;
        const bool none = toUncovered[i * 4 + 0] == 0.0f && toUncovered[i * 4 + 1] == 0.0f;
        const double interior = none ? 1e30 : double(toUncovered[i * 4 + 3]);
        for (int p = 0; p < out.passes; ++p) {
            // The outermost taps sit 3 spacings away; their bilinear footprints reach one
            // texel further along each axis (√2 across the diagonal).
            const double extent = 3.0 * plan.passes[size_t(p)].deltaSigmaMm *
                                      physics::kSpacingCompensation * widestTexelsPerMm[i] +
                                  1.5;
            if (interior > extent) out.stencilBits[i] |= uint8_t(2u << p);
        }
    }
    return out;
}

}  // namespace dermis
