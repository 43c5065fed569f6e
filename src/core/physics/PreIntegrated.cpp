#include "dermis/physics/PreIntegrated.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dermis/base/Error.h"

namespace dermis::physics {

namespace {
constexpr double kPi = std::numbers::pi;
// Simpson intervals per term, and how far out a term is integrated (in σ of chord).
constexpr int kIntervals = 1024;
constexpr double kReachSigmas = 13.0;
}  // namespace

glm::dvec3 preIntegratedDiffuse(const GaussianSum& profile, double cosTheta, double radiusMm) {
    const double theta = std::acos(std::clamp(cosTheta, -1.0, 1.0));
    glm::dvec3 numerator(0.0), denominator(0.0);
    for (const GaussianTerm& term : profile.terms) {
        if (!(term.varianceMm2 > 0.0) || term.weightsRgb == glm::dvec3(0.0)) continue;
        const double sigma = std::sqrt(term.varianceMm2);
        // Over arc length s = r x, both sides of the point at once: cos⁺(θ + x) +
        // cos⁺(θ − x). The chord 2r sin(x/2) ≥ (2/π) s, so s ≤ 13σ·π/2 reaches a chord of
        // 13σ; the ring ends at s = π r.
        const double length = std::min(kPi * radiusMm, kReachSigmas * sigma * kPi / 2.0);
        const double h = length / kIntervals;
        double num = 0.0, den = 0.0;
        for (int k = 0; k <= kIntervals; ++k) {
            const double s = k * h, x = s / radiusMm;
            const double chord = 2.0 * radiusMm * std::sin(0.5 * x);
            const double g = std::exp(-chord * chord / (2.0 * term.varianceMm2)) /
                             std::sqrt(2.0 * kPi * term.varianceMm2);
            const double simpson = (k == 0 || k == kIntervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
            num += simpson * g *
                   (std::max(std::cos(theta + x), 0.0) + std::max(std::cos(theta - x), 0.0));
            den += simpson * g * 2.0;
        }
        // Simpson's h/3 differs from term to term (each has its own range): it weighs the
        // terms against each other.
        numerator += term.weightsRgb * (num * h / 3.0);
        denominator += term.weightsRgb * (den * h / 3.0);
    }
    glm::dvec3 out;
    for (int c = 0; c < 3; ++c)
        out[c] = denominator[c] > 0.0 ? numerator[c] / denominator[c] : std::max(cosTheta, 0.0);
    return out;
}

PreIntegratedLut bakePreIntegratedLut(const GaussianSum& profile, int cosSize, int curvatureSize,
                                      double maxCurvaturePerMm) {
    if (cosSize < 2 || cosSize > 4096 || curvatureSize < 2 || curvatureSize > 4096)
        throw Error("pre-integrated LUT: {}x{} texels; each side must be 2 to 4096", cosSize,
                    curvatureSize);
    if (!std::isfinite(maxCurvaturePerMm) || !(maxCurvaturePerMm > 0.0))
        throw Error("pre-integrated LUT: maximum curvature {} /mm; it must be finite and > 0",
                    maxCurvaturePerMm);
    PreIntegratedLut lut{cosSize, curvatureSize, maxCurvaturePerMm,
                         std::vector<float>(size_t(cosSize) * curvatureSize * 3)};
    for (int j = 0; j < curvatureSize; ++j) {
        const double curvature = maxCurvaturePerMm * (j + 0.5) / curvatureSize;
        for (int i = 0; i < cosSize; ++i) {
            const double cosTheta = -1.0 + 2.0 * (i + 0.5) / cosSize;
            const glm::dvec3 d = preIntegratedDiffuse(profile, cosTheta, 1.0 / curvature);
            float* out = &lut.rgb[(size_t(j) * cosSize + i) * 3];
            for (int c = 0; c < 3; ++c) out[c] = float(d[c]);
        }
    }
    return lut;
}

}  // namespace dermis::physics
