#pragma once
// The multipole diffusion profile of a slab of finite thickness (Donner & Jensen 2005;
// technique §2.3): reflectance R(r) at the face the light enters and transmittance T(r) at
// the opposite face, from 2n+1 dipole pairs mirrored about the two extrapolated
// boundaries. Units and the Hankel convention as in Dipole.h (mm, mm⁻¹, mm⁻², rad/mm).
//
// With faces of different index ratios (technique §2.3 note, DJ05): z_b differs per face,
// z_b,top = 2 A_top D, z_b,bottom = 2 A_bottom D, D = 1/(3σt′), ℓ = 1/σt′, and with the
// period L = d + z_b,top + z_b,bottom the pair i = −n … n sits at
//   z_r,i = 2iL + ℓ,   z_v,i = 2iL − ℓ − 2 z_b,top.
// For equal faces L = d + 2z_b, which is technique §2.3's form; for n = 0 or d → ∞ the
// reflectance is exactly the dipole of technique §2.2.
#include <glm/vec3.hpp>
#include <limits>
#include <string>
#include <vector>

#include "dermis/physics/Dipole.h"

namespace dermis::physics {

inline constexpr double kSemiInfinite = std::numeric_limits<double>::infinity();

// Number of dipole pairs (n: 2n+1 pairs). kAutoDipolePairs picks the smallest n whose
// dropped images carry < 1e-9 of the flux (a geometric tail bound), at most
// kMaxDipolePairs. "A few" (3–5, technique §2.3) suffices when σtr·d is large; weakly
// absorbing thin slabs need more, because the images' fields decay as e^(−2σtr i L).
inline constexpr int kAutoDipolePairs = -1;
inline constexpr int kMaxDipolePairs = 2000;

// One channel of one slab.
class Multipole {
public:
    // sigmaAPerMm, sigmaSPrimePerMm: finite, > 0.
    // thicknessMm: finite and larger than ℓ = 1/σt′ (the diffusion source must lie inside
    //   the slab), or kSemiInfinite (then this is the dipole and transmits nothing).
    // etaTop: inside/outside index ratio at the face the light enters; etaBottom: at the
    //   opposite face (ignored when semi-infinite). Each finite, in [1/3, 3]; 1 is
    //   index-matched. The outermost face of a material is η > 1 against air.
    // dipolePairs: n in [0, kMaxDipolePairs], or kAutoDipolePairs.
    // Throws dermis::Error naming `what` and the parameter.
    Multipole(double sigmaAPerMm, double sigmaSPrimePerMm, double thicknessMm, double etaTop,
              double etaBottom, int dipolePairs = kAutoDipolePairs,
              const std::string& what = "multipole");

    double reflectance(double radiusMm) const;    // R(r), mm⁻²
    double transmittance(double radiusMm) const;  // T(r), mm⁻², at the opposite face
    // ∫ 2πr R dr and ∫ 2πr T dr, closed form: (α′/2) Σ ± sgn(z) e^(−σtr|z|).
    double totalReflectance() const { return reflectanceSpectrum(0.0); }
    double totalTransmittance() const { return transmittanceSpectrum(0.0); }
    // Hankel spectra R̂(k), T̂(k) (Dipole.h convention), closed form, O(1) in n.
    double reflectanceSpectrum(double freqPerMm) const;
    double transmittanceSpectrum(double freqPerMm) const;

    bool semiInfinite() const { return mSemiInfinite; }
    double thicknessMm() const { return mThicknessMm; }
    int dipolePairs() const { return mPairs; }
    double albedo() const { return mAlbedo; }
    double sigmaTrPerMm() const { return mSigmaTrPerMm; }
    double realDepthMm() const { return mRealDepthMm; }  // ℓ = 1/σt′

    // Depths of the real sources and virtual images below the entry face, mm (signed;
    // negative above it), pair i = −n … n in order.
    const std::vector<double>& realSourceDepthsMm() const { return mRealZ; }
    const std::vector<double>& virtualSourceDepthsMm() const { return mVirtualZ; }

private:
    double mAlbedo = 0.0, mSigmaTrPerMm = 0.0, mRealDepthMm = 0.0, mThicknessMm = 0.0;
    double mZbTopMm = 0.0;   // z_b at the entry face
    double mPeriodMm = 0.0;  // 2L, the spacing of the pairs
    bool mSemiInfinite = false;
    int mPairs = 0;
    std::vector<double> mRealZ, mVirtualZ;
};

// The three channels of one slab of `medium` (medium.eta is the top face's ratio).
class MultipoleRgb {
public:
    MultipoleRgb(const ScatteringMedium& medium, double thicknessMm, double etaBottom,
                 int dipolePairs = kAutoDipolePairs, const std::string& what = "multipole");
    glm::dvec3 reflectance(double radiusMm) const;
    glm::dvec3 transmittance(double radiusMm) const;
    glm::dvec3 totalReflectance() const;
    glm::dvec3 totalTransmittance() const;
    const Multipole& channel(int c) const { return mChannels[c]; }

private:
    std::vector<Multipole> mChannels;  // 3
};

}  // namespace dermis::physics
