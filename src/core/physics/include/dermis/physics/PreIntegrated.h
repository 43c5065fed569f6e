#pragma once
// Pre-integrated skin (Penner & Borshukov, "Pre-Integrated Skin Shading", GPU Pro 2, 2011):
// the diffuse light a point of a sphere of radius r receives when its neighbours' light,
// lit at N·L = cos(θ + x) around a great circle through it, is spread by the diffusion
// profile along that ring,
//   D(θ, r) = ∫ cos⁺(θ + x) R(2r sin(x/2)) dx / ∫ R(2r sin(x/2)) dx,   x ∈ [−π, π],
// per colour channel, with the chord 2r sin(x/2) as the distance. The ring is a slice of the
// radial profile, so each Gaussian of the sum enters normalised in one dimension,
// exp(−d²/2v)/√(2πv), not in two. And the penumbra: a shadow edge blurred by the shadow
// filter into a ramp, whose hard edge the profile's 1-D marginal spreads per channel.
// render.method "pre-integrated" samples both LUTs (shaders/composite/composite.frag).
// Units mm, mm⁻¹.
#include <glm/vec3.hpp>
#include <vector>

#include "dermis/physics/GaussianSum.h"

namespace dermis::physics {

// D(θ, r) for each channel of `profile` at cosTheta = cos θ ∈ [−1, 1] and radiusMm > 0
// (+∞: max(cos θ, 0)). Tends to max(cos θ, 0) as r → ∞ and to 1/π as r → 0. A channel
// without weight reads max(cos θ, 0). Each term is integrated over arc length by composite
// Simpson on its own scale (out to a chord of 13 standard deviations, where it is below
// e⁻⁸⁴), so narrow and wide terms are both resolved.
glm::dvec3 preIntegratedDiffuse(const GaussianSum& profile, double cosTheta, double radiusMm);

// D over a grid that includes both ends of each axis: texel (i, j), row-major RGB,
// cos θ = −1 + 2i/(cosSize − 1) and curvature κ = maxCurvaturePerMm·j/(curvatureSize − 1)
// (radius 1/κ; row 0 is the flat surface, max(cos θ, 0)). A shader samples it at
// ((x·(n − 1) + ½)/n) for x = N·L·½ + ½ and x = κ/κmax. Sizes in [2, 4096],
// maxCurvaturePerMm finite and > 0; throws dermis::Error otherwise.
struct PreIntegratedLut {
    int cosSize = 0, curvatureSize = 0;
    double maxCurvaturePerMm = 0.0;
    std::vector<float> rgb;  // cosSize × curvatureSize × 3
};
PreIntegratedLut bakePreIntegratedLut(const GaussianSum& profile, int cosSize, int curvatureSize,
                                      double maxCurvaturePerMm);

// The penumbra (Penner 2011, "pre-integrated shadows"). Punctual lights cast hard
// shadows; the shadow filter (PCF over w mm on the surface) turns the edge into the ramp
// s(x) = clamp(x/w + ½, 0, 1). Reading s back as the position x = (s − ½)·w, the light the
// profile spreads across the hard edge is P(x) = Σ w_i Φ(x/σ_i) / Σ w_i (the 1-D marginal of
// each Gaussian). The LUT holds P renormalised to the ramp's ends,
// (P(x) − P(−w/2)) / (P(w/2) − P(−w/2)), so a fully lit point stays 1 and a fully shadowed
// one 0 whatever w: a filter much narrower than the profile carries no position to spread
// and the value tends to s; a wide one gives each channel its own scattered edge (red the
// softest). w = 0 reads s; w = ∞ reads the step at s = ½.
glm::dvec3 preIntegratedPenumbra(const GaussianSum& profile, double shadow, double penumbraMm);

// The penumbra over a grid with both ends: shadow s = i/(shadowSize − 1) and width
// w = scaleMm·u/(1 − u) at u = j/(widthSize − 1) (u = w/(w + scaleMm): the last row is w = ∞,
// so every width has a row above it). Same sizes as the diffuse LUT; scaleMm finite and > 0.
struct PenumbraLut {
    int shadowSize = 0, widthSize = 0;
    double scaleMm = 0.0;
    std::vector<float> rgb;  // shadowSize × widthSize × 3
};
PenumbraLut bakePenumbraLut(const GaussianSum& profile, int shadowSize, int widthSize,
                            double scaleMm);

// The widest standard deviation of the profile's terms, mm (0 for an empty profile): the
// scale of the penumbra LUT's width axis.
double widestSigmaMm(const GaussianSum& profile);

}  // namespace dermis::physics
