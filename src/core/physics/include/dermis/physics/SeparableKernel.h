#pragma once
// The 1-D kernel of screen-space separable subsurface scattering (Jimenez, Zsolnai, Jarabo,
// Freude, Auzinger, Wu, von der Pahlen, Wimmer & Gutierrez, "Separable Subsurface
// Scattering", Computer Graphics Forum 2015): the diffusion profile's separable
// approximation as one kernel run along x, then along y, in millimetres on the surface.
// For a sum of Gaussians the separable form is exact per term, and the kernel is the profile's
// 1-D marginal, Σ_i w_i exp(−x²/2v_i)/√(2πv_i), per channel normalised to white.
// The building block of render.method "screen-space" (issue 22); no pass reads it yet.
// Units mm.
#include <glm/vec3.hpp>
#include <vector>

#include "dermis/physics/GaussianSum.h"

namespace dermis::physics {

struct SeparableKernel {
    std::vector<double> offsetsMm;       // ascending, symmetric about 0, the centre tap at 0
    std::vector<glm::dvec3> weightsRgb;  // per tap; each channel sums to 1
    double rangeMm = 0.0;                // the outermost offset
};

// `taps` (odd, 3 to 101) offsets x_k = R·sign(t)·t² at t evenly spaced over [−1, 1], denser
// near the centre where the narrow terms live (Jimenez et al.'s spacing), out to the range
// R = `rangeSigmas` × the profile's widest σ. Each tap weighs the profile's exact mass
// between the midpoints to its neighbours (the outermost taps also the tails beyond), so a
// step convolved with the kernel equals the profile's step response Σ w_i Φ(x/σ_i)
// exactly at every midpoint and is off by at most one interval's mass between them. A
// channel with no weight gets the centre tap alone. Throws dermis::Error for an even or
// out-of-range tap count, a range that is not finite and > 0, or an empty profile.
SeparableKernel buildSeparableKernel(const GaussianSum& profile, int taps,
                                     double rangeSigmas = 3.0);

// The profile's step response per channel: the share of its 1-D marginal below x,
// Σ_i w_i Φ(x/σ_i) / Σ_i w_i (a channel with no weight: the unit step).
glm::dvec3 profileStepResponse(const GaussianSum& profile, double xMm);

// Jimenez et al.'s kernel sizes: 11 (low), 17 (medium) and 25 (high quality) taps.
inline constexpr int kSeparableKernelPresets[] = {11, 17, 25};

}  // namespace dermis::physics
