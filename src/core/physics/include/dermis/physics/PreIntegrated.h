#pragma once
// Pre-integrated skin (Penner & Borshukov, "Pre-Integrated Skin Shading", GPU Pro 2, 2011):
// the diffuse light a point of a sphere of radius r receives when its neighbours' light,
// lit at N·L = cos(θ + x) around a great circle through it, is spread by the diffusion
// profile along that ring,
//   D(θ, r) = ∫ cos⁺(θ + x) R(2r sin(x/2)) dx / ∫ R(2r sin(x/2)) dx,   x ∈ [−π, π],
// per colour channel, with the chord 2r sin(x/2) as the distance. The ring is a slice of the
// radial profile, so each Gaussian of the sum enters normalised in one dimension,
// exp(−d²/2v)/√(2πv), not in two. The building block of a pre-integrated render method
// (the LUT its shader would read over N·L and curvature); no render path reads it yet.
// Units mm, mm⁻¹.
#include <glm/vec3.hpp>
#include <vector>

#include "dermis/physics/GaussianSum.h"

namespace dermis::physics {

// D(θ, r) for each channel of `profile` at cosTheta = cos θ ∈ [−1, 1] and radiusMm > 0.
// Tends to max(cos θ, 0) as r → ∞ and to 1/π as r → 0. A channel without weight reads
// max(cos θ, 0). Each term is integrated over arc length by composite Simpson on its own
// scale (out to a chord of 13 standard deviations, where it is below e⁻⁸⁴), so narrow and
// wide terms are both resolved.
glm::dvec3 preIntegratedDiffuse(const GaussianSum& profile, double cosTheta, double radiusMm);

// D over a grid: texel (i, j), row-major RGB, cos θ = −1 + 2(i + ½)/cosSize and curvature
// κ = maxCurvaturePerMm·(j + ½)/curvatureSize (radius 1/κ): the LUT a shader samples at
// (N·L·½ + ½, κ/κmax). Sizes in [2, 4096], maxCurvaturePerMm finite and > 0; throws
// dermis::Error otherwise.
struct PreIntegratedLut {
    int cosSize = 0, curvatureSize = 0;
    double maxCurvaturePerMm = 0.0;
    std::vector<float> rgb;  // cosSize × curvatureSize × 3
};
PreIntegratedLut bakePreIntegratedLut(const GaussianSum& profile, int cosSize, int curvatureSize,
                                      double maxCurvaturePerMm);

}  // namespace dermis::physics
