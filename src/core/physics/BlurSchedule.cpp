#include "dermis/physics/BlurSchedule.h"

#include <algorithm>
#include <cmath>

#include "dermis/base/Error.h"

namespace dermis::physics {

std::vector<BlurPass> scheduleBlurPasses(const LevelPlan& plan, double texelsPerMm, double maxRatio,
                                         double minSpacingTexels) {
    if (!(texelsPerMm > 0.0) || !(maxRatio > 1.0) || !(minSpacingTexels > 0.0))
        throw Error(
            "blur schedule: texels per mm ({}), ratio ({}) and spacing ({}) must be positive",
            texelsPerMm, maxRatio, minSpacingTexels);
    std::vector<BlurPass> passes;
    double reachedVarianceMm2 = 1.0 / (12.0 * texelsPerMm * texelsPerMm);
    const double minSigmaMm = minSpacingTexels / texelsPerMm;
    for (const auto& step : plan.steps) {
        if (step.level == 0) continue;
        double remaining = step.deltaVarianceMm2;
        bool first = true;
        // Guard against pathological inputs: the ladder at least doubles σ per pass.
        for (int guard = 0; remaining > 1e-12 && guard < 64; ++guard) {
            const double allowedSigma =
                std::max(minSigmaMm, maxRatio * std::sqrt(reachedVarianceMm2));
            const double delta = std::min(remaining, allowedSigma * allowedSigma);
            passes.push_back({step.level, std::sqrt(delta), first});
            reachedVarianceMm2 += delta;
            remaining -= delta;
            first = false;
        }
    }
    return passes;
}

}  // namespace dermis::physics
