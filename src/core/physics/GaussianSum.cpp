#include "dermis/physics/GaussianSum.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dermis/base/Error.h"

namespace dermis::physics {

double GaussianSum::gaussian(double varianceMm2, double radiusMm) {
    return std::exp(-radiusMm * radiusMm / (2.0 * varianceMm2)) /
           (2.0 * std::numbers::pi * varianceMm2);
}

glm::dvec3 GaussianSum::evaluate(double radiusMm) const {
    glm::dvec3 sum{0.0};
    for (const auto& t : terms) sum += t.weightsRgb * gaussian(t.varianceMm2, radiusMm);
    return sum;
}

glm::dvec3 GaussianSum::totalReflectance() const {
    glm::dvec3 sum{0.0};
    for (const auto& t : terms) sum += t.weightsRgb;
    return sum;
}

GaussianSum GaussianSum::normalizedToWhite() const {
    GaussianSum out = *this;
    const glm::dvec3 total = totalReflectance();
    for (auto& t : out.terms) {
        for (int c = 0; c < 3; ++c)
            t.weightsRgb[c] = total[c] > 0.0 ? t.weightsRgb[c] / total[c] : 0.0;
    }
    return out;
}

void GaussianSum::sortByVariance() {
    std::stable_sort(terms.begin(), terms.end(),
                     [](const auto& a, const auto& b) { return a.varianceMm2 < b.varianceMm2; });
}

void GaussianSum::validate(const std::string& what) const {
    if (terms.empty()) throw Error("{}: a Gaussian profile needs at least one term", what);
    for (size_t i = 0; i < terms.size(); ++i) {
        const auto& t = terms[i];
        if (!std::isfinite(t.varianceMm2) || t.varianceMm2 <= 0.0)
            throw Error("{}: gaussians[{}].variance_mm2 must be a finite number > 0, got {}", what,
                        i, t.varianceMm2);
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(t.weightsRgb[c]) || t.weightsRgb[c] < 0.0)
                throw Error("{}: gaussians[{}].weights must be finite and >= 0, got {}", what, i,
                            t.weightsRgb[c]);
        }
    }
}

GaussianSum gpuGems3SkinProfile() {
    // technique §2.7, GPU Gems 3 table: variance (mm²), then weights R, G, B.
    return {{{0.0064, {0.233, 0.455, 0.649}},
             {0.0484, {0.100, 0.336, 0.344}},
             {0.187, {0.118, 0.198, 0.000}},
             {0.567, {0.113, 0.007, 0.007}},
             {1.99, {0.358, 0.004, 0.000}},
             {7.41, {0.078, 0.000, 0.000}}}};
}

GaussianSum gdc2007SkinProfile() {
    // technique §2.7, talk table: "blur width" in mm is a standard deviation (v = width²).
    auto term = [](double widthMm, glm::dvec3 w) { return GaussianTerm{widthMm * widthMm, w}; };
    return {{term(0.042, {0.220, 0.437, 0.635}), term(0.220, {0.101, 0.355, 0.365}),
             term(0.433, {0.119, 0.208, 0.0}), term(0.753, {0.114, 0.0, 0.0}),
             term(1.412, {0.364, 0.0, 0.0}), term(2.722, {0.080, 0.0, 0.0})}};
}

}  // namespace dermis::physics
