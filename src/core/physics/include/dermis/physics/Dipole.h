#pragma once
// The corrected dipole diffusion profile of a semi-infinite, homogeneous, highly
// scattering medium (Jensen et al. 2001 with the Jensen & Buhler 2002 correction;
// technique §2.2), and the building blocks the multipole (technique §2.3) shares with it.
//
// Units: lengths in mm, coefficients in mm⁻¹, profiles R(r) in mm⁻² (exitance per unit
// incident power per unit area), frequencies k in rad/mm. Everything is per colour
// channel; the *Rgb helpers evaluate the three channels of a ScatteringMedium.
//
// Frequency domain: spectra are zero-order Hankel transforms with the 2D Fourier
// convention  F(k) = ∫₀^∞ 2πr f(r) J0(kr) dr,  so that a 2D convolution of radial
// profiles is a product of spectra, F(0) is the total R_d, and the inverse is
// f(r) = (1/2π) ∫₀^∞ k F(k) J0(kr) dk.
#include <glm/vec3.hpp>
#include <string>

namespace dermis::physics {

// Diffuse (hemispherically averaged) Fresnel reflectance F_dr of a boundary whose
// inside/outside index ratio is eta (technique §2.2). eta ≥ 1: Jensen et al. 2001,
// −1.440/η² + 0.710/η + 0.668 + 0.0636η; eta < 1 (an interface to a denser layer below,
// used by Layered): Egan & Hilgeman's fit −0.4399 + 0.7099/η − 0.3319/η² + 0.0636/η³.
// Both give ≈ 0 at eta = 1 (index-matched). Precondition: eta finite and > 0.
double diffuseFresnelReflectance(double eta);

// Boundary mismatch factor A = (1 + F_dr)/(1 − F_dr) (technique §2.2): A ≈ 2.60 for η = 1.3,
// ≈ 3.25 for η = 1.4, ≈ 1 for an index-matched boundary.
double boundaryMismatch(double eta);

// Flux through a face from one isotropic point source at signed depth zMm below it
// (negative: above it), in the diffusion approximation:
//   z (1 + σtr d) e^(−σtr d) / d³,  d = √(r² + z²).
// Each real source or virtual image of the dipole and multipole contributes one such
// term, times ±α′/4π (technique §2.2, §2.3).
double sourceFlux(double zMm, double sigmaTrPerMm, double radiusMm);
// Its Hankel transform (see the header comment): 2π sgn(z) e^(−|z| √(σtr² + k²)).
// Derived from Sommerfeld's identity ∫ e^(−σ√(r²+z²))/√(r²+z²) J0(kr) r dr =
// e^(−|z|√(σ²+k²))/√(σ²+k²), differentiated in z; at k = 0 it is the term's
// total flux 2π sgn(z) e^(−σtr|z|).
double sourceFluxSpectrum(double zMm, double sigmaTrPerMm, double freqPerMm);

// Optical properties of a homogeneous medium, per channel (linear R, G, B).
struct ScatteringMedium {
    glm::dvec3 sigmaAPerMm{0.0};       // absorption coefficient σa, mm⁻¹, finite, > 0
    glm::dvec3 sigmaSPrimePerMm{0.0};  // reduced scattering σs′ = σs (1 − g), mm⁻¹, finite, > 0
    double eta = 1.3;                  // index of refraction relative to the outside, > 1

    // Throws dermis::Error naming `what` and the offending parameter.
    void validate(const std::string& what) const;
};

// One channel of the dipole (technique §2.2). All distances mm.
class Dipole {
public:
    // Throws dermis::Error (naming `what`) unless σa > 0, σs′ > 0 and η > 1, all finite.
    Dipole(double sigmaAPerMm, double sigmaSPrimePerMm, double eta,
           const std::string& what = "dipole");

    // R(r), mm⁻²: (α′/4π)[z_r(1+σtr d_r)e^(−σtr d_r)/d_r³ + z_v(1+σtr d_v)e^(−σtr d_v)/d_v³].
    double reflectance(double radiusMm) const;
    // R_d = ∫ 2πr R dr = (α′/2)(e^(−σtr z_r) + e^(−σtr z_v)), closed form (the same as
    // Jensen 2001's (α′/2)(1 + e^(−(4/3)A√(3(1−α′)))) e^(−√(3(1−α′)))).
    double totalReflectance() const;
    // R̂(k) = (α′/2)(e^(−z_r s) + e^(−z_v s)), s = √(σtr² + k²).
    double reflectanceSpectrum(double freqPerMm) const;

    double albedo() const { return mAlbedo; }                    // α′ = σs′/σt′
    double sigmaTrPerMm() const { return mSigmaTrPerMm; }        // σtr = √(3 σa σt′)
    double realDepthMm() const { return mRealDepthMm; }          // z_r = 1/σt′
    double virtualHeightMm() const { return mVirtualHeightMm; }  // z_v = z_r (1 + 4A/3)

private:
    double mAlbedo = 0.0, mSigmaTrPerMm = 0.0, mRealDepthMm = 0.0, mVirtualHeightMm = 0.0;
};

// The dipole of each channel of `medium` (validated, naming `what`).
class DipoleRgb {
public:
    explicit DipoleRgb(const ScatteringMedium& medium, const std::string& what = "dipole");
    glm::dvec3 reflectance(double radiusMm) const;
    glm::dvec3 totalReflectance() const;
    const Dipole& channel(int c) const { return mChannels[c]; }

private:
    Dipole mChannels[3];
};

}  // namespace dermis::physics
