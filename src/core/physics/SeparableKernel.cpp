#include "dermis/physics/SeparableKernel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "dermis/base/Error.h"

namespace dermis::physics {

glm::dvec3 profileStepResponse(const GaussianSum& profile, double xMm) {
    glm::dvec3 below(0.0), sum(0.0);
    for (const GaussianTerm& t : profile.terms) {
        if (!(t.varianceMm2 > 0.0)) continue;
        below += t.weightsRgb *
                 (0.5 * std::erfc(-xMm / (std::sqrt(t.varianceMm2) * std::numbers::sqrt2)));
        sum += t.weightsRgb;
    }
    glm::dvec3 out;
    for (int c = 0; c < 3; ++c)
        out[c] = sum[c] > 0.0 ? below[c] / sum[c] : (xMm >= 0.0 ? 1.0 : 0.0);
    return out;
}

SeparableKernel buildSeparableKernel(const GaussianSum& profile, int taps, double rangeSigmas) {
    if (taps < 3 || taps > 101 || taps % 2 == 0)
        throw Error("separable kernel: {} taps; the count must be odd, 3 to 101", taps);
    if (!std::isfinite(rangeSigmas) || !(rangeSigmas > 0.0))
        throw Error("separable kernel: range {} σ; it must be finite and > 0", rangeSigmas);
    double widest = 0.0;
    for (const GaussianTerm& t : profile.terms) widest = std::max(widest, t.varianceMm2);
    if (!(widest > 0.0)) throw Error("separable kernel: the profile has no term to spread");
    SeparableKernel k;
    k.rangeMm = rangeSigmas * std::sqrt(widest);
    const int half = taps / 2;
    for (int i = -half; i <= half; ++i) {
        const double t = double(i) / half;
        k.offsetsMm.push_back(k.rangeMm * std::copysign(t * t, t));
    }
    // Tap i owns (m_i, m_(i+1)], m at the midpoints between taps; the ends own the tails.
    std::vector<double> bounds{-std::numeric_limits<double>::infinity()};
    for (int i = 0; i + 1 < taps; ++i)
        bounds.push_back(0.5 * (k.offsetsMm[size_t(i)] + k.offsetsMm[size_t(i) + 1]));
    bounds.push_back(std::numeric_limits<double>::infinity());
    auto below = [&](double x) {
        if (x == -std::numeric_limits<double>::infinity()) return glm::dvec3(0.0);
        if (x == std::numeric_limits<double>::infinity()) return glm::dvec3(1.0);
        return profileStepResponse(profile, x);
    };
    for (int i = 0; i < taps; ++i)
        k.weightsRgb.push_back(below(bounds[size_t(i) + 1]) - below(bounds[size_t(i)]));
    // A channel without weight: the unit step's masses fall on the taps either side of 0
    // (below(0) = 1 there); give it the centre tap alone.
    glm::dvec3 sum(0.0);
    for (const GaussianTerm& t : profile.terms) sum += t.weightsRgb;
    for (int c = 0; c < 3; ++c)
        if (!(sum[c] > 0.0))
            for (int i = 0; i < taps; ++i) k.weightsRgb[size_t(i)][c] = i == half ? 1.0 : 0.0;
    return k;
}

}  // namespace dermis::physics
