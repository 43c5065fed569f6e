#include "dermis/physics/Multipole.h"

#include <cmath>
#include <numbers>

#include "ParamChecks.h"

namespace dermis::physics {

namespace {
void requireRatio(const std::string& what, const char* param, double eta) {
    if (!std::isfinite(eta) || eta < 1.0 / detail::kMaxEta || eta > detail::kMaxEta)
        throw Error(
            "{}: {} (inside/outside index ratio) must be finite and in [{:.4g}, {}], "
            "got {}",
            what, param, 1.0 / detail::kMaxEta, detail::kMaxEta, eta);
}
}  // namespace

Multipole::Multipole(double sigmaAPerMm, double sigmaSPrimePerMm, double thicknessMm, double etaTop,
                     double etaBottom, int dipolePairs, const std::string& what) {
    detail::requirePositive(what, "sigma_a (mm^-1)", sigmaAPerMm);
    detail::requirePositive(what, "sigma_s_prime (mm^-1)", sigmaSPrimePerMm);
    requireRatio(what, "eta (top face)", etaTop);
    mSemiInfinite = thicknessMm == kSemiInfinite;
    if (!mSemiInfinite) {
        detail::requirePositive(what, "thickness_mm", thicknessMm);
        requireRatio(what, "eta (bottom face)", etaBottom);
    }
    if (dipolePairs != kAutoDipolePairs && (dipolePairs < 0 || dipolePairs > kMaxDipolePairs))
        throw Error("{}: dipole pairs must be in [0, {}] (or automatic), got {}", what,
                    kMaxDipolePairs, dipolePairs);

    const double sigmaTPrime = sigmaAPerMm + sigmaSPrimePerMm;
    mAlbedo = sigmaSPrimePerMm / sigmaTPrime;
    mSigmaTrPerMm = std::sqrt(3.0 * sigmaAPerMm * sigmaTPrime);
    mRealDepthMm = 1.0 / sigmaTPrime;  // ℓ
    mThicknessMm = thicknessMm;
    const double diffusionMm = 1.0 / (3.0 * sigmaTPrime);  // D
    const double zbTopMm = 2.0 * boundaryMismatch(etaTop) * diffusionMm;

    if (mSemiInfinite) {  // the dipole (technique §2.2)
        mPairs = 0;
        mZbTopMm = zbTopMm;
        mRealZ = {mRealDepthMm};
        mVirtualZ = {-mRealDepthMm - 2.0 * zbTopMm};
        return;
    }
    if (thicknessMm <= mRealDepthMm)
        throw Error(
            "{}: thickness_mm = {} must exceed the transport mean free path "
            "1/sigma_t' = {:.4g} mm (the diffusion source lies inside the slab)",
            what, thicknessMm, mRealDepthMm);

    const double zbBottomMm = 2.0 * boundaryMismatch(etaBottom) * diffusionMm;
    const double periodMm = thicknessMm + zbTopMm + zbBottomMm;  // L
    mZbTopMm = zbTopMm;
    mPeriodMm = 2.0 * periodMm;
    if (dipolePairs == kAutoDipolePairs) {
        // The couple ±i carries flux ≈ α′σtr(2ℓ + 2z_b)e^(−2σtr i L) (expand the k = 0
        // spectra); the tail beyond n is a geometric series with ratio q = e^(−2σtr L).
        const double q = std::exp(-2.0 * mSigmaTrPerMm * periodMm);
        const double couple = mAlbedo * mSigmaTrPerMm * 2.0 * (mRealDepthMm + zbTopMm + zbBottomMm);
        int n = 1;
        while (n < kMaxDipolePairs && couple * std::pow(q, n + 1) / (1.0 - q) > 1e-9) ++n;
        mPairs = n;
    } else {
        mPairs = dipolePairs;
    }
    for (int i = -mPairs; i <= mPairs; ++i) {
        mRealZ.push_back(2.0 * i * periodMm + mRealDepthMm);
        mVirtualZ.push_back(2.0 * i * periodMm - mRealDepthMm - 2.0 * zbTopMm);
    }
}

double Multipole::reflectance(double radiusMm) const {
    double sum = 0.0;
    for (size_t i = 0; i < mRealZ.size(); ++i)
        sum += sourceFlux(mRealZ[i], mSigmaTrPerMm, radiusMm) -
               sourceFlux(mVirtualZ[i], mSigmaTrPerMm, radiusMm);
    return mAlbedo / (4.0 * std::numbers::pi) * sum;
}

double Multipole::transmittance(double radiusMm) const {
    if (mSemiInfinite) return 0.0;
    double sum = 0.0;
    for (size_t i = 0; i < mRealZ.size(); ++i)
        sum += sourceFlux(mThicknessMm - mRealZ[i], mSigmaTrPerMm, radiusMm) -
               sourceFlux(mThicknessMm - mVirtualZ[i], mSigmaTrPerMm, radiusMm);
    return mAlbedo / (4.0 * std::numbers::pi) * sum;
}

// The spectra in closed form. Every pair i ≠ 0 has images of known sign whose
// e^(−|z| s) terms are geometric in |i| with ratio q = e^(−2Ls), so the 2n+1 pairs sum to
// the i = 0 pair plus G = Σ_(j=1..n) q^(j−1) = (1 − qⁿ)/(1 − q) times four exponentials
// (exponents written so that none is positive). This makes a spectrum O(1) in n, which
// matters for the layered quadrature (thousands of frequencies).
namespace {
double geometricPairs(double q, double oneMinusQ, int n) {
    if (n == 0) return 0.0;
    if (oneMinusQ < 1e-12) return n;  // q → 1
    return -std::expm1(n * std::log(q)) / oneMinusQ;
}
}  // namespace

double Multipole::reflectanceSpectrum(double freqPerMm) const {
    const double s = std::sqrt(mSigmaTrPerMm * mSigmaTrPerMm + freqPerMm * freqPerMm);
    const double l = mRealDepthMm, v = mRealDepthMm + 2.0 * mZbTopMm;  // ℓ, ℓ + 2z_b,top
    double sum = std::exp(-l * s) + std::exp(-v * s);
    if (mPairs > 0) {
        const double p = mPeriodMm;  // 2L
        const double g = geometricPairs(std::exp(-p * s), -std::expm1(-p * s), mPairs);
        // i = j: +e^(−(jP+ℓ)s) − e^(−(jP−ℓ−2z_b)s); i = −j: −e^(−(jP−ℓ)s) + e^(−(jP+ℓ+2z_b)s).
        sum += g * (std::exp(-(p + l) * s) - std::exp(-(p - v) * s) - std::exp(-(p - l) * s) +
                    std::exp(-(p + v) * s));
    }
    return 0.5 * mAlbedo * sum;
}

double Multipole::transmittanceSpectrum(double freqPerMm) const {
    if (mSemiInfinite) return 0.0;
    const double s = std::sqrt(mSigmaTrPerMm * mSigmaTrPerMm + freqPerMm * freqPerMm);
    const double d = mThicknessMm, l = mRealDepthMm, v = mRealDepthMm + 2.0 * mZbTopMm;
    double sum = std::exp(-(d - l) * s) - std::exp(-(d + v) * s);
    if (mPairs > 0) {
        const double p = mPeriodMm;
        const double g = geometricPairs(std::exp(-p * s), -std::expm1(-p * s), mPairs);
        // i = j: −e^(−(jP+ℓ−d)s) + e^(−(jP−d−ℓ−2z_b)s); i = −j: +e^(−(jP+d−ℓ)s) −
        // e^(−(jP+d+ℓ+2z_b)s).
        sum += g * (-std::exp(-(p + l - d) * s) + std::exp(-(p - d - v) * s) +
                    std::exp(-(p + d - l) * s) - std::exp(-(p + d + v) * s));
    }
    return 0.5 * mAlbedo * sum;
}

MultipoleRgb::MultipoleRgb(const ScatteringMedium& medium, double thicknessMm, double etaBottom,
                           int dipolePairs, const std::string& what) {
    medium.validate(what);
    for (int c = 0; c < 3; ++c)
        mChannels.emplace_back(medium.sigmaAPerMm[c], medium.sigmaSPrimePerMm[c], thicknessMm,
                               medium.eta, etaBottom, dipolePairs,
                               fmt::format("{} ({} channel)", what, detail::channelName(c)));
}

glm::dvec3 MultipoleRgb::reflectance(double radiusMm) const {
    return {mChannels[0].reflectance(radiusMm), mChannels[1].reflectance(radiusMm),
            mChannels[2].reflectance(radiusMm)};
}

glm::dvec3 MultipoleRgb::transmittance(double radiusMm) const {
    return {mChannels[0].transmittance(radiusMm), mChannels[1].transmittance(radiusMm),
            mChannels[2].transmittance(radiusMm)};
}

glm::dvec3 MultipoleRgb::totalReflectance() const {
    return {mChannels[0].totalReflectance(), mChannels[1].totalReflectance(),
            mChannels[2].totalReflectance()};
}

glm::dvec3 MultipoleRgb::totalTransmittance() const {
    return {mChannels[0].totalTransmittance(), mChannels[1].totalTransmittance(),
            mChannels[2].totalTransmittance()};
}

}  // namespace dermis::physics
