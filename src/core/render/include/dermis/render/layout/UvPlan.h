#pragma once
// CPU layout maths, part 1: the level hierarchy of one object's UV targets, from its profile
// and its texels per mm (technique §2.8, §4.3, §6.4). No GL: the renderer allocates the
// targets from it (resources/Targets.h) and the passes read it.
#include <glm/vec3.hpp>
#include <vector>

#include "dermis/physics/BlurSchedule.h"
#include "dermis/physics/GaussianSum.h"

namespace dermis {

// What the level hierarchy of one object needs: from its profile and texel size.
struct UvPlan {
    physics::LevelPlan plan;                // which level each profile term reads
    std::vector<physics::BlurPass> passes;  // the separable passes that build levels 1..k
    // Per level, the sum of the profile weights w_i/Σw (per channel, technique §4.3 step 2)
    // of the terms that read it: what the level adds to the diffusion.
    std::vector<glm::vec3> levelWeights;
    double dilationReachMm = 0.0;  // 3σ of the widest term (seams = "dilate")
    // The terms that carry light through thin parts (physics/Transmission.h): each is
    // fetched at the light-facing point's uv from its level, faded by the thickness that
    // the level below it blurred (technique §6.4: G4 with level 3's alpha, and so on).
    struct TransmitTerm {
        int level = 0;           // the level holding this term's convolved irradiance
        int thicknessLevel = 0;  // the level whose alpha gives its thickness
        glm::vec3 weight{0.0f};  // w_i/Σw per channel (the white-normalised weight)
        float varianceMm2 = 0.0f;
    };
    std::vector<TransmitTerm> transmitTerms;
    int levelCount() const { return static_cast<int>(plan.steps.size()); }  // steps[0] = level 0
};

// The plan for `profile` at `texelsPerMm` (the object's UV texels per mm at this size):
// terms narrower than half a texel read the unblurred level 0; an empty profile gives an
// empty plan (no levels).
UvPlan planUvLevels(const physics::GaussianSum& profile, double texelsPerMm);

}  // namespace dermis
