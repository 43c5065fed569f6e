// Final pass (technique §4.3 "final combination", §5, §6.4): the diffusion (the weighted sum of
// the irradiance levels, renormalised to white) at this fragment's UV plus the light
// transmitted through thin parts, times albedo^(1−mix), times the exit energy term ρdt(N·V),
// plus unblurred white specular. With "profile: none" the diffuse is the dry baseline
// albedo·E evaluated per pixel. Compiled with DERMIS_PRE_INTEGRATED for render.method
// "pre-integrated" (Penner & Borshukov 2011): the diffusion comes from the profile's LUTs
// here, per pixel, with no UV-space input (preIntegratedIrradiance below).
#include "common/material.glsl"
#include "common/specular.glsl"
#include "common/energy.glsl"
#include "common/irradiance.glsl"
#include "common/tsm.glsl"
#define VIEW_FINAL 0
#define VIEW_DIFFUSE 1
#define VIEW_SPECULAR 2
#define VIEW_R 3
#define VIEW_G 4
#define VIEW_B 5
#define VIEW_TRANSMISSION 6
#define VIEW_THICKNESS 7
centroid in vec3 vPosWorld;
centroid in vec3 vNormalWorld;
centroid in vec4 vTangentWorld;
centroid in vec2 vUv;
// The diffusion Σ_levels weight ⊙ level (UV space), accumulated by the blur chain.
layout(binding = DERMIS_UNIT_DIFFUSION) uniform sampler2D uDiffusionMap;
layout(binding = DERMIS_UNIT_NEAREST_COVERED) uniform sampler2D uNearestCovered;  // uv of the nearest covered texel
uniform int uDiffusion;             // 0: profile "none" (per-pixel albedo·E)
// Transmission (technique §6.4): every irradiance level (rgb: convolved irradiance, a: the
// thickness encoding exp(−k·t)), the coverage and the widest stretch level of this object,
// and the terms that carry transmission (core/physics/Transmission.h).
layout(binding = DERMIS_UNIT_IRRADIANCE_LEVELS) uniform sampler2DArray uLevels;
layout(binding = DERMIS_UNIT_COVERAGE) uniform sampler2D uCoverage;
layout(binding = DERMIS_UNIT_TSM_STRETCH) uniform sampler2D uStretchWidest;
uniform float uTransmissionStrength;  // materials.*.transmission; 0 with no term or no TSM
uniform int uTransmitCount;
uniform int uTransmitLevel[DERMIS_MAX_PROFILE_GAUSSIANS];      // level holding term i
uniform int uThicknessLevel[DERMIS_MAX_PROFILE_GAUSSIANS];     // level whose alpha is its thickness
uniform vec3 uTransmitWeight[DERMIS_MAX_PROFILE_GAUSSIANS];    // w_i/Σw per channel
uniform float uTransmitVariance[DERMIS_MAX_PROFILE_GAUSSIANS]; // v_i, mm²
// seams = "mask": texels outside the charts hold 0, so a bilinear fetch near a chart
// border is renormalised by the coverage fetched with the same footprint.
uniform int uSeamRenormalize;
uniform vec3 uEyeWorld;
uniform vec4 uViewDirWorld;         // xyz toward the camera; w = 1 for orthographic cameras
uniform int uView;
uniform int uSpecularAa;            // render.specular_aa
uniform vec3 uRimColor;             // colour × intensity (0: off)
uniform float uRimPower;
layout(location = 0) out vec4 outRadiance;

#ifdef DERMIS_PRE_INTEGRATED
centroid in float vCurvature;  // |mean curvature|, 1/scene unit
// The profile's LUTs (physics/PreIntegrated.h), both with texels at both ends of each axis.
layout(binding = DERMIS_UNIT_PRE_INTEGRATED) uniform sampler2D uRingLut;    // (N·L·½+½, κ/κmax)
layout(binding = DERMIS_UNIT_PENUMBRA) uniform sampler2D uPenumbraLut;      // (s, w/(w+scale))
layout(binding = DERMIS_UNIT_NORMAL_BLURRED) uniform sampler2D uNormalMapBlurred;  // uNormalMap, isotropic
uniform float uMaxCurvaturePerMm;
uniform float uPenumbraScaleMm;
// The profile's terms as the normal map sees them: term i's mip level (the level whose
// texels span its width, 2σ_i) and its weight per channel, w_i / Σ w (CompositePass).
uniform int uTermCount;
uniform float uTermNormalLod[DERMIS_MAX_PROFILE_GAUSSIANS];
uniform vec3 uTermWeight[DERMIS_MAX_PROFILE_GAUSSIANS];
uniform vec3 uDetailGainRgb;   // share of the detail bumps each channel's scattering keeps

// A coordinate in [0, 1] onto a LUT axis of n texels whose first and last texel centres are
// its ends.
float lutCoord(float x, float n) { return (clamp(x, 0.0, 1.0) * (n - 1.0) + 0.5) / n; }

// The shading normal as each channel's light sees it (Penner 2011, "blurred normals"),
// linearised like the diffusion itself: the normal map blurred by the channel's profile,
// Σ_i w_i·(normal map at term i's mip level, never finer than the pixel's footprint), and
// the detail bumps as much as the channel's profile passes them at their period. Red, whose
// weight lies in the wide terms, sees the smoothest skin, but keeps the share its narrow
// terms carry, as texture-space diffusion does.
void channelNormals(vec3 normalWorld, vec4 tangentWorld, vec2 uv, out vec3 Nc[3]) {
    vec3 N = normalize(normalWorld);
    for (int c = 0; c < 3; ++c) Nc[c] = N;
    if (uHasNormalMap == 0 && uDetailCount == 0) return;  // uniform
    // Implicit derivatives before any per-fragment branch (GLSL leaves them undefined in a
    // quad whose fragments diverge).
    float footprint = textureQueryLod(uNormalMapBlurred, uv).y;
    vec3 d = uDetailCount > 0 ? detailNormal(uv) : vec3(0.0, 0.0, 1.0);
    vec3 T = tangentWorld.xyz - N * dot(N, tangentWorld.xyz);
    if (dot(T, T) < 1e-12) return;
    T = normalize(T);
    vec3 B = cross(N, T) * (tangentWorld.w < 0.0 ? -1.0 : 1.0);
    vec3 t[3] = vec3[3](vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0));
    if (uHasNormalMap != 0) {
        t[0] = t[1] = t[2] = vec3(0.0);
        for (int i = 0; i < uTermCount; ++i) {
            vec3 n = textureLod(uNormalMapBlurred, uv, max(uTermNormalLod[i], footprint)).xyz * 2.0 - 1.0;
            for (int c = 0; c < 3; ++c) t[c] += uTermWeight[i][c] * n;
        }
    }
    for (int c = 0; c < 3; ++c) {
        vec3 tc = uDetailCount > 0 ? vec3(t[c].xy + uDetailGainRgb[c] * d.xy, t[c].z) : t[c];
        Nc[c] = normalize(T * tc.x + B * tc.y + N * max(tc.z, 1e-3));
    }
}

// The light entering the skin around this point, spread by the profile, per channel:
// Σ_L E·D(N_c·L, κ)·P(s, w)·ρdt(N·L), plus (ambient + environment)·AO, where D is the
// ring integral on a sphere of radius 1/κ (the LUT's curvature row), P the scattered
// shadow edge (the penumbra LUT at the filter's width on the surface), N_c channel c's
// normal. Past the terminator N·L < 0 and D still carries the light the ring brings there.
vec3 preIntegratedIrradiance(vec3 posWorld, vec3 geomN, vec2 uv, float rhoS, float roughnessScale, vec3 N) {
    vec3 Nc[3];
    channelNormals(vNormalWorld, vTangentWorld, uv, Nc);
    if (dot(normalize(vNormalWorld), geomN) < 0.0)  // the back-face flip (see main)
        for (int c = 0; c < 3; ++c) Nc[c] = -Nc[c];
    vec2 ringSize = vec2(textureSize(uRingLut, 0));
    vec2 penumbraSize = vec2(textureSize(uPenumbraLut, 0));
    float curvatureRow = lutCoord(vCurvature / uUnitsMm / uMaxCurvaturePerMm, ringSize.y);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L, E;
        lightIncidence(i, posWorld, L, E);
        vec3 D;
        for (int c = 0; c < 3; ++c)
            D[c] = textureLod(uRingLut, vec2(lutCoord(dot(Nc[c], L) * 0.5 + 0.5, ringSize.x), curvatureRow), 0.0)[c];
        if (all(lessThanEqual(D, vec3(0.0)))) continue;
        vec3 shadow = vec3(1.0);
        if (uShadowLayer[i] >= 0) {
            float s = shadowFactor(i, posWorld, geomN, L);
            // The filter's ramp on the surface: (2·radius + 1) shadow texels across (the taps
            // and their bilinear compares), stretched by 1/cos where the light grazes.
            float cosL = max(abs(dot(geomN, L)), 0.1);
            float widthMm = (2.0 * uShadowPcfRadius[i] + 1.0) * uShadowTexelWorld[i] * uUnitsMm / cosL;
            shadow = textureLod(uPenumbraLut, vec2(lutCoord(s, penumbraSize.x),
                                                   lutCoord(widthMm / (widthMm + uPenumbraScaleMm), penumbraSize.y)), 0.0).rgb;
        }
        sum += E * D * shadow * rhoDt(max(dot(N, L), 0.0), rhoS, roughnessScale);
    }
    float ao = texture(uAoMap, uv).r;
    vec3 ambient;
    for (int c = 0; c < 3; ++c) ambient[c] = (uAmbient + shIrradiance(Nc[c]))[c];
    return sum + ambient * ao;
}
#endif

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

// Level `level` at uv, renormalised by the coverage fetched with the same footprint (texels
// outside the charts hold 0 with seams = "mask"; elsewhere the coverage is 1 inside).
vec4 levelAt(int level, vec2 uv) {
    vec4 v = texture(uLevels, vec3(uv, float(level)));
    if (uSeamRenormalize == 0) return v;
    float c = texture(uCoverage, uv).r;
    return c > 0.25 ? v / c : texture(uLevels, vec3(texture(uNearestCovered, uv).rg, float(level)));
}

// Thickness [mm] decoded from a level's alpha; a huge value where nothing transmits.
float thicknessMm(float transmittance) {
    return transmittance > 1e-7 ? -log(min(transmittance, 1.0)) / DERMIS_THICKNESS_PER_MM : 1e9;
}

// The light transmitted through thin parts to this fragment, before the post-scatter albedo
// (technique §6.2, §6.4): through the thinnest light path (the light whose TSM gives the
// smallest thickness here, technique §6.5), each transmitting term's level fetched at the
// light-facing point uv_A, weighted by w_i·exp(−t²/(2v_i)) with t the thickness its
// level below blurred, and faded in beyond 6σ_i of UV distance between C and A, where the
// texture-space diffusion has not already carried that light (no double counting).
vec3 transmittedAt(vec3 posWorld, vec3 geomN, vec2 uv) {
    if (uTransmissionOn == 0 || uTransmissionStrength <= 0.0 || uTransmitCount == 0) return vec3(0.0);
    vec2 texelsPerMm = texture(uStretchWidest, uv).rg;
    int light;
    vec2 uvA;
    if (!thinnestPathLight(posWorld, geomN, uv, texelsPerMm, light, uvA)) return vec3(0.0);
    float apartMm = uvDistanceMm(uvA - uv, texelsPerMm);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < uTransmitCount; ++i) {
        float v = uTransmitVariance[i];
        float t = thicknessMm(levelAt(uThicknessLevel[i], uv).a);
        float fade = exp(-t * t / (2.0 * v));
        float blend = clamp(apartMm / (6.0 * sqrt(v)), 0.0, 1.0);
        sum += uTransmitWeight[i] * (fade * blend) * levelAt(uTransmitLevel[i], uvA).rgb;
    }
    return uTransmissionStrength * sum;
}

void main() {
    vec3 N = shadingNormal(vNormalWorld, vTangentWorld, vUv);
    // Geometric specular anti-aliasing (Kaplanyan & Hill 2016; Tokuyoshi & Kaplanyan 2019):
    // the normals a pixel covers spread its highlight, so the lobe is widened by their
    // variance across the pixel (screen-space derivatives; a filter of variance 1/4 pixel²,
    // at most 0.18 added to m²). Where the normal turns fast (silhouettes, fine bumps) a
    // highlight narrower than a pixel no longer lands on one pixel centre as a white dot;
    // on flat or smooth skin the derivatives vanish and the lobes are untouched. Taken
    // here, before any branch, on the normal as interpolated (before the back-face flip).
    float filterM2 = 0.0;
    if (uSpecularAa != 0) {
        vec3 dNdx = dFdx(N), dNdy = dFdy(N);
        filterM2 = min(2.0 * 0.25 * (dot(dNdx, dNdx) + dot(dNdy, dNdy)), 0.18);
    }
    // Orthographic cameras look along one direction; perspective ones from a point.
    vec3 V = uViewDirWorld.w > 0.5 ? uViewDirWorld.xyz : normalize(uEyeWorld - vPosWorld);
    vec3 geomN = normalize(vNormalWorld);
    vec3 outwardN = geomN;  // as the irradiance pass saw it (before the back-face flip)
    if (dot(geomN, V) < 0.0) {  // back faces seen through open meshes (the ogre)
        N = -N;
        geomN = -geomN;
    }
    vec3 albedo = albedoAt(vUv);
    float rhoS = uRhoS * texture(uSpecularMap, vUv).r;
    float roughnessScale = roughnessScaleAt(vUv);

    vec3 diffuse;
    vec3 transmitted = vec3(0.0);
#ifdef DERMIS_PRE_INTEGRATED
    if (uDiffusion != 0) {
        // No spatial spread of the albedo, so pre- and post-scatter (mix) meet at one point.
        diffuse = preIntegratedIrradiance(vPosWorld, geomN, vUv, rhoS, roughnessScale, N) * albedo;
    } else
#else
    if (uDiffusion != 0) {
        // The post-scatter albedo and the exit energy term apply to the transmitted light too.
        vec3 post = albedoPower(albedo, 1.0 - uMix);
        transmitted = transmittedAt(vPosWorld, outwardN, vUv) * post;
        diffuse = diffusionAt(vUv) * post + transmitted;
    } else
#endif
    {
        diffuse = surfaceIrradiance(vPosWorld, N, geomN, vUv, rhoS, roughnessScale) * albedo;
    }
    float exitEnergy = rhoDt(max(dot(N, V), 0.0), rhoS, roughnessScale);  // technique §4.4
    diffuse *= exitEnergy;
    transmitted *= exitEnergy;

    vec3 specular = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L, E;
        lightIncidence(i, vPosWorld, L, E);
        float NdotL = dot(N, L);
        if (NdotL <= 0.0) continue;
        float s = shadowFactor(i, vPosWorld, geomN, L);
        specular += E * s * rhoS * NdotL * specularBrdf(N, V, L, roughnessScale, filterM2);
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
    else if (uView == VIEW_TRANSMISSION) c = transmitted;
    else if (uView == VIEW_THICKNESS) {
        // The unblurred thickness encoding exp(−k·t) of level 0: white is thin, black thick
        // or facing every light (t_mm = −ln(value)/DERMIS_THICKNESS_PER_MM).
#ifndef DERMIS_PRE_INTEGRATED
        c = vec3(uDiffusion != 0 ? clamp(levelAt(0, vUv).a, 0.0, 1.0) : 0.0);
#endif
    }
    outRadiance = vec4(c, 1.0);
}
