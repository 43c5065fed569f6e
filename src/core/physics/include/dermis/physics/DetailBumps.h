#pragma once
// Tileable detail bumps (technique §7, after the GDC 2007 talk): heights from several small
// tiling height maps are added, then one normal is derived from the sum; the result is
// combined with the base normal map in tangent space. Plus a procedural pore tile so the
// feature runs without painted assets.
//
// Tangent space throughout: +x along +u, +y along +v, +z the base surface normal.
// Normals are unit vectors in [−1, 1]³, not [0, 1]-encoded texels.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace dermis::physics {

// The talk's bump normal from three height samples (technique §7):
//     n = normalize(h_c − h_o, s·(h_c − h_u), footprint · K)
//   heightCentre  h_c, the summed tile heights at uv;
//   heightOver    h_o, at uv + ddx(uv) (one pixel to the right);
//   heightUp      h_u, at uv + ddy(uv) (one pixel up);
//   aspect        s = |ddx uv| / |ddy uv|, which rescales the v difference to the u step;
//   footprintUv   |ddx uv|, the UV step between the samples;
//   strengthK     K, heights per UV unit that give a 45° slope: larger is flatter (the
//                 talk's 4048, perhaps meant as 4096).
// Dividing by the footprint, n ∝ (−∂h/∂u, −∂h/∂v, K): the true normal of the height
// field z = h(u, v)/K, exact for a linear ramp when ddx uv ∥ +u and ddy uv ∥ +v. When the
// screen axes are rotated against UV the x/y components come out in screen-derivative
// directions instead of tangent axes; the talk accepts that for small isotropic detail.
glm::dvec3 normalFromHeights(double heightCentre, double heightOver, double heightUp, double aspect,
                             double footprintUv, double strengthK);

// The exact tangent-space normal of the height field z = h(u, v)/K from its gradient
// (∂h/∂u, ∂h/∂v) in heights per UV unit: normalize(−∂h/∂u, −∂h/∂v, K).
glm::dvec3 normalFromHeightGradient(double dHeightDu, double dHeightDv, double strengthK);

// UDN blend (Unreal's "derivative" shortcut): normalize(base.xy + detail.xy, base.z).
// Cheap, flattens strong detail a little.
glm::dvec3 combineNormalsUdn(const glm::dvec3& base, const glm::dvec3& detail);

// Reoriented normal mapping (Barré-Brisebois & Hill 2012): rotates `detail` by the
// rotation that takes +z to `base`, so detail keeps its angle to the base normal.
// combineNormalsRnm(b, (0,0,1)) = b and combineNormalsRnm((0,0,1), d) = d.
glm::dvec3 combineNormalsRnm(const glm::dvec3& base, const glm::dvec3& detail);

// --- Procedural pore tile ---------------------------------------------------------------
//
// Generator: a height field on the unit torus (period 1 in u and v), so a tile repeats
// without seams.
//   pores:   a jittered grid of cellsPerSide² cells with one pore per cell, whose
//            position, radius and depth come from a hash of the (wrapped) cell index and
//            the seed. Each pore is a Gaussian pit p = depth · exp(−d²/(2r²)), d the
//            distance on the torus; pits combine as Π(1 − p), so overlapping pits deepen
//            without going below 0. Pits within ±3 cells are multiplied in, which is
//            exact to ~1e-7 because r ≤ 0.35 · 1.5 cell.
//   texture: periodic value noise (a hashed lattice with quintic interpolation, lattice
//            sizes noiseCells·2^k wrapped modulo themselves), octaves halving in
//            amplitude, normalised to [0, 1].
//   height = (1 − noiseAmount) · pores + noiseAmount · texture ∈ [0, 1], 1 = skin surface.
// Deterministic across platforms: integer hashing only, no <random> distributions.
struct PoreTileParams {
    int cellsPerSide = 24;          // pores per tile side (≥ 8)
    double poreRadiusCells = 0.18;  // mean pit radius (Gaussian σ) in cells, (0, 0.35]
    double radiusJitter = 0.3;      // radius varies by ±this fraction, [0, 0.5]
    double positionJitter = 0.8;    // pore offset within its cell, fraction of a cell [0, 1]
    double depthMin = 0.5;          // pit depth drawn from [depthMin, 1]
    int noiseCells = 8;             // lattice size of the first value-noise octave (≥ 1)
    int noiseOctaves = 3;           // ≥ 1
    double noiseAmount = 0.25;      // share of the value noise in the height, [0, 1]
};

// The height at (u, v), periodic with period 1 in both. seed selects the pattern.
double poreHeight(double u, double v, std::uint32_t seed, const PoreTileParams& params = {});

// A sizeTexels² tile, row-major, texel (i, j) sampled at its centre ((i + ½)/size,
// (j + ½)/size), so texel 0 and texel size − 1 are neighbours across the wrap.
std::vector<float> makePoreTile(int sizeTexels, std::uint32_t seed,
                                const PoreTileParams& params = {});

}  // namespace dermis::physics
