#pragma once
// The CPU side of the separable blur chain (technique §2.5, §2.8, §3.1–§3.3, §3.5): the
// seven-tap kernel, the per-level blur increments of a Gaussian-sum profile, the unit
// bookkeeping from stretch to tap spacing, and a CPU reference of the blur passes that
// the GPU tests compare the GL passes against.
//
// Units: variances in mm², standard deviations in mm, stretch S in texels/mm, spacings
// in texels or in UV (fractions of the texture size), as the names say.
#include <array>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "dermis/physics/GaussianSum.h"

namespace dermis::physics {

// --- The seven-tap kernel (technique §3.1) ---------------------------------------------------

// Number of taps per pass: offsets −3 … +3 tap spacings.
inline constexpr int kTapCount = 7;

// The weights as printed in the chapter. They sum to 1.001, so a flat field brightens by
// 0.1 % per pass (0.6 % over a 6-pass chain): kept for reference and comparison only.
inline constexpr std::array<float, kTapCount> kSevenTapWeights{0.006f, 0.061f, 0.242f, 0.383f,
                                                               0.242f, 0.061f, 0.006f};

// The weights the passes use: a unit-σ Gaussian integrated over each unit bin around the
// tap, Φ(i + ½) − Φ(i − ½) for i = −3 … 3 (which is what the printed ones are, rounded),
// renormalised to sum exactly 1 so that a flat field stays flat. Index 3 is the centre.
std::array<double, kTapCount> sevenTapWeights();

// Σ_i w_i i² for sevenTapWeights(): the discrete kernel's variance in units of
// spacing², 1.07633 (1.07583 before renormalisation; the "1.08" of technique §3.1).
double sevenTapVarianceSpacing2();

// Multiply the tap spacing by this to make the seven-tap kernel's variance exactly the
// target σ² instead of ≈ 1.08 σ² (technique §3.1): 1/√sevenTapVarianceSpacing2() = 0.96389.
// A literal so it is usable in constant expressions; BlurKernelTest checks it against
// the formula to 1e-12.
inline constexpr double kSpacingCompensation = 0.96389028502423124;

// --- Blur levels of a profile (technique §2.5, §2.8) ------------------------------------------

// One level of the blur hierarchy. Level 0 is the raw irradiance; level i > 0 is made
// from level i − 1 by a U and a V pass with standard deviation deltaSigmaMm, because
// variances add (technique §2.5).
struct BlurStep {
    int level = 0;
    double varianceMm2 = 0.0;       // total variance of this level, mm²
    double deltaVarianceMm2 = 0.0;  // v_i − v_(i−1), mm² (0 for level 0)
    double deltaSigmaMm = 0.0;      // √(v_i − v_(i−1)), mm: the σ of this level's blur
    // deltaSigmaMm · kSpacingCompensation: the tap spacing in mm that gives the seven-tap
    // kernel exactly deltaVarianceMm2 (technique §3.1). The shader multiplies it by the
    // stretch S [texels/mm] and divides by the texture size (tapSpacingUv).
    double tapSpacingMm = 0.0;
};

// Which level serves each profile term, and how every level is made.
struct LevelPlan {
    std::vector<BlurStep> steps;  // steps[i].level == i; steps[0] is the raw irradiance
    std::vector<int> termLevel;   // termLevel[t]: index into steps for profile.terms[t]
};

// Every term gets a blurred level of its own (terms with equal variance share one);
// level 0, the raw irradiance, is taken to have variance firstLevelVarianceMm2 already
// (0: point-sampled lighting). For the book table and 0 this gives Δσ = 0.080, 0.2049,
// 0.3723, 0.6164, 1.1929, 2.3281 mm (technique §2.8). Throws dermis::Error if the terms are
// not sorted by variance or a term's variance is below firstLevelVarianceMm2.
std::vector<BlurStep> computeBlurSteps(const GaussianSum& profile,
                                       double firstLevelVarianceMm2 = 0.0);

// Like computeBlurSteps, but terms with variance ≤ unblurredVarianceMm2 (narrower than a
// texel: the caller decides, e.g. the variance of the texel footprint) are served by the
// raw irradiance, level 0, without a blur. Level 0 then stands for the widest of those
// terms (its variance is theirs, so the next level blurs by the remainder, as in technique
// §2.8's book column: 1 → 2 is √(0.0484 − 0.0064) = 0.2049 mm). With no such term,
// level 0 has variance 0. Same errors as computeBlurSteps.
LevelPlan planLevels(const GaussianSum& profile, double unblurredVarianceMm2);

// --- Unit bookkeeping (technique §3.2, §3.3) -------------------------------------------------

// Stretch in texels/mm from the world distance between adjacent texels, |∂P/∂x_tex|
// [world units/texel], and the model's scale [mm per world unit]:
//     S = 1 / (worldUnitsPerTexel · mmPerWorldUnit).
double stretchTexelsPerMm(double worldUnitsPerTexel, double mmPerWorldUnit);

// Stretch in texels/mm from a value stored in the stretch map as
//     stored = storageScale · S_world [texels/world unit]
// (the talk stores with storageScale = 0.001 to fit 8 bits, technique §3.3):
//     S = stored / storageScale / mmPerWorldUnit.
double stretchTexelsPerMmFromStored(double storedStretch, double storageScale,
                                    double mmPerWorldUnit);

// Tap spacing of one pass in texels: Δσ [mm] · S [texels/mm].
double tapSpacingTexels(double spacingMm, double stretchTexelsPerMm);

// Tap spacing of one pass in UV (technique §3.2): Δu = Δσ [mm] · S_U [texels/mm] / W [texels]
// (and Δv with S_V and H). Taps at u + j·Δu, j = −3 … 3.
double tapSpacingUv(double spacingMm, double stretchTexelsPerMm, int textureSizeTexels);

// --- CPU reference of the passes ---------------------------------------------------------
//
// Sampling model, the same as a GL pass with GL_LINEAR + CLAMP_TO_EDGE that draws a
// full-screen quad: output texel i (centre (i + ½)/W) takes taps at texel-centre
// positions x_j = i + j·spacing, j = −3 … 3, each linearly interpolated between texels
// ⌊x_j⌋ and ⌊x_j⌋ + 1 with indices clamped to [0, W − 1]. A tap offset along U at a
// texel-centre row is exactly GL's bilinear lookup.
//
// Coverage mask (technique §3.5 option 3, "reject taps on no-object texels and renormalise"):
// with a mask (1 inside the charts, 0 outside, size w·h), each tap samples src·mask and
// mask with the same interpolation and the result is Σ w_j (src·mask)(x_j) /
// Σ w_j mask(x_j) — a normalised convolution. A tap that falls wholly outside gets weight
// 0, one that straddles the border gets the inside part only, so a constant field stays
// exactly constant up to the chart border. Texels whose own mask is 0 are copied from
// src unchanged. The GPU equivalent samples a premultiplied (src·mask) texture, which
// the irradiance target already is when it is cleared to 0 outside the charts.

enum class BlurAxis { U, V };

// One pass along `axis` with a uniform spacing in texels. src and the result are w·h
// RGBA texels, row-major, row 0 first.
std::vector<glm::vec4> blurPass(const std::vector<glm::vec4>& src, int w, int h, BlurAxis axis,
                                double spacingTexels, const std::vector<float>* mask = nullptr);

// One pass with a per-texel spacing in texels (w·h values, e.g. Δσ·S(uv) from a stretch
// map): what the GL pass does with the stretch texture (technique §3.2, §3.4).
std::vector<glm::vec4> blurPass(const std::vector<glm::vec4>& src, int w, int h, BlurAxis axis,
                                const std::vector<float>& spacingTexels,
                                const std::vector<float>* mask = nullptr);

// A U pass then a V pass (one level of the chain).
std::vector<glm::vec4> blurSeparable(const std::vector<glm::vec4>& src, int w, int h,
                                     double spacingTexelsU, double spacingTexelsV,
                                     const std::vector<float>* mask = nullptr);

// One 1D pass of a scalar signal, same sampling model (mask optional, same length).
std::vector<double> blurLine(std::span<const double> signal, double spacingTexels,
                             std::span<const double> mask = {});

// The chain's 1D impulse response: a unit delta at sizeTexels/2 blurred by one pass per
// entry of spacingsTexels, in order.
std::vector<double> blurImpulseResponse1D(int sizeTexels, std::span<const double> spacingsTexels);

// The variance (second central moment, texels²) that one pass at `spacingTexels` adds to
// an image, including the linear interpolation's own spread: a tap at fractional offset
// f = frac(j·s) spreads a delta over two texels, adding f(1 − f):
//     Σ_j w_j ((j s)² + f_j (1 − f_j)).
// For an integer spacing this is sevenTapVarianceSpacing2() · s².
double passVarianceTexels2(double spacingTexels);

}  // namespace dermis::physics
