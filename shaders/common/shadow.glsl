// Shadow maps (one layer per shadowed light) with 3×3 PCF. uShadowLayer[i] < 0 means
// light i casts no shadow.
layout(binding = DERMIS_UNIT_SHADOW_MAPS) uniform sampler2DArrayShadow uShadowMaps;
uniform int uShadowLayer[MAX_LIGHTS];
uniform mat4 uShadowMatrix[MAX_LIGHTS];   // world → light clip, then [0,1] texture space
uniform float uShadowNormalOffset[MAX_LIGHTS]; // world units: ~1.5 shadow texels at the receiver

float shadowFactor(int i, vec3 posWorld, vec3 geomNormalWorld, vec3 L) {
    int layer = uShadowLayer[i];
    if (layer < 0) return 1.0;
    // Normal-offset bias: move the lookup point along the geometric normal by about a
    // texel's footprint, more at grazing light (where acne is worst), instead of a large
    // constant depth bias that would detach shadows from their casters.
    float NdotL = clamp(dot(geomNormalWorld, L), 0.0, 1.0);
    vec3 p = posWorld + geomNormalWorld * uShadowNormalOffset[i] * (1.0 - 0.5 * NdotL);
    vec4 s = uShadowMatrix[i] * vec4(p, 1.0);
    s.xyz /= s.w;
    if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0))) || s.z > 1.0) return 1.0;
    vec2 texel = 1.0 / vec2(textureSize(uShadowMaps, 0).xy);
    float lit = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            lit += texture(uShadowMaps, vec4(s.xy + vec2(x, y) * texel, float(layer), s.z - 1e-4));
    return lit / 9.0;
}
