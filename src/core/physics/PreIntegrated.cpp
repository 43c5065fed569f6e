#include "dermis/physics/PreIntegrated.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "dermis/base/Error.h"

namespace dermis::physics {

namespace {
constexpr double kPi = std::numbers::pi;
// Simpson intervals per term, and how far out a term is integrated (in σ of chord).
constexpr int kIntervals = 1024;
constexpr double kReachSigmas = 13.0;

// D(θ_k, r) for every cos θ_k of `cosThetas` at one radius: each term's nodes (arc
// position, Gaussian, cos x, sin x) once, then cos(θ ± x) = cos θ cos x ∓ sin θ sin x per θ,
// so a LUT row costs one exp per node rather than one per node and texel.
std::vector<glm::dvec3> ringRow(const GaussianSum& profile, const std::vector<double>& cosThetas,
                                double radiusMm) {
    std::vector<glm::dvec3> out(cosThetas.size());
    if (!(radiusMm < std::numeric_limits<double>::infinity())) {
        for (size_t k = 0; k < cosThetas.size(); ++k)
            out[k] = glm::dvec3(std::max(cosThetas[k], 0.0));
        return out;
    }
    std::vector<glm::dvec3> numerator(cosThetas.size(), glm::dvec3(0.0));
    glm::dvec3 denominator(0.0);
    std::vector<double> weight(kIntervals + 1), cosX(kIntervals + 1), sinX(kIntervals + 1);
    for (const GaussianTerm& term : profile.terms) {
        if (!(term.varianceMm2 > 0.0) || term.weightsRgb == glm::dvec3(0.0)) continue;
        const double sigma = std::sqrt(term.varianceMm2);
        // Over arc length s = r x, both sides of the point at once: cos⁺(θ + x) +
        // cos⁺(θ − x). The chord 2r sin(x/2) ≥ (2/π) s, so s ≤ 13σ·π/2 reaches a chord of
        // 13σ; the ring ends at s = π r.
        const double length = std::min(kPi * radiusMm, kReachSigmas * sigma * kPi / 2.0);
        const double h = length / kIntervals;
        double den = 0.0;
        for (int k = 0; k <= kIntervals; ++k) {
            const double x = k * h / radiusMm;
            const double chord = 2.0 * radiusMm * std::sin(0.5 * x);
            const double simpson = (k == 0 || k == kIntervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
            weight[k] = simpson * std::exp(-chord * chord / (2.0 * term.varianceMm2)) /
                        std::sqrt(2.0 * kPi * term.varianceMm2);
            cosX[k] = std::cos(x);
            sinX[k] = std::sin(x);
            den += weight[k] * 2.0;
        }
        for (size_t t = 0; t < cosThetas.size(); ++t) {
            const double c = std::clamp(cosThetas[t], -1.0, 1.0);
            const double s = std::sqrt(std::max(1.0 - c * c, 0.0));
            double num = 0.0;
            for (int k = 0; k <= kIntervals; ++k) {
                const double a = c * cosX[k], b = s * sinX[k];
                num += weight[k] * (std::max(a - b, 0.0) + std::max(a + b, 0.0));
            }
            // Simpson's h/3 differs from term to term (each has its own range): it weighs
            // the terms against each other.
            numerator[t] += term.weightsRgb * (num * h / 3.0);
        }
        denominator += term.weightsRgb * (den * h / 3.0);
    }
    for (size_t t = 0; t < cosThetas.size(); ++t)
        for (int c = 0; c < 3; ++c)
            out[t][c] = denominator[c] > 0.0 ? numerator[t][c] / denominator[c]
                                             : std::max(cosThetas[t], 0.0);
    return out;
}

void checkLutSize(const char* what, int a, int b) {
    if (a < 2 || a > 4096 || b < 2 || b > 4096)
        throw Error("{} LUT: {}x{} texels; each side must be 2 to 4096", what, a, b);
}

void checkScale(const char* what, const char* name, double v) {
    if (!std::isfinite(v) || !(v > 0.0))
        throw Error("{} LUT: {} {} mm; it must be finite and > 0", what, name, v);
}

// Φ(x/σ): the share of a 1-D Gaussian of deviation σ below x.
double normalCdf(double x, double sigma) {
    return 0.5 * std::erfc(-x / (sigma * std::numbers::sqrt2));
}

}  // namespace

glm::dvec3 preIntegratedDiffuse(const GaussianSum& profile, double cosTheta, double radiusMm) {
    return ringRow(profile, {cosTheta}, radiusMm)[0];
}

PreIntegratedLut bakePreIntegratedLut(const GaussianSum& profile, int cosSize, int curvatureSize,
                                      double maxCurvaturePerMm) {
    checkLutSize("pre-integrated", cosSize, curvatureSize);
    if (!std::isfinite(maxCurvaturePerMm) || !(maxCurvaturePerMm > 0.0))
        throw Error("pre-integrated LUT: maximum curvature {} /mm; it must be finite and > 0",
                    maxCurvaturePerMm);
    PreIntegratedLut lut{cosSize, curvatureSize, maxCurvaturePerMm,
                         std::vector<float>(size_t(cosSize) * curvatureSize * 3)};
    std::vector<double> cosThetas(static_cast<size_t>(cosSize));
    for (int i = 0; i < cosSize; ++i) cosThetas[i] = -1.0 + 2.0 * i / (cosSize - 1);
    for (int j = 0; j < curvatureSize; ++j) {
        const double curvature = maxCurvaturePerMm * j / (curvatureSize - 1);
        const std::vector<glm::dvec3> row = ringRow(
            profile, cosThetas, j == 0 ? std::numeric_limits<double>::infinity() : 1.0 / curvature);
        for (int i = 0; i < cosSize; ++i)
            for (int c = 0; c < 3; ++c)
                lut.rgb[(size_t(j) * cosSize + i) * 3 + c] = float(row[size_t(i)][c]);
    }
    return lut;
}

glm::dvec3 preIntegratedPenumbra(const GaussianSum& profile, double shadow, double penumbraMm) {
    const double s = std::clamp(shadow, 0.0, 1.0);
    if (!(penumbraMm > 0.0)) return glm::dvec3(s);
    if (!std::isfinite(penumbraMm)) return glm::dvec3(s < 0.5 ? 0.0 : s > 0.5 ? 1.0 : 0.5);
    const double x = (s - 0.5) * penumbraMm, half = 0.5 * penumbraMm;
    glm::dvec3 at(0.0), lo(0.0), hi(0.0), sum(0.0);
    for (const GaussianTerm& t : profile.terms) {
        if (!(t.varianceMm2 > 0.0)) continue;
        const double sigma = std::sqrt(t.varianceMm2);
        at += t.weightsRgb * normalCdf(x, sigma);
        lo += t.weightsRgb * normalCdf(-half, sigma);
        hi += t.weightsRgb * normalCdf(half, sigma);
        sum += t.weightsRgb;
    }
    glm::dvec3 out;
    for (int c = 0; c < 3; ++c) {
        const double span = hi[c] - lo[c];
        // A channel without weight, or a ramp so narrow that its ends do not differ in
        // double precision: the ramp itself.
        out[c] = sum[c] > 0.0 && span > 1e-12 * sum[c] ? (at[c] - lo[c]) / span : s;
    }
    return out;
}

PenumbraLut bakePenumbraLut(const GaussianSum& profile, int shadowSize, int widthSize,
                            double scaleMm) {
    checkLutSize("penumbra", shadowSize, widthSize);
    checkScale("penumbra", "width scale", scaleMm);
    PenumbraLut lut{shadowSize, widthSize, scaleMm,
                    std::vector<float>(size_t(shadowSize) * widthSize * 3)};
    for (int j = 0; j < widthSize; ++j) {
        const double u = double(j) / (widthSize - 1);
        const double w =
            j == widthSize - 1 ? std::numeric_limits<double>::infinity() : scaleMm * u / (1.0 - u);
        for (int i = 0; i < shadowSize; ++i) {
            const glm::dvec3 p = preIntegratedPenumbra(profile, double(i) / (shadowSize - 1), w);
            for (int c = 0; c < 3; ++c) lut.rgb[(size_t(j) * shadowSize + i) * 3 + c] = float(p[c]);
        }
    }
    return lut;
}

double widestSigmaMm(const GaussianSum& profile) {
    double v = 0.0;
    for (const GaussianTerm& t : profile.terms) v = std::max(v, t.varianceMm2);
    return std::sqrt(v);
}

}  // namespace dermis::physics
