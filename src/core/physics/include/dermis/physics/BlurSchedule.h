#pragma once
// How many separable passes each blur level takes (technique §3.1, §2.8).
//
// A 7-tap kernel with taps one σ apart is a Gaussian only if the signal it samples is
// already smooth at that spacing: the book's ladder keeps every step within ~1.4–1.7× the
// width already reached, which is what makes 7 taps enough. A profile with a larger
// jump — a single wide Gaussian, or a custom profile whose first term is far wider than
// a texel — would sample the raw irradiance with a comb of 7 sparse taps. We split such a
// step into several passes whose variances add up to the step's (variances add, technique
// §2.5), each no wider than `maxRatio` × the width already reached (or `minSpacingTexels`).
#include <vector>

#include "dermis/physics/BlurKernel.h"

namespace dermis::physics {

struct BlurPass {
    int level = 0;              // the level this pass writes (≥ 1)
    double deltaSigmaMm = 0.0;  // σ of this pass
    bool firstOfLevel = true;   // reads level − 1 (else the level itself, refining it)
};

// `texelsPerMm`: the texture's typical stretch. The raw irradiance is treated as a box
// filter of one texel (variance 1/12 texel²).
std::vector<BlurPass> scheduleBlurPasses(const LevelPlan& plan, double texelsPerMm,
                                         double maxRatio = 2.0, double minSpacingTexels = 1.5);

}  // namespace dermis::physics
