#pragma once
// A diffusion profile as a sum of Gaussians with shared variances and per-channel
// weights (technique §2.5–§2.7): R(r) ≈ Σ_i w_i ⊙ G(v_i, r), G(v, r) = exp(−r²/2v) / (2πv).
// Variances are in mm², weights are linear RGB. One blur hierarchy serves all three
// channels because the variances are shared.
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace dermis::physics {

struct GaussianTerm {
    double varianceMm2 = 0.0;    // v_i, mm²
    glm::dvec3 weightsRgb{0.0};  // w_i per channel, dimensionless
};

struct GaussianSum {
    std::vector<GaussianTerm> terms;  // sorted by increasing variance

    // 2D radial Gaussian G(v, r) with unit integral over the plane (technique §2.5).
    static double gaussian(double varianceMm2, double radiusMm);
    // Σ_i w_i G(v_i, r) for each channel, mm⁻².
    glm::dvec3 evaluate(double radiusMm) const;
    // Total diffuse reflectance R_d = ∫ 2πr R(r) dr = Σ_i w_i (technique §2.5).
    glm::dvec3 totalReflectance() const;
    // Per channel divide by Σ_i w_i so each channel sums to 1 (technique §4.3 step 2);
    // a channel whose weights sum to 0 is left at 0.
    GaussianSum normalizedToWhite() const;
    // Sorts terms by variance and checks v > 0, w ≥ 0, finite; throws dermis::Error
    // naming `what` on failure.
    void validate(const std::string& what) const;
    void sortByVariance();
};

// The six-Gaussian skin table of GPU Gems 3 ch. 14 (technique §2.7, book table).
GaussianSum gpuGems3SkinProfile();
// The GDC 2007 talk table (technique §2.7): widths are standard deviations, v = width².
GaussianSum gdc2007SkinProfile();

}  // namespace dermis::physics
