#include "dermis/render/layout/CullTiles.h"

#include <algorithm>
#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/physics/BlurKernel.h"

namespace dermis {

int cullTilesPerSide(int sizeTexels) {
    return std::max(1, std::min(128, sizeTexels / 4));
}

double chainReachMm(const UvPlan& plan) {
    // Each pass's outermost taps sit 3 spacings from the texel it writes, so a level's
    // support is at most the sum of those over the passes that build it. Its weights are a
    // Gaussian of the level's variance v_k, and the diffusion weighs level k by w_k: light
    // from beyond a square of half-width R carries Σ_k w_k (1 − erf(R/√(2 v_k))²) of it. The
    // reach is the R at which that is kCullTolerance (the texels beyond hold an earlier
    // frame's light, or 0), or the support, whichever is smaller.
    double supportMm = 0.0;
    for (const auto& pass : plan.passes)
        supportMm += 3.0 * pass.deltaSigmaMm * physics::kSpacingCompensation;
    auto outside = [&](double r) {
        double share = 0.0;
        for (size_t k = 1; k < plan.plan.steps.size() && k < plan.levelWeights.size(); ++k) {
            const glm::vec3 w = plan.levelWeights[k];
            const double sigma = std::sqrt(plan.plan.steps[k].varianceMm2);
            const double inside = std::erf(r / (std::sqrt(2.0) * std::max(sigma, 1e-9)));
            share += double(std::max(w.r, std::max(w.g, w.b))) * (1.0 - inside * inside);
        }
        return share;
    };
    double lo = 0.0, hi = supportMm;
    if (outside(hi) > kCullTolerance) return supportMm;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (outside(mid) > kCullTolerance ? lo : hi) = mid;
    }
    return hi;
}

double chainReachExtraTexels(const UvPlan& plan) {
    // One texel per pass for the bilinear taps, and two for the composite's own fetch (its
    // bilinear footprint, and the nearest covered texel it falls back on at chart borders).
    return double(plan.passes.size()) + 2.0;
}

CullTiles computeCullTiles(const std::vector<float>& coverage, const std::vector<float>& stretch,
                           int size, int tiles, double reachMm, double extraTexels) {
    DERMIS_ASSERT(size > 0 && tiles > 0 && coverage.size() == size_t(size) * size &&
                  stretch.size() == 2 * coverage.size());
    const int tileTexels = (size + tiles - 1) / tiles;
    const size_t n = size_t(tiles) * tiles;
    CullTiles out;
    out.reachTiles.assign(n, 0);
    out.coveredTexels.assign(n, 0);
    // The mean stretch per tile (the larger of its U and V), over every texel that holds one
    // (the blur also runs through dilated texels outside the charts with seams = "dilate"):
    // the wide passes, which make most of the reach, are spaced by the blurred stretch
    // levels, which are local means of it.
    std::vector<float> tileStretch(n, 0.0f);
    std::vector<uint32_t> withStretch(n, 0);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const size_t i = size_t(y) * size + x;
            const size_t t = size_t(y / tileTexels) * tiles + x / tileTexels;
            const float s = std::max(stretch[2 * i], stretch[2 * i + 1]);
            if (std::isfinite(s) && s > 0.0f) {
                tileStretch[t] += s;
                ++withStretch[t];
            }
            if (coverage[i] > 0.5f) ++out.coveredTexels[t];
        }
    for (size_t t = 0; t < n; ++t)
        if (withStretch[t]) tileStretch[t] /= float(withStretch[t]);
    constexpr int kMaxRadius = 254;  // R8UI holds 1 + r
    auto radiusFor = [&](double texelsPerMm) {
        const double texels = reachMm * texelsPerMm + extraTexels;
        return int(std::min<double>(kMaxRadius, std::ceil(texels / tileTexels) + 1.0));
    };
    // A tile's radius: at the largest mean stretch of its 3 × 3 neighbourhood. Not the
    // largest stretch its light can meet anywhere on the way: the iteration to that fixed
    // point ends at the whole texture on real heads, whose few degenerate triangles stretch
    // ~8× the median (docs/architecture.md "Culling and LOD" measures what this leaves out).
    for (int y = 0; y < tiles; ++y)
        for (int x = 0; x < tiles; ++x) {
            float neighbourhood = 0.0f;
            for (int dy = std::max(0, y - 1); dy <= std::min(tiles - 1, y + 1); ++dy)
                for (int dx = std::max(0, x - 1); dx <= std::min(tiles - 1, x + 1); ++dx)
                    neighbourhood = std::max(neighbourhood, tileStretch[size_t(dy) * tiles + dx]);
            const int r = radiusFor(neighbourhood);
            out.reachTiles[size_t(y) * tiles + x] = static_cast<uint8_t>(r);
            out.maxReachTiles = std::max(out.maxReachTiles, r);
        }
    return out;
}

}  // namespace dermis
