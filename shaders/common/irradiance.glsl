// Subsurface irradiance at a surface point (technique §4.2): Σ_L C_L·s_L·max(N·L,0)·ρdt(N·L)
// plus (ambient + environment) × AO. Shared by the UV-space irradiance pass and the composite's
// "profile: none" path, so both compute exactly the same light.
#include "common/lights.glsl"
#include "common/shadow.glsl"
#include "common/sh_irradiance.glsl"
uniform vec3 uAmbient;        // constant irradiance, linear RGB

vec3 surfaceIrradiance(vec3 posWorld, vec3 N, vec3 geomNormalWorld, vec2 uv, float rhoS, float roughnessScale) {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L, E;
        lightIncidence(i, posWorld, L, E);
        float NdotL = dot(N, L);
        if (NdotL <= 0.0) continue;
        float s = shadowFactor(i, posWorld, geomNormalWorld, L);
        sum += E * s * NdotL * rhoDt(NdotL, rhoS, roughnessScale);
    }
    // Ambient and environment light have no single direction: AO, not ρdt (technique §4.2, §7).
    float ao = texture(uAoMap, uv).r;
    return sum + (uAmbient + shIrradiance(N)) * ao;
}
