// Texture-space culling, step 1 (docs/architecture.md "Culling and LOD"): the object seen
// from the camera marks the UV tiles its visible pixels will read in the composite, and,
// where it transmits light (technique §6.4), the tile of the light-facing point uv_A the
// composite fetches the transmitted light from. The same program draws the depth-only
// pre-pass first (uMark = 0), so with early fragment tests only the nearest surface of
// each pixel marks: the occluded and the back of the head are not shaded.
layout(early_fragment_tests) in;
#include "common/material.glsl"
#include "common/specular.glsl"
#include "common/energy.glsl"
#include "common/irradiance.glsl"
#include "common/tsm.glsl"
layout(binding = DERMIS_UNIT_TSM_STRETCH) uniform sampler2D uStretchWidest;
layout(binding = 0, r8ui) uniform writeonly uimage2D uMarked;
uniform int uMark;              // 0: the depth pre-pass (no marks)
uniform int uMarkTransmission;  // 1: also mark uv_A (the composite's transmitted light)
uniform int uTilesPerSide;
uniform int uSizeTexels;  // the UV targets' side
uniform int uTileTexels;  // a tile's side in texels (the last tiles may hang over the edge)
in vec3 vPosWorld;
in vec3 vNormalWorld;
in vec4 vTangentWorld;
in vec2 vUv;

void markTile(vec2 uv) {
    // The texel's tile, as the stencil pass and computeCullTiles number them.
    ivec2 texel = clamp(ivec2(floor(uv * float(uSizeTexels))), ivec2(0), ivec2(uSizeTexels - 1));
    ivec2 tile = min(texel / uTileTexels, ivec2(uTilesPerSide - 1));
    imageStore(uMarked, tile, uvec4(1u));
}

void main() {
    if (uMark == 0) return;
    markTile(vUv);
    if (uMarkTransmission != 0) {
        int light;
        vec2 uvA;
        // As the composite's transmittedAt: the outward normal, before any back-face flip.
        if (thinnestPathLight(vPosWorld, normalize(vNormalWorld), vUv, texture(uStretchWidest, vUv).rg, light, uvA))
            markTile(uvA);
    }
}
