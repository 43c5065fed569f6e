#include "dermis/render/layout/UvPlan.h"

#include <algorithm>
#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/physics/Transmission.h"
#include "dermis/scene/Limits.h"

namespace dermis {

UvPlan planUvLevels(const physics::GaussianSum& profile, double texelsPerMm) {
    UvPlan p;
    if (profile.terms.empty()) return p;
    // Terms narrower than half a texel are below what the texture resolves: they read
    // the unblurred level 0 (the book's σ = 0.08 mm term at 1024², technique §2.8).
    const double halfTexelMm = 0.5 / std::max(texelsPerMm, 1e-9);
    p.plan = physics::planLevels(profile, halfTexelMm * halfTexelMm);
    p.passes = physics::scheduleBlurPasses(p.plan, texelsPerMm);
    const physics::GaussianSum white = profile.normalizedToWhite();
    p.levelWeights.assign(p.plan.steps.size(), glm::vec3(0.0f));
    for (size_t i = 0; i < white.terms.size(); ++i)
        p.levelWeights[p.plan.termLevel[i]] += glm::vec3(white.terms[i].weightsRgb);
    p.dilationReachMm = 3.0 * std::sqrt(white.terms.back().varianceMm2);
    for (int term : physics::transmittingTerms(white)) {
        const int level = p.plan.termLevel[term];
        p.transmitTerms.push_back({.level = level,
                                   .thicknessLevel = std::max(level - 1, 0),
                                   .weight = glm::vec3(white.terms[term].weightsRgb),
                                   .varianceMm2 = float(white.terms[term].varianceMm2)});
    }
    DERMIS_ASSERT(p.levelCount() <= kMaxIrradianceLevels);
    return p;
}

}  // namespace dermis
