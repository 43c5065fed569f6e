#pragma once
// Diffuse environment light as order-2 spherical harmonics (technique §7 "Environment light";
// docs/environment.md): Ramamoorthi & Hanrahan 2001, "An Efficient Representation for
// Irradiance Environment Maps". An equirectangular radiance map is projected onto the 9
// real SH basis functions Y_lm (l ≤ 2); each band is multiplied by the clamped-cosine
// convolution factor Â_0 = π, Â_1 = 2π/3, Â_2 = π/4, so the 9 coefficients give the
// physical irradiance E(n) = ∫ L(ω) max(n·ω, 0) dω directly. A uniform environment of
// radiance L gives E = π·L, i.e. the same diffuse light as a head-on directional light
// of intensity π·L (lights.glsl: a directional light delivers irradiance `color`).
//
// Integration guide: load the map (io::loadImageF, 3 channels), `projectEquirect` once
// at scene load, upload `shaderCoefficients(sh)` to `uniform vec3 uShIrradiance[9]` and
// call `shIrradiance(N)` from shaders/common/sh_irradiance.glsl; multiply by the AO map
// (technique §7: environment terms get AO, direct light does not).
//
// Axes and the equirect convention (right-handed, +Y up, as the scene format):
//   column u ∈ [0, 1) (u = (x + ½)/width at texel centres) → azimuth φ = 2π·u,
//   row    v ∈ [0, 1] (row 0 = top)                        → polar angle θ = π·v from +Y,
//   direction in the map's frame d = (−sinθ·sinφ, cosθ, sinθ·cosφ).
// So the top row is +Y (up), the bottom row −Y, the image CENTRE (u = ½, v = ½) faces −Z
// (what the default camera at +Z sees behind the head), u = ¾ faces +X and u = 0 (the
// left and right edges) faces +Z. Increasing u turns right for a viewer inside the
// sphere, so the panorama is not mirrored. EquirectFrame::rotationYDeg then turns the
// whole environment about +Y (counter-clockwise seen from above, right-handed):
// world = R_y(rotationYDeg) · d. At 90° the centre faces −X, at 180° it faces +Z.
#include <array>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <string_view>

namespace dermis::physics {

// Placement of an equirect map in the world.
struct EquirectFrame {
    // Rotation of the environment about world +Y, degrees, counter-clockwise seen from
    // above (right-handed). Any finite value; 0 = the image centre faces −Z.
    double rotationYDeg = 0.0;
};

// Order-2 SH irradiance. coefficients[i] = Â_l · L_lm for i = l(l+1) + m, where
// L_lm = ∫ L(ω) Y_lm(ω) dω (linear RGB radiance, W·sr⁻¹·m⁻² or any consistent unit) and
// Y_lm are the real SH of R&H 2001 eq. 3 written in WORLD (x, y, z):
//   Y00 = 0.282095                 Y1−1 = 0.488603 y   Y10 = 0.488603 z   Y11 = 0.488603 x
//   Y2−2 = 1.092548 xy   Y2−1 = 1.092548 yz   Y20 = 0.315392 (3z² − 1)
//   Y21 = 1.092548 xz    Y22 = 0.546274 (x² − y²)
// (The basis' pole is world +Z, not up; that is only a choice of basis: the l ≤ 2 space
// is closed under rotation, so E(n) does not depend on it.) Units: E has the unit of
// L × sr, i.e. irradiance.
struct ShIrradiance {
    std::array<glm::vec3, 9> coefficients{};
};

// Number of SH coefficients (l ≤ 2) and the per-band convolution factors Â_l.
inline constexpr int kShCoefficientCount = 9;
double clampedCosineFactor(int band);  // Â_0 = π, Â_1 = 2π/3, Â_2 = π/4; DERMIS_ASSERT 0..2

// World direction of the map point (u, v) (convention above); unit length.
glm::dvec3 equirectDirection(double u, double v, const EquirectFrame& frame = {});
// The inverse: (u ∈ [0, 1), v ∈ [0, 1]) for a direction (need not be unit, must be ≠ 0).
glm::dvec2 equirectUv(const glm::dvec3& directionWorld, const EquirectFrame& frame = {});

// Projects an equirect radiance map (3 floats per texel, linear RGB, interleaved, row 0 =
// top, width·height texels) onto order-2 SH and applies Â_l. Each texel is taken as
// constant radiance over its lat-long rectangle, and its integral of every basis function
// is computed in closed form (solid angle Δφ·(cosθ_top − cosθ_bottom), i.e. the exact
// ∫ sinθ dθ dφ), so the projection is exact for the map as stored at any resolution,
// poles included. Negative values pass through (they are data, e.g. from gamut
// conversion). Throws dermis::Error naming `what` for an empty image, a size mismatch, a
// non-finite texel or a non-finite rotation.
ShIrradiance projectEquirect(std::span<const float> rgb, int width, int height,
                             const EquirectFrame& frame = {},
                             std::string_view what = "environment map");

// The uniform environment of radiance L (E = π·L everywhere).
ShIrradiance uniformEnvironment(const glm::vec3& radiance);

// Irradiance E(n) for a unit world normal n, clamped at 0 (order-2 SH rings slightly
// negative behind a small bright light: down to −4 % of its peak, docs/environment.md).
// Exactly the polynomial of shaders/common/sh_irradiance.glsl: it is
// evaluateShaderForm(shaderCoefficients(sh), n).
glm::vec3 evaluate(const ShIrradiance& sh, const glm::vec3& normalWorld);

// The values for `uniform vec3 uShIrradiance[9]`: coefficients[i] times the constant of
// Y_i, so the shader evaluates
//   E = k0 + k1·y + k2·z + k3·x + k4·xy + k5·yz + k6·(3z² − 1) + k7·xz + k8·(x² − y²)
// with k_i = uShIrradiance[i] and (x, y, z) the unit world normal, then max(E, 0).
std::array<glm::vec3, 9> shaderCoefficients(const ShIrradiance& sh);
// The CPU twin of `vec3 shIrradiance(vec3 n)` in shaders/common/sh_irradiance.glsl, term
// for term (float arithmetic, like the shader).
glm::vec3 evaluateShaderForm(const std::array<glm::vec3, 9>& k, const glm::vec3& normalWorld);

}  // namespace dermis::physics
