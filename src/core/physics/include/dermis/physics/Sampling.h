#pragma once
// Random numbers and direction sampling shared by the CPU Monte Carlo code (the AO baker,
// the reference renderer's transport): a PCG32 stream per work item, so a result depends
// on the seed and the item only, never on the thread that ran it.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace dermis::physics {

// PCG32 (O'Neill 2014, pcg_basic.c): one independent stream per work item, selected by
// `stream`.
class Pcg32 {
public:
    Pcg32(uint64_t initState, uint64_t stream) : mInc((stream << 1u) | 1u) {
        next();
        mState += initState;
        next();
    }
    uint32_t next() {
        const uint64_t old = mState;
        mState = old * 6364136223846793005ULL + mInc;
        const uint32_t xorShifted = uint32_t(((old >> 18u) ^ old) >> 27u);
        const uint32_t rot = uint32_t(old >> 59u);
        return (xorShifted >> rot) | (xorShifted << ((32u - rot) & 31u));
    }
    // Uniform in [0, 1): 32 random bits scaled by 2^-32, exact in double.
    double uniform() { return double(next()) * 0x1p-32; }

private:
    uint64_t mState = 0;
    uint64_t mInc;
};

// SplitMix64 finaliser: spreads nearby seeds over the whole state space.
constexpr uint64_t mixSeed(uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

// The generator of work item `item` under `seed`: the same numbers whichever thread asks.
inline Pcg32 streamFor(uint64_t seed, uint64_t item) {
    return Pcg32(mixSeed(mixSeed(seed) ^ item), item);
}

// Shirley & Chiu 1997 concentric map, [0, 1)² → unit disk, area-preserving; pbrt-v4's form.
glm::dvec2 concentricDisk(double u1, double u2);

// Malley's method: a uniform disk point lifted onto the +z hemisphere, density cosθ/π.
glm::dvec3 cosineHemisphere(double u1, double u2);

// A uniform direction on the unit sphere, density 1/4π.
glm::dvec3 uniformSphere(double u1, double u2);

// Orthonormal basis (t, b) around unit n without a branch on a "helper" axis (Duff et al.,
// "Building an Orthonormal Basis, Revisited", JCGT 2017).
void basisAround(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b);

// Henyey–Greenstein phase function in propagation directions: cosTheta is the cosine
// between the direction before and after the scattering, g ∈ (−1, 1) its mean (g > 0
// forward). p(cosθ) = (1 − g²) / (4π (1 + g² − 2g cosθ)^{3/2}), normalised over the sphere.
double henyeyGreenstein(double cosTheta, double g);
// A new propagation direction for unit `direction`, distributed as henyeyGreenstein.
glm::dvec3 sampleHenyeyGreenstein(const glm::dvec3& direction, double g, double u1, double u2);

}  // namespace dermis::physics
