#pragma once
// Layered materials (Donner & Jensen 2005; technique §2.3): slabs stacked on each other,
// combined by the Kubelka–Munk rule in the frequency domain, where the 2D convolutions
// of radial profiles become products of their zero-order Hankel spectra (Dipole.h):
//
//   R₁₂ = R₁⁺ + T₁⁺ R₂ T₁⁻ / (1 − R₁⁻ R₂),   T₁₂ = T₁⁺ T₂ / (1 − R₁⁻ R₂),
//
// applied from the bottom layer up. ⁺ is light going down (entering the slab through its
// top face), ⁻ light coming back up from the layer below (a slab seen from its bottom
// face, i.e. the multipole with its faces swapped). With equal faces R⁻ = R⁺ and
// T⁻ = T⁺, which is technique §2.3's form. Each slab's spectra are the multipole's closed
// forms (Multipole.h), so the forward transform is exact; the way back to R(r) is a
// numerical inverse Hankel transform of what the lower layers add (the top layer's own
// R₁⁺(r) is added in closed form).
//
// Index ratios: layer i (absolute index η_i against air = 1) has the ratio η_i/η_(i−1) at
// its top face and η_i/η_(i+1) at its bottom face; above the stack and below a finite
// last layer is air. Equal indices give A ≈ 1 (index-matched) between layers.
#include <functional>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "dermis/physics/Dipole.h"
#include "dermis/physics/Multipole.h"

namespace dermis::physics {

inline constexpr int kMaxLayers = 8;

struct Layer {
    ScatteringMedium medium;  // σa, σs′ (mm⁻¹) per channel; η against air, (1, 3]
    double thicknessMm = kSemiInfinite;  // > 1/σt′ of every channel; kSemiInfinite: last only
};

struct LayeredOptions {
    int dipolePairs = kAutoDipolePairs;  // per slab (Multipole.h)
    // Highest frequency the inverse transform integrates to, rad/mm. When the spectrum
    // has not decayed by then (a top layer only a hair thicker than 1/σt′), the spectrum is
    // rolled off smoothly with e^(−v k²/2), i.e. the profile is convolved with a Gaussian
    // of variance v = 72/k² (σ ≈ 0.004 mm at the default): far below the 0.02 mm step of
    // a fit, and without the ringing of a hard cut.
    double maxFrequencyPerMm = 2000.0;
};

class LayeredProfile {
public:
    // 1 … kMaxLayers layers, top first; every layer but the last finite. Throws
    // dermis::Error naming "<what>[i]" and the parameter.
    explicit LayeredProfile(std::vector<Layer> layers, const LayeredOptions& options = {},
                            const std::string& what = "layers");

    const std::vector<Layer>& layers() const { return mLayers; }

    // Combined spectra of the stack, per channel (closed forms, no quadrature).
    glm::dvec3 reflectanceSpectrum(double freqPerMm) const;
    glm::dvec3 transmittanceSpectrum(double freqPerMm) const;  // 0 for a semi-infinite base
    glm::dvec3 totalReflectance() const { return reflectanceSpectrum(0.0); }
    glm::dvec3 totalTransmittance() const { return transmittanceSpectrum(0.0); }

    // R(r) per channel, mm⁻², at each radius (mm, finite, ≥ 0). Quadratures are built per
    // octave of radius, so ask for all radii in one call. Throws dermis::Error when the
    // request would need more than ~2e9 Bessel evaluations (far radii × a wide band).
    std::vector<glm::dvec3> reflectance(const std::vector<double>& radiiMm) const;
    glm::dvec3 reflectance(double radiusMm) const;

    // The top layer's own reflectance R₁⁺(r) (closed form), and the frequency (rad/mm)
    // where the lower layers' contribution to the spectrum has decayed (or the cap).
    glm::dvec3 topLayerReflectance(double radiusMm) const;
    double bandLimitPerMm() const { return mBandLimitPerMm; }
    // Variance (mm²) of the roll-off Gaussian applied to the lower layers' part; 0 if none.
    double rollOffVarianceMm2() const { return mRollOffVarianceMm2; }

private:
    // ⁺ (down) and ⁻ (up) multipoles of each layer, per channel: mDown[i][c].
    std::vector<std::vector<Multipole>> mDown, mUp;
    std::vector<Layer> mLayers;
    double mBandLimitPerMm = 0.0, mRollOffVarianceMm2 = 0.0;

    // What the layers below add to the top layer's reflectance spectrum, per channel.
    glm::dvec3 lowerLayersSpectrum(double freqPerMm) const;
    void combine(double freqPerMm, glm::dvec3& reflectance, glm::dvec3& transmittance,
                 bool excludeTopReflectance) const;
};

// J0(x), the Bessel function of the first kind of order zero, for x ≥ 0: power series
// below 12, Hankel's asymptotic expansion above. Absolute error < 1e-10.
double besselJ0(double x);

// Numerical zero-order Hankel transforms in the Dipole.h convention, by composite
// 8-point Gauss–Legendre on panels that start at `finestMm`/`finestPerMm` wide near 0,
// grow geometrically and never exceed half (forward) or 3/4 (inverse, per octave of
// radii) of a period of the Bessel kernel.
//   forward: F(k) = ∫₀^maxRadius 2πr f(r) J0(kr) dr
//   inverse: f(r) = (1/2π) ∫₀^maxFreq k F(k) J0(kr) dk, evaluated at every radius
//            (throws dermis::Error beyond ~2e9 Bessel evaluations).
double hankelTransform(const std::function<double(double)>& profile, double freqPerMm,
                       double maxRadiusMm, double finestMm);
std::vector<double> inverseHankelTransform(const std::function<double(double)>& spectrum,
                                           const std::vector<double>& radiiMm, double maxFreqPerMm,
                                           double finestPerMm);

}  // namespace dermis::physics
