// UV-space irradiance (technique §4.2, §6.3): RGB = subsurface irradiance × albedo^mix
// (pre-scatter); A = exp(−k·t), the thickness t [mm] of the thinnest path any shadowed
// light takes through the object to this texel (k = DERMIS_THICKNESS_PER_MM; 0 where no
// light transmits), blurred with the RGB through every level.
#include "common/material.glsl"
#include "common/specular.glsl"
#include "common/energy.glsl"
#include "common/irradiance.glsl"
#include "common/tsm.glsl"
layout(binding = DERMIS_UNIT_TSM_STRETCH) uniform sampler2D uStretchAtC;  // level 0: texels per mm along U, V
in vec3 vPosWorld;
in vec3 vNormalWorld;
in vec4 vTangentWorld;
in vec2 vUv;
layout(location = 0) out vec4 outIrradiance;
void main() {
    vec3 N = shadingNormal(vNormalWorld, vTangentWorld, vUv);
    float rhoS = uRhoS * texture(uSpecularMap, vUv).r;
    vec3 E = surfaceIrradiance(vPosWorld, N, normalize(vNormalWorld), vUv, rhoS, roughnessScaleAt(vUv));
    // The interpolated normal, not the normal-mapped one: thickness is a property of the
    // shape, and bumps would print their pattern into it.
    float transmittance = uTransmissionOn != 0
        ? thinnestPathTransmittance(vPosWorld, normalize(vNormalWorld), vUv, texture(uStretchAtC, vUv).rg)
        : 0.0;
    outIrradiance = vec4(E * albedoPower(albedoAt(vUv), uMix), transmittance);
}
