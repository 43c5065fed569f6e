#pragma once
// The white furnace on a closed triangle mesh (positions in mm): uniform radiance arrives
// at points spread uniformly by area (a triangle by its area, a uniform point in it), from
// cosine-distributed directions; what the dielectric boundary reflects leaves at once, what
// it transmits walks until it leaves. For a lossless medium everything leaves, again as
// uniform radiance: exit cosines of mean 2/3 and mean square 1/2.
#include <algorithm>
#include <functional>
#include <glm/geometric.hpp>
#include <span>
#include <vector>

#include "dermis/physics/Sampling.h"
#include "dermis/reference/RandomWalk.h"

namespace dermis::test {

struct FurnaceResult {
    size_t walks = 0, entered = 0, escaped = 0;
    double meanCos = 0.0, meanCos2 = 0.0;  // of every light path's exit, reflected ones too
};

inline FurnaceResult runFurnace(
    const reference::Boundary& boundary, std::span<const glm::vec3> positionsMm,
    std::span<const uint32_t> indices, const reference::ChannelMedium& medium, size_t walks,
    uint64_t seed, const std::function<void(const reference::WalkResult&)>& onExit = {}) {
    const auto corner = [&](size_t t, int k) {
        return glm::dvec3(positionsMm[indices[3 * t + k]]);
    };
    std::vector<double> cdf;  // triangle areas, cumulative
    double total = 0.0;
    for (size_t t = 0; t < indices.size() / 3; ++t) {
        total +=
            0.5 * glm::length(glm::cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0)));
        cdf.push_back(total);
    }
    FurnaceResult r;
    r.walks = walks;
    for (size_t i = 0; i < walks; ++i) {
        physics::Pcg32 rng = physics::streamFor(seed, i);
        const size_t t = std::min(
            cdf.size() - 1,
            size_t(std::lower_bound(cdf.begin(), cdf.end(), rng.uniform() * total) - cdf.begin()));
        const glm::dvec3 a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
        double u = rng.uniform(), v = rng.uniform();
        if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
        const glm::dvec3 start = a + u * (b - a) + v * (c - a);
        const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
        glm::dvec3 tx, ty;
        physics::basisAround(n, tx, ty);
        const glm::dvec3 local = physics::cosineHemisphere(rng.uniform(), rng.uniform());
        const reference::Entry e = reference::enterMedium(
            -(local.x * tx + local.y * ty + local.z * n), n, medium.ior, rng.uniform());
        double cosOut = glm::dot(e.direction, n);
        if (e.entered) {
            ++r.entered;
            const reference::WalkResult w =
                reference::walk(boundary, medium, start, e.direction, rng);
            if (onExit) onExit(w);
            if (w.end != reference::WalkEnd::Escaped) continue;
            ++r.escaped;
            cosOut = glm::dot(w.direction, w.normal);
        }
        r.meanCos += cosOut;
        r.meanCos2 += cosOut * cosOut;
    }
    r.meanCos /= double(walks);
    r.meanCos2 /= double(walks);
    return r;
}

}  // namespace dermis::test
