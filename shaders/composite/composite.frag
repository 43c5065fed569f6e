// Final pass (technique §4.3 "final combination", §5): the diffusion (the weighted sum of the
// irradiance levels, renormalised to white) at this fragment's UV, times albedo^(1−mix), times the
// exit energy term ρdt(N·V), plus unblurred white specular. With "profile: none" the
// diffuse is the dry baseline albedo·E evaluated per pixel.
#include "common/material.glsl"
#include "common/specular.glsl"
#include "common/energy.glsl"
#include "common/irradiance.glsl"
#define VIEW_FINAL 0
#define VIEW_DIFFUSE 1
#define VIEW_SPECULAR 2
#define VIEW_R 3
#define VIEW_G 4
#define VIEW_B 5
in vec3 vPosWorld;
in vec3 vNormalWorld;
in vec4 vTangentWorld;
in vec2 vUv;
// The diffusion Σ_levels weight ⊙ level (UV space), accumulated by the blur chain.
layout(binding = DERMIS_UNIT_DIFFUSION) uniform sampler2D uDiffusionMap;
layout(binding = DERMIS_UNIT_NEAREST_COVERED) uniform sampler2D uNearestCovered;  // uv of the nearest covered texel
uniform int uDiffusion;             // 0: profile "none" (per-pixel albedo·E)
// seams = "mask": texels outside the charts hold 0, so a bilinear fetch near a chart
// border is renormalised by the coverage fetched with the same footprint.
uniform int uSeamRenormalize;
uniform vec3 uEyeWorld;
uniform vec4 uViewDirWorld;         // xyz toward the camera; w = 1 for orthographic cameras
uniform int uView;
uniform vec3 uRimColor;             // colour × intensity (0: off)
uniform float uRimPower;
layout(location = 0) out vec4 outRadiance;

// The diffusion at this fragment's UV. A chart border crosses the texel grid at any
// angle, so the four texels of a bilinear fetch near it are partly outside the chart;
// with seams = "mask" those hold 0 and would darken the border into a dotted line.
// The diffusion's alpha holds the coverage, so one fetch returns Σ w_i c_i D_i and
// Σ w_i c_i with identical filter weights: their ratio is the average of the covered
// texels. Where the covered share is small (a sliver thinner than a texel, or weights
// quantised by the filter) the nearest covered texel stands in.
vec3 diffusionAt(vec2 uv) {
    vec4 D = texture(uDiffusionMap, uv);
    if (uSeamRenormalize == 0) return D.rgb;
    if (D.a > 0.25) return D.rgb / D.a;
    return texture(uDiffusionMap, texture(uNearestCovered, uv).rg).rgb;
}

void main() {
    vec3 N = shadingNormal(vNormalWorld, vTangentWorld, vUv);
    // Orthographic cameras look along one direction; perspective ones from a point.
    vec3 V = uViewDirWorld.w > 0.5 ? uViewDirWorld.xyz : normalize(uEyeWorld - vPosWorld);
    vec3 geomN = normalize(vNormalWorld);
    if (dot(geomN, V) < 0.0) {  // back faces seen through open meshes (the ogre)
        N = -N;
        geomN = -geomN;
    }
    vec3 albedo = albedoAt(vUv);
    float rhoS = uRhoS * texture(uSpecularMap, vUv).r;
    float roughnessScale = roughnessScaleAt(vUv);

    vec3 diffuse;
    if (uDiffusion != 0) {
        diffuse = diffusionAt(vUv) * albedoPower(albedo, 1.0 - uMix);
    } else {
        diffuse = surfaceIrradiance(vPosWorld, N, geomN, vUv, rhoS, roughnessScale) * albedo;
    }
    diffuse *= rhoDt(max(dot(N, V), 0.0), rhoS, roughnessScale);  // energy leaving the skin (technique §4.4)

    vec3 specular = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L, E;
        lightIncidence(i, vPosWorld, L, E);
        float NdotL = dot(N, L);
        if (NdotL <= 0.0) continue;
        float s = shadowFactor(i, vPosWorld, geomN, L);
        specular += E * s * rhoS * NdotL * specularBrdf(N, V, L, roughnessScale);
    }
    // Optional rim light (technique §7): white unless coloured, occluded like ambient light.
    vec3 rim = uRimColor * pow(1.0 - clamp(dot(N, V), 0.0, 1.0), uRimPower) * texture(uAoMap, vUv).r;
    specular += rim;

    vec3 c = diffuse + specular;
    if (uView == VIEW_DIFFUSE) c = diffuse;
    else if (uView == VIEW_SPECULAR) c = specular;
    else if (uView == VIEW_R) c = vec3(c.r);
    else if (uView == VIEW_G) c = vec3(c.g);
    else if (uView == VIEW_B) c = vec3(c.b);
    outRadiance = vec4(c, 1.0);
}
