// The CPU layout maths of render/layout/ (no GL): the level plan, the nearest covered
// texel, the culling's reach and tile radii, and the blur chain's interior split, each
// against a direct computation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dermis/physics/BlurKernel.h"
#include "dermis/render/layout/CullTiles.h"
#include "dermis/render/layout/InteriorSplit.h"
#include "dermis/render/layout/NearestCovered.h"
#include "dermis/render/layout/UvPlan.h"

namespace dermis {
namespace {

// ---- the level plan ---------------------------------------------------------------

TEST(UvPlan, LevelWeightsAreTheWhiteNormalisedProfile) {
    const UvPlan p = planUvLevels(physics::gpuGems3SkinProfile(), 3.3);
    ASSERT_GE(p.levelCount(), 2);
    ASSERT_EQ(p.levelWeights.size(), size_t(p.levelCount()));
    glm::vec3 sum(0.0f);
    for (const auto& w : p.levelWeights) sum += w;
    EXPECT_NEAR(sum.r, 1.0f, 1e-5f);
    EXPECT_NEAR(sum.g, 1.0f, 1e-5f);
    EXPECT_NEAR(sum.b, 1.0f, 1e-5f);
    // Every pass writes a level that exists, the first of each level reads the one below.
    for (const auto& pass : p.passes) {
        EXPECT_GE(pass.level, 1);
        EXPECT_LT(pass.level, p.levelCount());
    }
    EXPECT_NEAR(p.dilationReachMm, 3.0 * std::sqrt(7.41), 1e-3);
}

TEST(UvPlan, TermsNarrowerThanHalfATexelReadLevelZero) {
    // σ = 0.08 mm (the book's narrowest term) against half a texel of 0.5 / 3.3 = 0.15 mm at
    // 3.3 texels/mm: level 0. At 20 texels/mm half a texel is 0.025 mm: blurred.
    const physics::GaussianSum profile{{{0.0064, {1.0, 1.0, 1.0}}, {1.0, {1.0, 1.0, 1.0}}}};
    EXPECT_EQ(planUvLevels(profile, 3.3).plan.termLevel[0], 0);
    EXPECT_GE(planUvLevels(profile, 20.0).plan.termLevel[0], 1);
    EXPECT_EQ(planUvLevels(physics::GaussianSum{}, 3.3).levelCount(), 0);
}

// ---- the nearest covered texel ------------------------------------------------------

// A mask with charts of several shapes: a disc, a thin diagonal, a lone texel.
std::vector<float> someCharts(int size) {
    std::vector<float> c(size_t(size) * size, 0.0f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double dx = x - 0.3 * size, dy = y - 0.35 * size;
            const bool disc = dx * dx + dy * dy < 0.04 * size * size;
            const bool diagonal = std::abs(x - y - size / 4) <= 0 && x > size / 2;
            const bool lone = x == size - 3 && y == 2;
            c[size_t(y) * size + x] = disc || diagonal || lone ? 1.0f : 0.0f;
        }
    return c;
}

TEST(NearestCovered, IsTheExactEuclideanDistanceTransform) {
    const int size = 48;
    const std::vector<float> coverage = someCharts(size);
    const double reach = 5.0;
    const std::vector<float> out = computeNearestCovered(coverage, size, reach);
    ASSERT_EQ(out.size(), coverage.size() * 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            double best = std::numeric_limits<double>::infinity();
            for (int v = 0; v < size; ++v)
                for (int u = 0; u < size; ++u)
                    if (coverage[size_t(v) * size + u] > 0.5f)
                        best = std::min(best, std::hypot(double(u - x), double(v - y)));
            const float* o = &out[(size_t(y) * size + x) * 4];
            ASSERT_NEAR(o[3], best, 1e-4) << "texel " << x << ", " << y;
            // The uv names a covered texel at that distance.
            const int u = int(std::floor(o[0] * size)), v = int(std::floor(o[1] * size));
            ASSERT_GT(coverage[size_t(v) * size + u], 0.5f) << "texel " << x << ", " << y;
            EXPECT_NEAR(std::hypot(double(u - x), double(v - y)), best, 1e-4);
            EXPECT_EQ(o[2], best <= reach ? 1.0f : 0.0f) << "texel " << x << ", " << y;
        }
}

TEST(NearestCovered, NothingCoveredLeavesZeros) {
    const std::vector<float> out = computeNearestCovered(std::vector<float>(16 * 16, 0.0f), 16, 4);
    for (float v : out) ASSERT_EQ(v, 0.0f);
}

// ---- the culling's reach and tiles ------------------------------------------------------

UvPlan planOf(const physics::GaussianSum& profile, double texelsPerMm) {
    UvPlan p;
    p.plan = physics::planLevels(profile, 0.0);
    p.passes = physics::scheduleBlurPasses(p.plan, texelsPerMm);
    const auto white = profile.normalizedToWhite();
    p.levelWeights.assign(p.plan.steps.size(), glm::vec3(0.0f));
    for (size_t i = 0; i < white.terms.size(); ++i)
        p.levelWeights[p.plan.termLevel[i]] += glm::vec3(white.terms[i].weightsRgb);
    return p;
}

TEST(CullReach, LeavesTheToleranceOfASingleGaussianOutside) {
    // One Gaussian of σ = 2 mm: the square of half-width R holds erf(R/(σ√2))² of it.
    const UvPlan p = planOf(physics::GaussianSum{{{4.0, {1.0, 1.0, 1.0}}}}, 4.0);
    const double r = chainReachMm(p);
    const double inside = std::erf(r / (2.0 * std::sqrt(2.0)));
    EXPECT_NEAR(1.0 - inside * inside, kCullTolerance, 1e-6);
    EXPECT_GT(r, 3.0 * 2.0);
    EXPECT_LT(r, 4.0 * 2.0);
}

TEST(CullReach, BookProfileIsDominatedByItsWidestRedTerm) {
    // GPU Gems 3's widest term (7.41 mm², red weight 0.078) sets the reach: between 2σ
    // and 3σ of it, far short of the passes' support (every 3-spacing added up).
    const UvPlan p = planOf(physics::gpuGems3SkinProfile(), 3.3);
    const double sigma = std::sqrt(7.41);
    const double r = chainReachMm(p);
    EXPECT_GT(r, 2.0 * sigma);
    EXPECT_LT(r, 3.0 * sigma);
    double support = 0.0;
    for (const auto& pass : p.passes)
        support += 3.0 * pass.deltaSigmaMm * physics::kSpacingCompensation;
    EXPECT_LT(r, 0.7 * support);
}

TEST(CullTiles, RadiusFollowsTheLocalStretch) {
    // 64² texels in 16² tiles of 4; stretch 2 texels/mm everywhere but one 4 × 4 spot of
    // 20 in the corner tile (0, 0). Reach 4 mm, no extra texels.
    const int size = 64, tiles = 16;
    std::vector<float> coverage(size_t(size) * size, 1.0f), stretch(2 * coverage.size(), 2.0f);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) stretch[2 * (size_t(y) * size + x)] = 20.0f;
    const CullTiles c = computeCullTiles(coverage, stretch, size, tiles, 4.0, 0.0);
    auto radius = [&](int x, int y) { return int(c.reachTiles[size_t(y) * tiles + x]); };
    // 4 mm × 2 texels/mm = 8 texels = 2 tiles, + 1 for the texel's place in its tile.
    EXPECT_EQ(radius(8, 8), 3);
    EXPECT_EQ(radius(15, 15), 3);
    // The stretched spot and its neighbours: 4 mm × 20 = 80 texels = 20 tiles, + 1.
    EXPECT_EQ(radius(0, 0), 21);
    EXPECT_EQ(radius(1, 1), 21);
    EXPECT_EQ(radius(2, 2), 3) << "the spot widens only its 3 × 3 neighbourhood";
    EXPECT_EQ(c.maxReachTiles, 21);
    EXPECT_EQ(c.coveredTexels[0], 16u);
}

TEST(CullTiles, TilesPerSideAtTheSizeEnds) {
    EXPECT_EQ(cullTilesPerSide(1), 1);
    EXPECT_EQ(cullTilesPerSide(7), 1);
    EXPECT_EQ(cullTilesPerSide(64), 16);
    EXPECT_EQ(cullTilesPerSide(512), 128);
    EXPECT_EQ(cullTilesPerSide(1024), 128);
    EXPECT_EQ(cullTilesPerSide(8192), 128);
}

// ---- the interior split ---------------------------------------------------------------

TEST(InteriorSplit, BitsMarkTexelsWhoseEveryTapStaysInside) {
    const int size = 48;
    const std::vector<float> coverage = someCharts(size);
    const UvPlan plan = planUvLevels(physics::gpuGems3SkinProfile(), 3.3);
    ASSERT_GE(plan.passes.size(), 2u);
    // Stretch 3 texels/mm, 6 across the disc's left half.
    std::vector<float> widest(coverage.size(), 3.0f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size / 4; ++x) widest[size_t(y) * size + x] = 6.0f;
    const InteriorSplit split = computeInteriorSplit(coverage, widest, size, plan);
    EXPECT_EQ(split.passes, std::min(int(plan.passes.size()), 7));
    ASSERT_EQ(split.stencilBits.size(), coverage.size());
    int inside = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const size_t i = size_t(y) * size + x;
            const uint8_t bits = split.stencilBits[i];
            EXPECT_EQ(bits & 1u, 0u) << "bit 0 is the culling's";
            if (coverage[i] <= 0.5f) {
                EXPECT_EQ(bits, 0u);
                continue;
            }
            double toEdge = std::numeric_limits<double>::infinity();
            for (int v = 0; v < size; ++v)
                for (int u = 0; u < size; ++u)
                    if (coverage[size_t(v) * size + u] <= 0.5f)
                        toEdge = std::min(toEdge, std::hypot(double(u - x), double(v - y)));
            for (int p = 0; p < split.passes; ++p) {
                const double extent = 3.0 * plan.passes[size_t(p)].deltaSigmaMm *
                                          physics::kSpacingCompensation * widest[i] +
                                      1.5;
                const bool bit = bits & (2u << p);
                // Away from the threshold the bit is exactly "every tap inside".
                if (std::abs(toEdge - extent) > 1e-3)
                    EXPECT_EQ(bit, toEdge > extent) << "texel " << x << ", " << y << " pass " << p;
                inside += bit;
            }
        }
    EXPECT_GT(inside, 0) << "the disc's centre holds the narrow passes";
}

}  // namespace
}  // namespace dermis
