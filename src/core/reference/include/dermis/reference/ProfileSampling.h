#pragma once
// The profile mode's radial sampling (docs/reference.md, "Profile mode"): dermis's own
// diffusion profile, a sum of Gaussians R_c(r) = Σ_i w_ic G(v_i, r) per channel c, as a
// separable BSSRDF's radial term. The exit point's distance from the entry point is drawn
// from R_c itself (a mixture: term i with probability w_ic / Σ_j w_jc, then a Rayleigh
// radius of variance v_i), so the estimator's weight for that channel is the constant R_d,c.
#include <glm/vec3.hpp>

#include "dermis/physics/GaussianSum.h"

namespace dermis::reference {

class ProfileSampler {
public:
    // Throws dermis::Error naming `what` for an invalid profile or one whose channels all
    // have zero weight.
    ProfileSampler(const physics::GaussianSum& profile, const char* what);

    // A radius in mm for channel c from (u1, u2) ∈ [0, 1)²; 0 for a channel of zero weight.
    double sampleRadiusMm(int channel, double u1, double u2) const;
    // The density of the sampled point over the plane, mm⁻²: R_c(r) / R_d,c (integrates to
    // 1 over the plane); 0 for a channel of zero weight.
    double planarPdf(int channel, double radiusMm) const;
    // planarPdf for the three channels at once (one evaluation of the profile).
    glm::dvec3 planarPdfRgb(double radiusMm) const;
    // The radius within which a fraction `fraction` of channel c's reflectance lies (the
    // probe rays' reach), mm.
    double radiusContainingMm(int channel, double fraction) const;

    const physics::GaussianSum& profile() const { return mProfile; }
    glm::dvec3 totalReflectance() const { return mTotal; }

private:
    physics::GaussianSum mProfile;
    glm::dvec3 mTotal{0.0};
};

}  // namespace dermis::reference
