#pragma once
// Pre-integrated skin's ring integral computed the plain way, independently of
// physics/PreIntegrated: the midpoint rule over the whole ring x ∈ [−π, π] (no fold, no
// truncation), each Gaussian normalised in 1D. The unit tests hold the library's integral
// to it; the GPU tests hold the rendered terminator to it.
#include <algorithm>
#include <cmath>
#include <glm/vec3.hpp>
#include <numbers>

#include "dermis/physics/GaussianSum.h"

namespace dermis::test {

inline glm::dvec3 ringIntegralBruteForce(const physics::GaussianSum& p, double cosTheta,
                                         double radiusMm, int nodes) {
    constexpr double kPi = std::numbers::pi;
    const double theta = std::acos(std::clamp(cosTheta, -1.0, 1.0));
    glm::dvec3 num(0.0), den(0.0);
    for (int k = 0; k < nodes; ++k) {
        const double x = -kPi + 2.0 * kPi * (k + 0.5) / nodes;
        const double d = 2.0 * radiusMm * std::sin(std::abs(x) / 2.0);
        glm::dvec3 r(0.0);
        for (const physics::GaussianTerm& t : p.terms)
            r += t.weightsRgb * std::exp(-d * d / (2.0 * t.varianceMm2)) /
                 std::sqrt(2.0 * kPi * t.varianceMm2);
        num += r * std::max(std::cos(theta + x), 0.0);
        den += r;
    }
    return num / den;
}

}  // namespace dermis::test
