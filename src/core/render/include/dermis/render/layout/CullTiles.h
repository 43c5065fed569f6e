#pragma once
// CPU layout maths, part 2: the tiles of texture-space culling (docs/architecture.md
// "Culling and LOD"), computed once per layout from the stretch pass's readback; the
// VisibilityPass uploads them and marks and dilates tiles on the GPU every frame.
#include <cstdint>
#include <vector>

#include "dermis/render/layout/UvPlan.h"

namespace dermis {

// Tiles per side of the culling masks: a tile is ≥ 4 texels and there are at most 128 per
// side (8 texels at 1024², 16 at 2048²).
int cullTilesPerSide(int sizeTexels);

// The share of a texel's diffusion that may come from beyond the culling's reach (from texels
// not computed this frame): 1/512, half a step of 8-bit output.
inline constexpr double kCullTolerance = 1.0 / 512.0;

// The tile reach of one UV target (CPU, once per layout), from its coverage (R, size²) and
// level-0 stretch (RG texels/mm, size²): per tile the Chebyshev radius in tiles that the
// chain carries light over, `chainReachMm` [mm] at the largest mean stretch of the tile's
// 3 × 3 neighbourhood plus `extraTexels`, rounded up to tiles, + 1 (the texel's place in
// its tile).
struct CullTiles {
    std::vector<uint8_t> reachTiles;      // tilesPerSide², row 0 = v = 0
    std::vector<uint32_t> coveredTexels;  // per tile
    int maxReachTiles = 0;
};
CullTiles computeCullTiles(const std::vector<float>& coverage, const std::vector<float>& stretch,
                           int sizeTexels, int tilesPerSide, double chainReachMm,
                           double extraTexels);
// The plan's chain reach in mm: the radius outside which kCullTolerance of the diffusion
// lies (at most the passes' support), and the texels added regardless of stretch.
double chainReachMm(const UvPlan& plan);
double chainReachExtraTexels(const UvPlan& plan);

}  // namespace dermis
