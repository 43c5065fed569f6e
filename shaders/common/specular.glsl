// Surface reflection (technique §5): Kelemen/Szirmay-Kalos with a Beckmann distribution
// written without 1/π and Schlick Fresnel on the half vector; white, never blurred.
#define SPEC_KSK 0
#define SPEC_BLINN_PHONG 1
#define SPEC_PHONG 2
#define SPEC_NONE 3
#include "common/limits.h"
#define MAX_LOBES DERMIS_MAX_SPECULAR_LOBES
uniform int uSpecModel;
uniform int uLobeCount;
uniform vec2 uLobes[MAX_LOBES];   // (weight, roughness m); Blinn-Phong/Phong: (weight, exponent)
uniform float uRhoS;              // ρs, multiplied by the specular map
uniform float uF0;                // Fresnel reflectance at normal incidence
uniform int uBeckmannFromLut;     // 1: P_H from the 512² texture (technique §5.2)
layout(binding = DERMIS_UNIT_BECKMANN_LUT) uniform sampler2D uBeckmannLut;

// P_H(c, m) = exp(−tan²α/m²) / (m² c⁴), c = N·H (technique §5.1).
float beckmannPH(float cosNH, float m) {
    if (cosNH <= 0.0) return 0.0;
    if (uBeckmannFromLut != 0) {
        // The table stores 0.5·P_H^0.1 (x = N·H, y = m); decode (2t)^10.
        float t = texture(uBeckmannLut, vec2(cosNH, m)).r;
        return pow(2.0 * t, 10.0);
    }
    float c2 = cosNH * cosNH;
    float tan2 = (1.0 - c2) / c2;
    return exp(-tan2 / (m * m)) / (m * m * c2 * c2);
}

float fresnelSchlick(float cosVH, float f0) {
    float e = pow(1.0 - clamp(cosVH, 0.0, 1.0), 5.0);
    return e + f0 * (1.0 - e);
}

// A Blinn-Phong/Phong exponent widened like a Beckmann m² by filterM2 (n = 2/m² − 2).
float filteredExponent(float n, float filterM2) {
    if (filterM2 <= 0.0) return n;
    float m2 = min(2.0 / (n + 2.0) + filterM2, 1.0);
    return max(2.0 / m2 - 2.0, 0.0);
}

// BRDF factor f such that radiance = E · ρs · max(N·L,0) · f (the caller multiplies).
// roughnessScale multiplies every lobe's m (the roughness map); filterM2 is added to every
// lobe's m² (geometric specular anti-aliasing, composite.frag; 0: none). Blinn-Phong and
// Phong exponents go through their matched m² = 2/(n + 2) (physics/Brdf.h) and back.
// 0 unless both L and V are above the surface N describes: an interpolated or bumped
// normal turns away from the eye at silhouettes, and there a light behind the object
// (L ≈ −V) would drive h·h → 0 and KSK's P_H·F/h·h to single white pixels.
float specularBrdf(vec3 N, vec3 V, vec3 L, float roughnessScale, float filterM2) {
    if (dot(N, L) <= 0.0 || dot(N, V) <= 0.0 || uSpecModel == SPEC_NONE) return 0.0;
    vec3 h = L + V;
    float hh = dot(h, h);
    if (hh < 1e-8) return 0.0;
    vec3 H = h * inversesqrt(hh);
    float sum = 0.0;
    if (uSpecModel == SPEC_KSK) {
        float F = fresnelSchlick(dot(V, H), uF0);
        float cosNH = dot(N, H);
        for (int j = 0; j < uLobeCount; ++j) {
            float m = min(uLobes[j].y * roughnessScale, 1.0);
            m = sqrt(min(m * m + filterM2, 1.0));
            sum += uLobes[j].x * max(beckmannPH(cosNH, m) * F / hh, 0.0);
        }
    } else if (uSpecModel == SPEC_BLINN_PHONG) {
        // F0·(n+2)/8·(N·H)^n: KSK with the matched Blinn-Phong NDF in place of P_H, h·h = 4
        // and a constant reflectance F0 instead of Fresnel's rise (physics/Brdf.h: the
        // bare lobe peaks at KSK/F0). Equal at normal incidence, no grazing sheen: the
        // talk's comparison.
        for (int j = 0; j < uLobeCount; ++j) {
            float n = filteredExponent(uLobes[j].y, filterM2);
            sum += uLobes[j].x * uF0 * (n + 2.0) / 8.0 * pow(max(dot(N, H), 0.0), n);
        }
    } else {
        vec3 R = reflect(-L, N);
        for (int j = 0; j < uLobeCount; ++j) {
            float n = filteredExponent(uLobes[j].y, filterM2);
            sum += uLobes[j].x * uF0 * (n + 2.0) / 2.0 * pow(max(dot(R, V), 0.0), n);  // F0·π·(n+2)/(2π)
        }
    }
    return sum;
}
