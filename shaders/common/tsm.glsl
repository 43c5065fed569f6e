// Modified translucent shadow maps (technique §6.1–6.3): per shadowed light, one RGBA32UI
// layer (the shadow map's layer index) holding, for the surface nearest the light at that
// texel, the light-facing point A:
//   x = A's distance along the light's path (float bits, scene units)
//   y = A's uv (packUnorm2x16)          z = A's normal (octahedral, packSnorm2x16)
//   w = A's object index + 1 (0: no surface)
// Written by shadow/tsm.frag in the shadow pass's draw; read by the irradiance pass
// (thickness) and the composite (uv_A). Needs common/lights.glsl and common/shadow.glsl.
#include "common/limits.h"

// Distance along the light's path: for a point or spot light (w = 1) the distance to its
// position, for a directional light (w = 0) the distance along the direction it travels
// (xyz), from a plane through the origin: only differences of the two mean anything.
float lightPathDistance(vec4 light, vec3 p) {
    return light.w > 0.5 ? length(p - light.xyz) : dot(p, light.xyz);
}

vec2 octEncode(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 e = n.xy;
    if (n.z < 0.0) e = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return e;
}

vec3 octDecode(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return normalize(n);
}

uvec4 packTsm(float distance, vec2 uv, vec3 normal, uint objectId) {
    return uvec4(floatBitsToUint(distance), packUnorm2x16(clamp(uv, 0.0, 1.0)),
                 packSnorm2x16(octEncode(normal)), objectId);
}

#ifndef DERMIS_TSM_WRITER
layout(binding = DERMIS_UNIT_TSM) uniform usampler2DArray uTsm;
layout(binding = DERMIS_UNIT_TSM_EXITS) uniform sampler2DArray uTsmExits;  // nearest exit distance
uniform int uTransmissionOn;    // 0: no TSM this frame (render.transmission off, or no shadowed light)
uniform int uTsmObjectId;       // this object's index + 1, as the TSM stores it
uniform float uUnitsMm;         // millimetres per scene unit
uniform float uUvSizeTexels;    // side of the UV-space targets
uniform float uShadowTexelWorld[MAX_LIGHTS];  // one shadow texel, scene units (at the target for spots)

// The light-facing point A that light i's TSM holds for the surface point posWorld.
struct TsmPoint {
    float distance;  // along the light's path, scene units
    vec2 uv;
    vec3 normal;
};

vec4 lightPath(int i) {
    return uLightType[i] == LIGHT_DIRECTIONAL ? vec4(-uLightVector[i], 0.0)
                                               : vec4(uLightVector[i], 1.0);
}

// Where posWorld falls in light i's TSM, in texels (false outside it or without a TSM).
bool tsmPosition(int i, vec3 posWorld, out vec2 texelPos) {
    texelPos = vec2(0.0);
    if (uTransmissionOn == 0 || uShadowLayer[i] < 0) return false;
    vec4 s = uShadowMatrix[i] * vec4(posWorld, 1.0);
    s.xyz /= s.w;
    if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThanEqual(s.xy, vec2(1.0)))) return false;
    texelPos = s.xy * vec2(textureSize(uTsm, 0).xy);
    return true;
}

// The light-facing point that texel `texel` of light i's TSM holds; false when it holds no
// surface or another object's (light entering one object does not leave through another).
bool lightFacingPoint(int i, ivec2 texel, out TsmPoint a) {
    a = TsmPoint(0.0, vec2(0.0), vec3(0.0));
    int layer = uShadowLayer[i];
    ivec2 size = textureSize(uTsm, 0).xy;
    texel = clamp(texel, ivec2(0), size - 1);
    uvec4 t = texelFetch(uTsm, ivec3(texel, layer), 0);
    if (t.w != uint(uTsmObjectId)) return false;
    a.distance = uintBitsToFloat(t.x);
    a.uv = unpackUnorm2x16(t.y);
    a.normal = octDecode(unpackSnorm2x16(t.z));
    return true;
}

// Where light i's path first leaves any surface near TSM texel `texel`: the nearest exit of
// the 3 × 3 texels around it. An exit surface seen edge-on by the light
// (an ear's rim) covers few texels, and one missed would let a texel behind the gap count
// the gap as tissue (a bright speck). Conservative: a point near such a rim transmits
// nothing rather than too much.
float nearestExit(int i, ivec2 texel) {
    ivec2 size = textureSize(uTsmExits, 0).xy;
    float exit = 3.0e38;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 p = clamp(texel + ivec2(dx, dy), ivec2(0), size - 1);
            exit = min(exit, texelFetch(uTsmExits, ivec3(p, uShadowLayer[i]), 0).r);
        }
    return exit;
}

// Millimetres between two uv points of this object's charts, from the stretch at one of
// them (texels per mm along u and v at uUvSizeTexels): technique §6.4's D_uv→mm.
float uvDistanceMm(vec2 deltaUv, vec2 texelsPerMm) {
    return length(deltaUv * uUvSizeTexels / max(texelsPerMm, vec2(1e-6)));
}

// Thickness t [mm] through the object from the shaded point C (posWorld, normal N, uvC) to
// light i's light-facing point (technique §6.3), or -1 when light i transmits nothing here:
//   - N·L ≥ 0: C faces the light (the chapter's "t = 50 units": no transmission, and no
//     double counting with the front lighting);
//   - no TSM surface, or another object's (lightFacingPoint);
//   - A is C itself: the TSM's nearest surface lies within two shadow texels of C (spread
//     along the surface at grazing light) plus two UV texels. That happens only at the
//     terminator, where the interpolated normal turns from the light before the facets do;
//     without this test those texels read t ≈ 0 and speckle the thickness (acne);
//   - C is less than the tolerance behind A, or in front of it (a lookup that missed C's
//     facet at a silhouette of the light's view);
//   - the light's path leaves the tissue before C (an exit nearer than C by more than the
//     same tolerance, nearestExit): C is behind an air gap, e.g. the cheek behind a backlit ear, and
//     dist_C − dist_A would count the gap as tissue.
// Otherwise t = dist_C − dist_A, corrected by |N·L| where A's normal opposes C's:
// t_final = mix(t, saturate(−N·L)·t, saturate(−N_A·N)).
// `exitDistance`: nearestExit() for the air-gap test, or a huge value to skip it.
float tsmThicknessMm(int i, vec3 posWorld, vec3 N, vec2 uvC, vec2 texelsPerMmAtC, ivec2 texel,
                     float exitDistance, out vec2 uvA) {
    uvA = uvC;
    vec3 L, E;
    lightIncidence(i, posWorld, L, E);
    float NdotL = dot(N, L);
    if (NdotL >= 0.0) return -1.0;
    TsmPoint a;
    if (!lightFacingPoint(i, texel, a)) return -1.0;
    uvA = a.uv;
    float toleranceWorld = 2.0 * uShadowTexelWorld[i] / max(-NdotL, 0.1);
    float selfMm = toleranceWorld * uUnitsMm + 2.0 / max(min(texelsPerMmAtC.x, texelsPerMmAtC.y), 1e-6);
    if (uvDistanceMm(a.uv - uvC, texelsPerMmAtC) < selfMm) return -1.0;
    float distC = lightPathDistance(lightPath(i), posWorld);
    // Thinner than the tolerance is indistinguishable from C reading its own surface (or,
    // negative, a surface behind it: a lookup that missed C's facet at a silhouette).
    if (distC - a.distance <= toleranceWorld) return -1.0;
    if (distC - exitDistance > toleranceWorld) return -1.0;
    float t = (distC - a.distance) * uUnitsMm;
    float corrected = clamp(-NdotL, 0.0, 1.0) * t;
    return mix(t, corrected, clamp(-dot(a.normal, N), 0.0, 1.0));
}

// The thickness the irradiance pass stores, as its encoding exp(−k·t) (0: no light
// transmits): the four TSM texels around C each give a thickness by the rules above, and
// their encodings are weighted bilinearly, as percentage-closer filtering weights shadow
// tests. A single nearest texel would jump between surfaces wherever the light sees a fold
// or a rim at a few texels' size (the ear) and fill the estimate with specks. Light i's
// encoding is the largest over the lights (the minimum thickness, technique §6.5).
float thinnestPathTransmittance(vec3 posWorld, vec3 N, vec2 uvC, vec2 texelsPerMmAtC) {
    float best = 0.0;
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L, E;
        lightIncidence(i, posWorld, L, E);
        vec2 texelPos;
        if (dot(N, L) >= 0.0 || !tsmPosition(i, posWorld, texelPos)) continue;  // lit side: none
        vec2 p = texelPos - 0.5;
        ivec2 base = ivec2(floor(p));
        vec2 f = p - floor(p);
        float sum = 0.0;
        for (int tap = 0; tap < 4; ++tap) {
            ivec2 o = ivec2(tap & 1, tap >> 1);
            float w = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
            vec2 uvA;
            float t = tsmThicknessMm(i, posWorld, N, uvC, texelsPerMmAtC, base + o,
                                     nearestExit(i, base + o), uvA);
            if (t >= 0.0) sum += w * exp(-DERMIS_THICKNESS_PER_MM * t);
        }
        best = max(best, sum);
    }
    return best;
}

// The light whose TSM gives the thinnest path to C, and its uv_A (the nearest TSM texel),
// for the composite to fetch the levels at; false when no light transmits here. No air-gap
// test: the stored, blurred thickness already fades those points, and a per-pixel test
// here would punch unblurred holes into the transmitted light.
bool thinnestPathLight(vec3 posWorld, vec3 N, vec2 uvC, vec2 texelsPerMmAtC, out int light, out vec2 uvA) {
    float best = -1.0;
    light = -1;
    uvA = uvC;
    for (int i = 0; i < uLightCount; ++i) {
        vec2 texelPos;
        if (!tsmPosition(i, posWorld, texelPos)) continue;
        vec2 uv;
        float t = tsmThicknessMm(i, posWorld, N, uvC, texelsPerMmAtC, ivec2(texelPos), 3.0e38, uv);
        if (t >= 0.0 && (best < 0.0 || t < best)) {
            best = t;
            light = i;
            uvA = uv;
        }
    }
    return light >= 0;
}
#endif
