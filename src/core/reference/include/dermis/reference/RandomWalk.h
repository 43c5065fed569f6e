#pragma once
// Radiative transfer inside a closed medium by an analog random walk, one colour channel
// at a time (docs/reference.md, "Volume mode"): exponential free flights of mean 1/σt,
// survival with the single-scattering albedo at each collision (no weight, so no bounce
// cap biases a high albedo), Henyey–Greenstein scattering, and at the boundary the exact
// Fresnel reflectance of a smooth dielectric of the medium's ior, chosen stochastically
// (reflect with probability F, total internal reflection included; ior 1 passes straight
// through). Every number drawn comes from the caller's generator, so a walk depends on
// its stream only.
#include <cstdint>
#include <glm/vec3.hpp>

#include "dermis/physics/Sampling.h"
#include "dermis/reference/Boundary.h"
#include "dermis/reference/Medium.h"

namespace dermis::reference {

// Unpolarised Fresnel reflectance of a smooth interface for light arriving at cosine
// cosIncident (> 0) from the side of index n_i, where etaRatio = n_t / n_i; 1 past the
// critical angle.
double fresnelDielectric(double cosIncident, double etaRatio);

// A direction after a smooth interface: propagation direction `direction`, `normal` the
// unit normal on the side the light comes from (dot(direction, normal) < 0), and
// etaRatio = n_i / n_t. Precondition: no total internal reflection.
glm::dvec3 refractDirection(const glm::dvec3& direction, const glm::dvec3& normal, double etaRatio);
glm::dvec3 reflectDirection(const glm::dvec3& direction, const glm::dvec3& normal);

// Light arriving from outside at a boundary point: reflected (with the Fresnel probability)
// or refracted into the medium.
struct Entry {
    bool entered = false;
    glm::dvec3 direction{0.0};  // inside when entered, else the reflected direction outside
};
Entry enterMedium(const glm::dvec3& direction, const glm::dvec3& outwardNormal, double ior,
                  double u);

// A cap that a walk of a physical medium does not reach: it stops walks that would never
// end (albedo 1 in an unbounded medium), and WalkResult says so rather than counting them
// as absorbed.
struct WalkLimits {
    uint64_t maxCollisions = 10'000'000;
};

enum class WalkEnd { Escaped, Absorbed, Truncated };

struct WalkResult {
    WalkEnd end = WalkEnd::Absorbed;
    glm::dvec3 positionMm{0.0};  // where it left (Escaped) or stopped
    glm::dvec3 direction{0.0};   // outside, after refraction (Escaped)
    glm::dvec3 normal{0.0};      // the boundary's outward normal where it left (Escaped)
    uint32_t triangle = 0;       // the boundary's triangle where it left (Escaped)
    uint64_t collisions = 0;
    uint64_t internalReflections = 0;
};

// Walks from `startMm` along unit `direction` (into the medium) until the light leaves, is
// absorbed, or the limit stops it. startsOnSurface: the start is a point of the boundary
// (where the light entered), not one inside.
WalkResult walk(const Boundary& boundary, const ChannelMedium& medium, const glm::dvec3& startMm,
                const glm::dvec3& direction, physics::Pcg32& rng, const WalkLimits& limits = {},
                bool startsOnSurface = true);

// All three colour channels on one walk (spectral MIS, after Wilkie et al. 2014's hero
// wavelength and the "chromatic" walks of production renderers): the flights are drawn with
// one channel's σt, chosen uniformly, and each channel's weight is its path's contribution
// over the average of the three channels' path densities (the balance heuristic: before
// the roulette's division a weight never exceeds 3 α_c^n). Collisions multiply the weights by the
// albedo instead of absorbing; Russian roulette on the largest weight ends a walk without bias once
// every channel is faint. The boundary, the phase function and the limit are walk()'s. Unbiased for
// every channel: the mean weight of channel c is what walk() with medium.channel(c) gives as an
// escape probability.
struct SpectralWalkResult {
    WalkEnd end = WalkEnd::Absorbed;
    glm::dvec3 weight{0.0};  // per channel, where the walk escaped; 0 otherwise
    glm::dvec3 positionMm{0.0};
    glm::dvec3 direction{0.0};
    glm::dvec3 normal{0.0};
    uint32_t triangle = 0;
    uint64_t collisions = 0;
};
SpectralWalkResult walkSpectral(const Boundary& boundary, const VolumeMedium& medium,
                                const glm::dvec3& startMm, const glm::dvec3& direction,
                                physics::Pcg32& rng, const WalkLimits& limits = {},
                                bool startsOnSurface = true);

// R∞: the fraction of light entering a semi-infinite slab of `medium` that leaves it
// again, under the volume mode's diffuse coupling (entry directions of density
// cos θ (1 − F(cos θ)) / (c π), Medium.h), from `walks` walks of the streams of `seed`:
// the same number every call. Lengths drop out. Its standard error is below
// 0.5 / √walks.
double semiInfiniteReflectance(const ChannelMedium& medium, size_t walks, uint64_t seed = 1);

}  // namespace dermis::reference
