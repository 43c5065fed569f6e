// Diffuse environment irradiance from order-2 spherical harmonics (technique §7 "Environment
// light"; Ramamoorthi & Hanrahan 2001; docs/environment.md). The CPU side is
// physics/SphericalHarmonics: upload shaderCoefficients(projectEquirect(map, ...)) here.
// The result is physical irradiance E(n) = ∫ L(ω) max(n·ω, 0) dω (a uniform environment
// of radiance L gives π·L), the same contract as a directional light's colour
// (lights.glsl), so it is added to the per-light sum and multiplied by AO, not by ρdt.
//
// uShIrradiance[i] = Â_l · L_lm · (constant of Y_lm), i = l(l+1) + m, linear RGB:
//   [0] 1   [1] y   [2] z   [3] x   [4] xy   [5] yz   [6] 3z² − 1   [7] xz   [8] x² − y²
// with (x, y, z) the unit WORLD normal (+Y up). All zeros = no environment.
uniform vec3 uShIrradiance[9];

// n: unit world-space normal. Clamped at 0: order-2 SH rings slightly negative behind a
// small bright light. Keep identical to physics::evaluateShaderForm().
vec3 shIrradiance(vec3 n) {
    vec3 e = uShIrradiance[0]
           + uShIrradiance[1] * n.y + uShIrradiance[2] * n.z + uShIrradiance[3] * n.x
           + uShIrradiance[4] * (n.x * n.y) + uShIrradiance[5] * (n.y * n.z)
           + uShIrradiance[6] * (3.0 * n.z * n.z - 1.0) + uShIrradiance[7] * (n.x * n.z)
           + uShIrradiance[8] * (n.x * n.x - n.y * n.y);
    return max(e, vec3(0.0));
}
