// Material maps (docs/scene-format.md §Conventions): albedo is sampled from an sRGB texture, so the hardware
// decodes it to linear (unless render.gamma is off: then the texture is plain RGBA8
// and the encoded value is used as if linear, the talk's "no gamma" comparison).
// Normal, specular and AO maps are linear data, never decoded.
#include "common/limits.h"
layout(binding = DERMIS_UNIT_ALBEDO) uniform sampler2D uAlbedoMap;
layout(binding = DERMIS_UNIT_NORMAL) uniform sampler2D uNormalMap;
layout(binding = DERMIS_UNIT_SPECULAR) uniform sampler2D uSpecularMap;
layout(binding = DERMIS_UNIT_AO) uniform sampler2D uAoMap;
layout(binding = DERMIS_UNIT_ROUGHNESS) uniform sampler2D uRoughnessMap;  // multiplies every lobe's m (white 1×1 when absent)
uniform vec3 uAlbedoFactor;   // multiplies the map (white 1×1 when the material has none)
uniform float uMix;           // pre-scatter exponent (technique §4.3)
uniform int uHasNormalMap;

// Tileable detail bumps (technique §7): heights of up to DERMIS_MAX_DETAIL_TILES procedural tiles are summed at
// uv, uv + ddx(uv) and uv + ddy(uv), and one normal is derived from the sum:
// n = normalize(h_c − h_o, s·(h_c − h_u), |ddx uv|·K), s = |ddx uv| / |ddy uv|. An average
// of per-tile normals (uDetailAverageNormals, detail.combine = "normals") exists only for
// the talk's comparison (technique §9 row 16): it flattens the bumps. In the UV-space pass the derivatives are one texel along
// u and v, so the normal is exact there; on screen they follow the pixel footprint.
layout(binding = DERMIS_UNIT_DETAIL_TILES) uniform sampler2DArray uDetailTileMaps;
uniform int uDetailCount;
uniform vec2 uDetailTiles[DERMIS_MAX_DETAIL_TILES];   // (repeats per UV unit, height weight)
uniform float uDetailStrength;  // K
uniform int uDetailAverageNormals;  // 1: average per-tile normals (comparison only)

float detailHeight(vec2 uv, vec2 dx, vec2 dy) {
    float h = 0.0;
    for (int i = 0; i < uDetailCount; ++i) {
        float scale = uDetailTiles[i].x;
        h += uDetailTiles[i].y * textureGrad(uDetailTileMaps, vec3(uv * scale, float(i)), dx * scale, dy * scale).r;
    }
    return h;
}

// The detail normal in the normal map's convention (+y up the image, toward v = 0).
vec3 detailNormal(vec2 uv) {
    vec2 dx = dFdx(uv), dy = dFdy(uv);
    float footprint = max(length(dx), 1e-8);
    float s = footprint / max(length(dy), 1e-8);
    vec3 n;
    if (uDetailAverageNormals != 0) {
        // Each tile's own normal (its weighted height alone), then the mean direction.
        vec3 sum = vec3(0.0);
        for (int i = 0; i < uDetailCount; ++i) {
            float scale = uDetailTiles[i].x, w = uDetailTiles[i].y;
            vec2 sdx = dx * scale, sdy = dy * scale;
            float tc = w * textureGrad(uDetailTileMaps, vec3(uv * scale, float(i)), sdx, sdy).r;
            float to = w * textureGrad(uDetailTileMaps, vec3((uv + dx) * scale, float(i)), sdx, sdy).r;
            float tu = w * textureGrad(uDetailTileMaps, vec3((uv + dy) * scale, float(i)), sdx, sdy).r;
            sum += normalize(vec3(tc - to, s * (tc - tu), footprint * uDetailStrength));
        }
        n = normalize(sum);
    } else {
        float hc = detailHeight(uv, dx, dy);
        float ho = detailHeight(uv + dx, dx, dy);
        float hu = detailHeight(uv + dy, dx, dy);
        n = normalize(vec3(hc - ho, s * (hc - hu), footprint * uDetailStrength));
    }
    // physics/DetailBumps' tangent y runs along +v; our bitangent runs toward −v.
    return vec3(n.x, -n.y, n.z);
}

vec3 albedoAt(vec2 uv) { return texture(uAlbedoMap, uv).rgb * uAlbedoFactor; }

// albedo^e per channel, with albedo^0 = 1 for every albedo, 0 included: GLSL leaves
// pow(0, 0) undefined (drivers return 0 or NaN), and real albedo maps hold exact zeros.
// Used for the pre-scatter (e = mix) and post-scatter (e = 1 − mix) factors (technique §4.3).
vec3 albedoPower(vec3 albedo, float e) {
    if (e <= 0.0) return vec3(1.0);
    if (e == 1.0) return albedo;
    return mix(vec3(0.0), pow(max(albedo, vec3(1e-30)), vec3(e)), greaterThan(albedo, vec3(0.0)));
}
float roughnessScaleAt(vec2 uv) { return max(texture(uRoughnessMap, uv).r, 1e-3); }

// Tangent-space normal mapping. The map's green axis points up the image (toward v = 0
// in our glTF UV convention); the loaders' bitangent cross(N, T)·w points the same way
// (io/MeshLoader.h), so the green channel maps onto it directly.
vec3 shadingNormal(vec3 normalWorld, vec4 tangentWorld, vec2 uv) {
    vec3 N = normalize(normalWorld);
    if (uHasNormalMap == 0 && uDetailCount == 0) return N;
    vec3 T = tangentWorld.xyz - N * dot(N, tangentWorld.xyz);
    if (dot(T, T) < 1e-12) return N;
    T = normalize(T);
    vec3 B = cross(N, T) * (tangentWorld.w < 0.0 ? -1.0 : 1.0);
    vec3 t = uHasNormalMap != 0 ? texture(uNormalMap, uv).xyz * 2.0 - 1.0 : vec3(0.0, 0.0, 1.0);
    if (uDetailCount > 0) {
        // UDN blend of base and detail in tangent space (physics::combineNormalsUdn).
        vec3 d = detailNormal(uv);
        t = vec3(t.xy + d.xy, t.z);
    }
    return normalize(T * t.x + B * t.y + N * max(t.z, 1e-3));
}
