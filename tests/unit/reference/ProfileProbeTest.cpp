// The profile mode's probe sampling against closed forms of the Gaussian-sum profile
// R̂ = Σ ŵ_i G(v_i, ·) (normalised to white): the albedo-step response Σ ŵ_i Φ(x/σ_i) on a
// plane, the share a thin slab's far face receives, Σ ŵ_i e^(−d²/2v_i), and a right-angled
// fold, where the wall is found by the tangent probes and the multiple importance
// sampling must count both.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "dermis/physics/Sampling.h"
#include "dermis/reference/ProfileProbe.h"

using namespace dermis;
using namespace dermis::reference;

namespace {

struct Quads {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    // A quad from corner `o` spanned by `a` and `b` (wound a × b).
    void add(glm::vec3 o, glm::vec3 a, glm::vec3 b) {
        const uint32_t base = uint32_t(positions.size());
        positions.insert(positions.end(), {o, o + a, o + a + b, o + b});
        indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
};

double phi(double x) {
    return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

const physics::GaussianSum& profile() {
    static const physics::GaussianSum p = physics::gpuGems3SkinProfile().normalizedToWhite();
    return p;
}

// The mean of weight × f(other) over `n` probes from `at` (frame: x, y tangent, z normal),
// and its standard error.
struct Estimate {
    glm::dvec3 mean{0.0}, standardError{0.0};
};
template <typename F>
Estimate estimate(const ProbeSurface& surface, const ProfileProbe& probe, glm::dvec3 at, size_t n,
                  uint64_t seed, F&& f) {
    FramedPoint from;
    from.positionMm = at;
    glm::dvec3 sum(0.0), sum2(0.0);
    for (size_t i = 0; i < n; ++i) {
        physics::Pcg32 rng = physics::streamFor(seed, i);
        const ProbeResult r = probe.sample(surface, from, rng);
        if (!r.found) continue;
        const glm::dvec3 v = r.weight * f(r.other);
        sum += v;
        sum2 += v * v;
    }
    Estimate e;
    e.mean = sum / double(n);
    e.standardError = glm::sqrt(glm::max(sum2 / double(n) - e.mean * e.mean, 0.0) / double(n));
    return e;
}

// |estimate − exact| within four standard errors plus the reach's lost share (1e-4) and
// a float margin.
void expectAgrees(const Estimate& e, int c, double exact, const std::string& what) {
    EXPECT_NEAR(e.mean[c], exact, 4.0 * e.standardError[c] + 1e-4 * exact + 1e-6)
        << what << ", channel " << c << ": " << e.mean[c] << " ± " << e.standardError[c]
        << ", exact " << exact;
}

}  // namespace

TEST(ProfileProbe, AlbedoStepOnAPlaneIsTheSumOfGaussianCdfs) {
    Quads plane;
    plane.add({-200, -200, 0}, {400, 0, 0}, {0, 400, 0});
    const ProbeSurface surface(plane.positions, plane.indices, "plane");
    const ProfileProbe probe(profile(), 0.9999, "gpu-gems-3");
    const double a1 = 0.2, a2 = 0.9;  // pre-scatter albedo left and right of x = 0
    for (double x : {-3.0, -0.7, 0.0, 0.4, 1.5, 20.0}) {
        const Estimate got = estimate(
            surface, probe, {x, 0.0, 0.0}, 200'000, 5,
            [&](const ProbeSurface::Crossing& q) { return q.positionMm.x < 0.0 ? a1 : a2; });
        for (int c = 0; c < 3; ++c) {
            double step = 0.0;
            for (const auto& t : profile().terms)
                step += t.weightsRgb[c] * phi(x / std::sqrt(t.varianceMm2));
            expectAgrees(got, c, a1 + (a2 - a1) * step, "x " + std::to_string(x) + " mm");
            EXPECT_LT(got.standardError[c], 0.005);
        }
    }
}

TEST(ProfileProbe, ThinSlabsFarFaceReceivesItsShare) {
    for (double d : {0.5, 2.0}) {
        Quads slab;  // top z = 0 facing up, bottom z = −d facing down
        slab.add({-200, -200, 0}, {400, 0, 0}, {0, 400, 0});
        slab.add({-200, -200, float(-d)}, {0, 400, 0}, {400, 0, 0});
        const ProbeSurface surface(slab.positions, slab.indices, "slab");
        const ProfileProbe probe(profile(), 0.9999, "gpu-gems-3");
        const auto near = estimate(
            surface, probe, {0, 0, 0}, 200'000, 6,
            [d](const ProbeSurface::Crossing& q) { return q.positionMm.z > -0.5 * d ? 1.0 : 0.0; });
        const auto far = estimate(
            surface, probe, {0, 0, 0}, 200'000, 6,
            [d](const ProbeSurface::Crossing& q) { return q.positionMm.z > -0.5 * d ? 0.0 : 1.0; });
        for (int c = 0; c < 3; ++c) {
            double share = 0.0;
            for (const auto& t : profile().terms)
                share += t.weightsRgb[c] * std::exp(-d * d / (2.0 * t.varianceMm2));
            expectAgrees(near, c, 1.0, "near face, d " + std::to_string(d));
            expectAgrees(far, c, share, "far face, d " + std::to_string(d));
            EXPECT_LT(far.standardError[c], 0.05 * share + 1e-4);
        }
    }
}

TEST(ProfileProbe, RightAngledFoldCountsTheWallOnce) {
    // The floor z = 0 for x < 0 (facing up) and the wall x = 0 for z < 0 (facing +x).
    // From (x0, 0, 0): the floor holds Σ ŵ Φ(|x0|/σ), the wall ½ Σ ŵ e^(−x0²/2v).
    Quads fold;
    fold.add({-200, -200, 0}, {200, 0, 0}, {0, 400, 0});
    fold.add({0, -200, 0}, {0, 400, 0}, {0, 0, -200});
    const ProbeSurface surface(fold.positions, fold.indices, "fold");
    const ProfileProbe probe(profile(), 0.9999, "gpu-gems-3");
    for (double x0 : {-0.3, -1.0, -2.5}) {
        const auto got = estimate(surface, probe, {x0, 0, 0}, 300'000, 8,
                                  [](const ProbeSurface::Crossing&) { return 1.0; });
        const auto wall = estimate(
            surface, probe, {x0, 0, 0}, 300'000, 8,
            [](const ProbeSurface::Crossing& q) { return q.positionMm.z < -1e-3 ? 1.0 : 0.0; });
        for (int c = 0; c < 3; ++c) {
            double floorShare = 0.0, wallShare = 0.0;
            for (const auto& t : profile().terms) {
                floorShare += t.weightsRgb[c] * phi(-x0 / std::sqrt(t.varianceMm2));
                wallShare += t.weightsRgb[c] * 0.5 * std::exp(-x0 * x0 / (2.0 * t.varianceMm2));
            }
            expectAgrees(got, c, floorShare + wallShare, "fold, x0 " + std::to_string(x0));
            expectAgrees(wall, c, wallShare, "wall, x0 " + std::to_string(x0));
        }
    }
}
