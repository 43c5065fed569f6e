#pragma once
// Specular BRDFs of the skin renderer (technique §5), as plain functions so the shaders can
// be checked against them.
//
// Convention used by every function here (technique §4.4 "units caution", §5.1): a BRDF
// factor f is returned such that the reflected radiance of a directional light of
// irradiance E (measured facing the light) is
//
//     L_out = E · ρs · max(N·L, 0) · f(N, V, L).
//
// The chapter's Beckmann term P_H leaves out the 1/π of a normalised NDF, so f is
// π × a physically normalised BRDF, matching a diffuse term written as albedo·E.
// Directions N, V, L are unit vectors in one common space pointing away from the
// surface (V towards the eye, L towards the light).
#include <array>
#include <glm/vec3.hpp>
#include <span>

namespace dermis::physics {

// Beckmann distribution without 1/π (technique §5.1):
//     P_H(c, m) = exp(−tan²α / m²) / (m² c⁴),  c = N·H = cos α, tan²α = (1 − c²)/c².
// cosNH ≤ 0 gives 0 (a half vector below the surface has no microfacets); cosNH > 1
// (rounding) is treated as 1. roughnessM must be > 0; P_H(1, m) = 1/m².
double beckmannPH(double cosNH, double roughnessM);

// Schlick's Fresnel approximation on the half vector (technique §5.1):
//     F = f0 + (1 − f0)(1 − cosVH)⁵.   F(1) = f0, F(0) = 1. cosVH is clamped to [0, 1].
double fresnelSchlick(double cosVH, double f0);

// Normal-incidence reflectance of a dielectric of refractive index ior against air,
// F0 = ((η − 1)/(η + 1))². Skin: η = 1.4 → 0.027777… (technique §5.1).
double f0FromIor(double ior);

// F0 of skin, η = 1.4 (technique §5.1); the chapter's listings round it to 0.028.
inline constexpr double kSkinF0 = (0.4 / 2.4) * (0.4 / 2.4);
// Average facial roughness (technique §5.3, the talk).
inline constexpr double kSkinRoughnessM = 0.3;

// Kelemen/Szirmay-Kalos specular (technique §5.1):
//     f_KSK = max(P_H(N·H, m) · F(V·H) / (h·h), 0),  h = L + V unnormalised, H = h/|h|.
// h·h = 4(L·H)² stands in for Cook–Torrance's geometry and 1/(4 N·L N·V) terms.
// Returns 0 when N·L ≤ 0, N·V ≤ 0 (the eye below the surface: a shading normal turned
// away at a silhouette) or L = −V. At N = V = L: f = f0 / (4 m²).
double kskSpecular(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L, double roughnessM,
                   double f0);

// One KSK lobe of a multi-lobe specular (technique §5.4).
struct Lobe {
    double weight = 1.0;      // relative shape weight, dimensionless, ≥ 0
    double roughnessM = 0.3;  // Beckmann m, (0, 1]
};

// The talk's four Adrianne lobes (technique §5.4). The weights sum to 1.1: they are shape
// weights, overall intensity comes from ρs; renormalise if ρs must keep its meaning.
inline constexpr std::array<Lobe, 4> kAdrianneLobes{
    {{0.1, 0.05}, {0.2, 0.10}, {0.3, 0.20}, {0.5, 0.30}}};

// Σ_j w_j · f_KSK(m_j) (technique §5.4). H, N·H and F are shared between lobes.
double kskSpecularLobes(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L,
                        std::span<const Lobe> lobes, double f0);

// --- The talk's comparison models (technique §5.1 "why not Phong or Blinn-Phong") -----------
//
// Normalisation: both are scaled so that, with the exponents matched to a Beckmann m
// below, their peak equals that of f_KSK with the Fresnel factor taken out (F = 1), and
// their directional albedo at normal incidence is within 2 % (m = 0.15) to 8 % (m = 0.3)
// of f_KSK/f0's (BrdfTest). They have no Fresnel and so no
// grazing-angle rise, which is exactly the difference the comparison is meant to show;
// multiply by f0 (or fold it into ρs) to compare them with kskSpecular at equal energy.
//
// Blinn-Phong: f = (n + 2)/8 · (N·H)ⁿ. Why (n + 2)/8: the normalised Blinn-Phong NDF is
// (n + 2)/(2π)·(N·H)ⁿ, which approximates the normalised Beckmann NDF P_H/π when
// n = 2/m² − 2 (their peaks are equal: (n + 2)/(2π) = 1/(π m²)). Putting it into f_KSK
// in place of P_H gives (n + 2)/2 · (N·H)ⁿ · F / (h·h); we take F = 1 and freeze h·h at
// its normal-incidence value 4, so that f_BP(N, N, N) = 1/(4 m²) = f_KSK(N, N, N)/f0.
// (In physical units this is the (n + 2)/(8π) Blinn-Phong BRDF, times π.)
// The more common (n + 8)/(8π) normalisation conserves energy for the BRDF itself but has
// a peak 1 + 6/(n + 2) times higher, i.e. it would not match the Beckmann lobe at skin's
// m ≈ 0.3 (n ≈ 20: a 27 % brighter peak).
double blinnPhongSpecular(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L,
                          double exponent);

// Phong: f = (n + 2)/2 · (R·V)ⁿ, R = 2(N·L)N − L, the normalised Phong lobe (its
// cosine-weighted integral around R is π in our ×π convention). With n = n_BP/4 (see
// phongExponentForBlinnPhong) its peak (n + 2)/2 = 1/(4m²) + 3/4 ≈ the Blinn-Phong peak.
double phongSpecular(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L,
                     double exponent);

// The usual Beckmann ↔ Blinn-Phong match n = 2/m² − 2 (equal NDF peaks and, for small m,
// equal lobe widths: (N·H)ⁿ ≈ exp(−n tan²α / 2) ≈ exp(−tan²α / m²)). m = 0.3 → 20.2.
double blinnPhongExponentForRoughness(double roughnessM);
// A Phong lobe about R is about 4× wider in angle² than a Blinn-Phong lobe about N at
// normal incidence (the half vector turns half as fast as R), so n_Phong ≈ n_BP / 4.
double phongExponentForBlinnPhong(double blinnPhongExponent);

}  // namespace dermis::physics
