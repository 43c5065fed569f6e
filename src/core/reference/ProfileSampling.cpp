#include "dermis/reference/ProfileSampling.h"

#include <cmath>

#include "dermis/base/Error.h"

namespace dermis::reference {

ProfileSampler::ProfileSampler(const physics::GaussianSum& profile, const char* what)
    : mProfile(profile) {
    mProfile.validate(what);
    if (mProfile.terms.empty()) throw Error("{}: the profile has no terms", what);
    mTotal = mProfile.totalReflectance();
    if (!(mTotal.r > 0.0 || mTotal.g > 0.0 || mTotal.b > 0.0))
        throw Error("{}: every weight of the profile is 0", what);
}

double ProfileSampler::sampleRadiusMm(int channel, double u1, double u2) const {
    const double total = mTotal[channel];
    if (!(total > 0.0)) return 0.0;
    // The term: the first whose cumulative weight exceeds u1·R_d.
    double target = u1 * total, varianceMm2 = mProfile.terms.back().varianceMm2;
    for (const physics::GaussianTerm& t : mProfile.terms) {
        if (target < t.weightsRgb[channel]) {
            varianceMm2 = t.varianceMm2;
            break;
        }
        target -= t.weightsRgb[channel];
    }
    // 2πr G(v, r) is Rayleigh with σ² = v: r = √(−2v ln(1 − u)).
    return std::sqrt(-2.0 * varianceMm2 * std::log(1.0 - u2));
}

double ProfileSampler::planarPdf(int channel, double radiusMm) const {
    return planarPdfRgb(radiusMm)[channel];
}

glm::dvec3 ProfileSampler::planarPdfRgb(double radiusMm) const {
    const glm::dvec3 r = mProfile.evaluate(radiusMm);
    glm::dvec3 out(0.0);
    for (int c = 0; c < 3; ++c)
        if (mTotal[c] > 0.0) out[c] = r[c] / mTotal[c];
    return out;
}

double ProfileSampler::radiusContainingMm(int channel, double fraction) const {
    const double total = mTotal[channel];
    if (!(total > 0.0)) return 0.0;
    // The fraction outside r is Σ w_i e^(−r²/2v_i) / R_d, decreasing in r: bisect.
    const auto outside = [&](double r) {
        double s = 0.0;
        for (const physics::GaussianTerm& t : mProfile.terms)
            s += t.weightsRgb[channel] * std::exp(-r * r / (2.0 * t.varianceMm2));
        return s / total;
    };
    double lo = 0.0, hi = std::sqrt(mProfile.terms.back().varianceMm2);
    while (outside(hi) > 1.0 - fraction) hi *= 2.0;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (outside(mid) > 1.0 - fraction ? lo : hi) = mid;
    }
    return hi;
}

}  // namespace dermis::reference
