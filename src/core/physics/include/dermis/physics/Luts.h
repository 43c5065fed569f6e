#pragma once
// Look-up tables the shaders sample, computed on the CPU (technique §4.4, §5.2).
//
// Layout shared by every table here, chosen to match what GL does with a square texture
// filled by drawing a screen-aligned quad and sampled with GL_LINEAR + CLAMP_TO_EDGE:
//   - `size × size` floats, row-major, texel (i, j) at index j·size + i;
//   - texel centres: column i holds x = (i + 0.5)/size, row j holds y = (j + 0.5)/size,
//     so row 0 is the smallest y (texture coordinate t = 0 in GL);
//   - sampleTable() reproduces GL's bilinear lookup at texture coordinate (x, y).
// Outside the outermost texel centres a lookup is clamped to the edge texel, so a shader
// that samples at x = N·H = 1 sees the value stored at 1 − 0.5/size (see LutsTest for
// what that costs the Beckmann table at small m).
#include <vector>

namespace dermis::physics {

// Bilinear lookup of a size × size table at (x, y) ∈ [0, 1]², texel-centre convention
// and clamp-to-edge as above (double precision; GL's filter weights have fewer bits).
double sampleTable(const std::vector<float>& table, int size, double x, double y);

// --- Beckmann texture (technique §5.2) -----------------------------------------------------
// Encoding t = 0.5 · P_H^0.1, clamped to [0, 1]: compresses P_H's range (up to 1/m²)
// into 8 bits. t = 1 ⇔ P_H = 1024, so the peak saturates for m < 1/32.
double encodeBeckmann(double ph);
// Inverse of encodeBeckmann: P_H = (2t)^10.
double decodeBeckmannLut(double t);
// x = c = N·H ∈ [0, 1], y = m ∈ [0, 1], value encodeBeckmann(P_H(c, m)); 512² as in
// the chapter. Row 0 is the smallest m.
std::vector<float> computeBeckmannLut(int size = 512);

// --- Specular albedo and the ρdt table (technique §4.4) ------------------------------------
// T_spec(c, m) = ∫_{Ω+} f_KSK(N, V, ω; m, f0) (N·ω) dω with ρs = 1, N = +z and the fixed
// direction at polar angle arccos(c). f_KSK is symmetric in its two directions
// (P_H(N·H), F(V·H) = F(L·H) and h·h are), so it does not matter whether the fixed one
// is called V (the table's construction in technique §4.4) or L (the definition of ρdt(x, L)).
// With the chapter's BRDF, T ≈ π·F0 at normal incidence (technique §4.4 units caution).
//
// Quadrature: the integral is taken over the half vector H rather than ω. With
// ω = 2(V·H)H − V, dω = 4(V·H) dω_H and h·h = 4(V·H)², and the substitution
// s = 1 − exp(−tan²θ_H / m²) turns P_H cosθ_H dω_H into ds dφ / 2, so
//     T = ½ ∫₀¹ ds ∫₀^{2π} dφ  F(V·H) · max(N·ω, 0) / ((V·H)(N·H)),
// whose integrand is bounded, continuous and of the same shape for every m (the
// Beckmann lobe is what has been flattened out). `polarSteps` midpoints in s, graded
// towards both ends; for each, the φ-range where N·ω > 0 is solved in closed form and
// covered by `azimuthSteps` midpoints graded towards its end (mirror symmetry about the
// plane of N and V halves it; details in Luts.cpp). Accuracy: ≤ 4e-6 relative at 256²,
// ≤ 5e-5 at 128², for m ∈ [0.01, 1] down to c ≈ 0.01, where a quadrature over ω
// struggles with the pole of 1/(h·h) at ω = −V just below the horizon (LutsTest checks
// against Gauss–Legendre integration of the definition over ω).
double specularAlbedoT(double cosTheta, double roughnessM, double f0, int polarSteps = 256,
                       int azimuthSteps = 256);

// T_spec tabulated over x = c ∈ [0, 1], y = m ∈ (0, 1] (texel centres, row 0 = smallest
// m), for a shader that evaluates ρdt = 1 − ρs·T (technique §4.2, §4.3 step 5).
// 128² quadrature nodes per texel: a 64² table takes ≈ 1.2 s. At the default size and
// f0 the values range from 0.0329 (c = m = 0.992) to 2.612 (c = 0.023, m = 0.0078).
// Bilinear lookups reproduce T to 1.5e-3 absolute for c, m ≥ 0.1.
std::vector<float> computeRhoDtTable(int size = 64, double f0 = 0.02778, int polarSteps = 128,
                                     int azimuthSteps = 128);

// Energy-conservation factor (technique §4.4): ρdt = max(1 − ρs · T(cosθ, m), 0), T looked up
// bilinearly in a table from computeRhoDtTable(size). This is the chapter's
// normalisation (ρs absorbs the π of T); clamped at 0 because KSK is not energy-bounded
// at grazing angles (T > 1 for small m).
double rhoDt(double cosTheta, double roughnessM, double rhoS, const std::vector<float>& table,
             int size);
// The same, with T integrated directly instead of looked up.
double rhoDtExact(double cosTheta, double roughnessM, double rhoS, double f0);

}  // namespace dermis::physics
