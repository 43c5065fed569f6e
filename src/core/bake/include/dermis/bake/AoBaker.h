#pragma once
// Ambient-occlusion bake: a mesh → a UV-space map of ambient visibility (docs/ao-bake.md).
//
// What one texel holds: the cosine-weighted fraction of the hemisphere above the surface
// point that maps to the texel centre through the mesh's UVs, from which a ray escapes
// without hitting the mesh within `maxDistance`,
//     V(p) = (1/π) ∫_{H(n)} [ray p→ω is free for t < maxDistance] (n·ω) dω,
// estimated by Monte Carlo with cosine-distributed directions, so V = 1 − hits / rays
// (no weights: the cosine is in the distribution). 1 = unoccluded, 0 = fully enclosed.
// This is the factor by which a uniform environment ("ambient" in the scene file)
// lights a Lambertian point, so the renderer multiplies ambient by it (linear, not sRGB).
//
// How:
//  1. Rasterise every triangle in UV space (pixel x = u·W, y = v·H; glTF's v, so v = 0 is
//     row 0, the top row): a texel belongs to a triangle when its centre lies inside it.
//     Where UV triangles overlap (mirrored charts), the later triangle in index order wins,
//     so the result does not depend on threads. Parts of the UV plane outside [0, 1]² are
//     not baked (no wrapping).
//  2. For each covered texel: the barycentric point on the triangle (object space) and the
//     interpolated, normalised vertex normal n; rays start at p + bias·n.
//  3. Directions: cosine-weighted on the hemisphere around n (Malley's method: a
//     Shirley–Chiu concentric-disk point lifted to the hemisphere). The unit-square points
//     are jittered-stratified (a ⌊√N⌋² grid, the remaining rays uniform), which is unbiased
//     and never has more variance than independent samples, so a binomial σ is an upper
//     bound for the error (the test relies on this).
//  4. Every texel draws from its own PCG32 stream, seeded from (seed, texel index): the
//     image is identical for any thread count.
//  5. Uncovered texels next to covered ones are dilated `dilateTexels` rings outward (each
//     ring the mean of its already-filled 8-neighbours), so bilinear lookups and mipmaps at
//     chart borders do not pull in the background. Texels farther out stay 1.
//
// Rays are traced with Embree 3 (any-hit occlusion queries); hits on back faces count.
// All failures are dermis::Error naming the mesh: no triangles, indices out of
// range, non-finite positions or a bounding-box diagonal ≥ 1e30 (float rays would
// overflow), options out of range, no texel centre inside any UV triangle, Embree errors.
// Meshes without UVs are rejected by io::loadMesh already.
#include <cstdint>
#include <functional>

#include "dermis/asset/Image.h"
#include "dermis/asset/Mesh.h"

namespace dermis::bake {

// Option limits, shared with `dermis bake ao`'s flag checks. 8192² texels take 512 MiB
// (float visibility + a triangle index per texel).
inline constexpr int kMaxAoSizeTexels = 8192;
inline constexpr int kMaxAoRaysPerTexel = 65536;
inline constexpr int kMaxAoDilateTexels = 64;

struct AoBakeOptions {
    // Width and height of the square map, texels. [1, 8192]; default 1024.
    int sizeTexels = 1024;
    // Rays per covered texel. [1, 65536]; default 128 (σ ≤ 0.044 per texel, ~0.02 where
    // stratification helps, i.e. smooth occluders).
    int raysPerTexel = 128;
    // Hits farther than this along the ray do not occlude. Object-space scene units,
    // ≥ 0; 0 (default) = 0.5 × the bounding-box diagonal, i.e. the object occludes itself
    // at any distance that matters while a mesh's far side does not darken thin parts
    // forever. Use a small value for contact-only ("local") occlusion.
    double maxDistance = 0.0;
    // Ray origins are offset this far along the normal so a ray does not hit the triangle
    // it starts on (float rounding). Object-space scene units, ≥ 0; 0 (default) = 1e-4 ×
    // the bounding-box diagonal (0.0013 units ≈ 0.02 mm on the head, far above float error).
    double bias = 0.0;
    // Rings of texels filled outside the chart borders. [0, 64]; default 4 (enough for a
    // bilinear lookup three mip levels down).
    int dilateTexels = 4;
    // Seed of the per-texel random streams; the same seed gives the same image.
    uint64_t seed = 1;
    // Worker threads; 0 (default) = std::thread::hardware_concurrency(). Does not change
    // the result.
    int threads = 0;
    // Called on the calling thread with the fraction of rays done in [0, 1], about ten
    // times a second and once with 1 at the end. May be empty.
    std::function<void(double fraction)> progress;
};

struct AoBakeResult {
    ImageF visibility;          // sizeTexels², 1 channel, linear ambient visibility in [0, 1]
    int64_t coveredTexels = 0;  // texels whose centre lies in a UV triangle (rays cast from each)
    int64_t dilatedTexels = 0;  // texels filled by dilation
    double maxDistance = 0.0;   // the value used (after resolving 0), scene units
    double bias = 0.0;          // the value used, scene units
};

// The bake in float (for tests and callers that want more than 8 bits). Throws Error.
AoBakeResult computeAmbientOcclusion(const Mesh& mesh, const AoBakeOptions& options);

// Visibility → 8-bit grey (round(255·V), clamped), linear as the renderer expects AO maps.
Image8 toAo8(const ImageF& visibility);

// computeAmbientOcclusion, then toAo8: the R8 map `dermis bake ao` writes.
Image8 bakeAmbientOcclusion(const Mesh& mesh, const AoBakeOptions& options);

}  // namespace dermis::bake
