#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "dermis/physics/DetailBumps.h"

using namespace dermis::physics;

namespace {

void expectVecNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

}  // namespace

TEST(DetailBumps, LinearRampGivesTiltedNormal) {
    // h = a·u + b·v, sampled one pixel apart with ddx uv = (du, 0), ddy uv = (0, dv):
    // h_c − h_o = −a du, h_c − h_u = −b dv, s = du/dv → n = normalize(−a, −b, K).
    const double a = 2000.0, b = -700.0, K = 4096.0, du = 1.0 / 1024, dv = 1.0 / 512;
    auto height = [&](double u, double v) { return a * u + b * v; };
    const double u = 0.3, v = 0.6;
    const glm::dvec3 n =
        normalFromHeights(height(u, v), height(u + du, v), height(u, v + dv), du / dv, du, K);
    expectVecNear(n, glm::normalize(glm::dvec3(-a, -b, K)), 1e-12);
    expectVecNear(n, normalFromHeightGradient(a, b, K), 1e-12);
    // A slope of K heights per UV unit is 45°.
    EXPECT_NEAR(normalFromHeightGradient(K, 0.0, K).z, std::sqrt(0.5), 1e-12);
    // Flat heights: the base normal.
    expectVecNear(normalFromHeights(0.4, 0.4, 0.4, 1.0, du, K), {0, 0, 1}, 0.0);
}

TEST(DetailBumps, FootprintKeepsTheSlopeIndependentOfDistance) {
    // The same surface seen from twice as far (twice the UV footprint) gives the same normal.
    auto height = [](double u) { return 3000.0 * u; };
    const double near = 1.0 / 2048, far = 2.0 / 2048;
    const auto nNear =
        normalFromHeights(height(0.5), height(0.5 + near), height(0.5), 1.0, near, 4096);
    const auto nFar =
        normalFromHeights(height(0.5), height(0.5 + far), height(0.5), 1.0, far, 4096);
    expectVecNear(nNear, nFar, 1e-12);
}

TEST(DetailBumps, NormalCombinersKeepIdentities) {
    const glm::dvec3 flat{0, 0, 1};
    const glm::dvec3 base = glm::normalize(glm::dvec3(0.3, -0.2, 0.9));
    const glm::dvec3 detail = glm::normalize(glm::dvec3(-0.1, 0.25, 0.95));
    expectVecNear(combineNormalsRnm(base, flat), base, 1e-12);
    expectVecNear(combineNormalsRnm(flat, detail), detail, 1e-12);
    expectVecNear(combineNormalsUdn(base, flat), base, 1e-12);
    expectVecNear(combineNormalsUdn(flat, detail),
                  glm::normalize(glm::dvec3(detail.x, detail.y, 1.0)), 1e-12);
    // RNM rotates detail rigidly: its angle to the base equals detail's angle to +z.
    const glm::dvec3 r = combineNormalsRnm(base, detail);
    EXPECT_NEAR(glm::length(r), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(r, base), detail.z, 1e-12);
}

TEST(PoreTile, PeriodicAndSeamless) {
    const std::uint32_t seed = 7;
    // The generator is periodic with period 1 (to float rounding of the wrapped distance).
    for (double u : {0.0, 0.137, 0.5, 0.93})
        for (double v : {0.0, 0.41, 0.77}) {
            EXPECT_NEAR(poreHeight(u + 1.0, v, seed), poreHeight(u, v, seed), 1e-9);
            EXPECT_NEAR(poreHeight(u, v - 1.0, seed), poreHeight(u, v, seed), 1e-9);
        }
    // Across the tile's wrap the texels differ no more than neighbours inside do: compare
    // column size−1 → 0 (and row size−1 → 0) with the largest interior step.
    const int size = 128;
    const auto tile = makePoreTile(size, seed);
    auto at = [&](int i, int j) { return tile[static_cast<size_t>(j) * size + i]; };
    double interior = 0.0, seamU = 0.0, seamV = 0.0;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i + 1 < size; ++i) {
            interior = std::max(interior, static_cast<double>(std::abs(at(i + 1, j) - at(i, j))));
            interior = std::max(interior, static_cast<double>(std::abs(at(j, i + 1) - at(j, i))));
        }
    for (int j = 0; j < size; ++j) {
        seamU = std::max(seamU, static_cast<double>(std::abs(at(0, j) - at(size - 1, j))));
        seamV = std::max(seamV, static_cast<double>(std::abs(at(j, 0) - at(j, size - 1))));
        // Texel 0 is exactly the continuation of texel size − 1 (sampled at the next centre).
        EXPECT_NEAR(at(0, j), poreHeight((size + 0.5) / size, (j + 0.5) / size, seed), 1e-6);
    }
    EXPECT_LE(seamU, interior);
    EXPECT_LE(seamV, interior);
    EXPECT_GT(interior, 0.05);  // there are pores at all
}

TEST(PoreTile, RangeDeterminismAndSeed) {
    const int size = 64;
    const auto a = makePoreTile(size, 1), b = makePoreTile(size, 1), c = makePoreTile(size, 2);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
    EXPECT_GE(*lo, 0.0f);
    EXPECT_LE(*hi, 1.0f);
    EXPECT_LT(*lo, 0.5f);  // pits reach well below the surface
    EXPECT_GT(*hi, 0.8f);
}
