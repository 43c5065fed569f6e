#include "dermis/physics/Dipole.h"

#include <cmath>
#include <numbers>

#include "ParamChecks.h"

namespace dermis::physics {

double diffuseFresnelReflectance(double eta) {
    DERMIS_ASSERT(std::isfinite(eta) && eta > 0.0);
    if (eta >= 1.0) return -1.440 / (eta * eta) + 0.710 / eta + 0.668 + 0.0636 * eta;
    return -0.4399 + 0.7099 / eta - 0.3319 / (eta * eta) + 0.0636 / (eta * eta * eta);
}

double boundaryMismatch(double eta) {
    const double fdr = diffuseFresnelReflectance(eta);
    return (1.0 + fdr) / (1.0 - fdr);
}

double sourceFlux(double zMm, double sigmaTrPerMm, double radiusMm) {
    if (zMm == 0.0) return 0.0;
    const double d = std::sqrt(radiusMm * radiusMm + zMm * zMm);
    return zMm * (1.0 + sigmaTrPerMm * d) * std::exp(-sigmaTrPerMm * d) / (d * d * d);
}

double sourceFluxSpectrum(double zMm, double sigmaTrPerMm, double freqPerMm) {
    if (zMm == 0.0) return 0.0;
    const double s = std::sqrt(sigmaTrPerMm * sigmaTrPerMm + freqPerMm * freqPerMm);
    return 2.0 * std::numbers::pi * std::copysign(std::exp(-std::abs(zMm) * s), zMm);
}

void ScatteringMedium::validate(const std::string& what) const {
    for (int c = 0; c < 3; ++c) {
        detail::requirePositive(what, fmt::format("sigma_a[{}] (mm^-1)", detail::channelName(c)),
                                sigmaAPerMm[c]);
        detail::requirePositive(what,
                                fmt::format("sigma_s_prime[{}] (mm^-1)", detail::channelName(c)),
                                sigmaSPrimePerMm[c]);
    }
    detail::requireEtaAboveOne(what, "eta", eta);
}

Dipole::Dipole(double sigmaAPerMm, double sigmaSPrimePerMm, double eta, const std::string& what) {
    detail::requirePositive(what, "sigma_a (mm^-1)", sigmaAPerMm);
    detail::requirePositive(what, "sigma_s_prime (mm^-1)", sigmaSPrimePerMm);
    detail::requireEtaAboveOne(what, "eta", eta);
    // technique §2.2, term by term.
    const double sigmaTPrime = sigmaAPerMm + sigmaSPrimePerMm;
    mAlbedo = sigmaSPrimePerMm / sigmaTPrime;
    mSigmaTrPerMm = std::sqrt(3.0 * sigmaAPerMm * sigmaTPrime);
    mRealDepthMm = 1.0 / sigmaTPrime;
    mVirtualHeightMm = mRealDepthMm * (1.0 + 4.0 * boundaryMismatch(eta) / 3.0);
}

double Dipole::reflectance(double radiusMm) const {
    // The virtual source sits at −z_v above the surface; in the corrected form both
    // terms are added with z_v > 0 (technique §2.2: no spurious extra σ in the second term).
    return mAlbedo / (4.0 * std::numbers::pi) *
           (sourceFlux(mRealDepthMm, mSigmaTrPerMm, radiusMm) +
            sourceFlux(mVirtualHeightMm, mSigmaTrPerMm, radiusMm));
}

double Dipole::totalReflectance() const {
    return 0.5 * mAlbedo *
           (std::exp(-mSigmaTrPerMm * mRealDepthMm) + std::exp(-mSigmaTrPerMm * mVirtualHeightMm));
}

double Dipole::reflectanceSpectrum(double freqPerMm) const {
    return mAlbedo / (4.0 * std::numbers::pi) *
           (sourceFluxSpectrum(mRealDepthMm, mSigmaTrPerMm, freqPerMm) +
            sourceFluxSpectrum(mVirtualHeightMm, mSigmaTrPerMm, freqPerMm));
}

namespace {
Dipole channelDipole(const ScatteringMedium& m, int c, const std::string& what) {
    m.validate(what);
    return Dipole(m.sigmaAPerMm[c], m.sigmaSPrimePerMm[c], m.eta,
                  fmt::format("{} ({} channel)", what, detail::channelName(c)));
}
}  // namespace

DipoleRgb::DipoleRgb(const ScatteringMedium& medium, const std::string& what)
    : mChannels{channelDipole(medium, 0, what), channelDipole(medium, 1, what),
                channelDipole(medium, 2, what)} {}

glm::dvec3 DipoleRgb::reflectance(double radiusMm) const {
    return {mChannels[0].reflectance(radiusMm), mChannels[1].reflectance(radiusMm),
            mChannels[2].reflectance(radiusMm)};
}

glm::dvec3 DipoleRgb::totalReflectance() const {
    return {mChannels[0].totalReflectance(), mChannels[1].totalReflectance(),
            mChannels[2].totalReflectance()};
}

}  // namespace dermis::physics
