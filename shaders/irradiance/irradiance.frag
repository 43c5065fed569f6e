// UV-space irradiance (technique §4.2): RGB = subsurface irradiance × albedo^mix (pre-scatter),
// A = 1 (reserved for the translucent-shadow-map thickness, technique §6.3).
#include "common/material.glsl"
#include "common/specular.glsl"
#include "common/energy.glsl"
#include "common/irradiance.glsl"
in vec3 vPosWorld;
in vec3 vNormalWorld;
in vec4 vTangentWorld;
in vec2 vUv;
layout(location = 0) out vec4 outIrradiance;
void main() {
    vec3 N = shadingNormal(vNormalWorld, vTangentWorld, vUv);
    float rhoS = uRhoS * texture(uSpecularMap, vUv).r;
    vec3 E = surfaceIrradiance(vPosWorld, N, normalize(vNormalWorld), vUv, rhoS, roughnessScaleAt(vUv));
    outIrradiance = vec4(E * albedoPower(albedoAt(vUv), uMix), 1.0);
}
