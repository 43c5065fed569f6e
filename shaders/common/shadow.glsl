// Shadow maps (one layer per shadowed light), filtered by percentage-closer filtering over a
// grid of bilinear compares (lights[].shadow_pcf_radius_texels). uShadowLayer[i] < 0 means
// light i casts no shadow.
layout(binding = DERMIS_UNIT_SHADOW_MAPS) uniform sampler2DArrayShadow uShadowMaps;
uniform int uShadowLayer[MAX_LIGHTS];
uniform mat4 uShadowMatrix[MAX_LIGHTS];       // world → light clip, then [0,1] texture space
uniform mat4 uShadowPlaneMatrix[MAX_LIGHTS];  // world planes → texture space: uShadowMatrix⁻ᵀ
uniform float uShadowNormalOffset[MAX_LIGHTS]; // world units at grazing light (shadow_bias_texels)
uniform float uShadowPcfRadius[MAX_LIGHTS];    // shadow texels (shadow_pcf_radius_texels)

const int kShadowPcfMaxSteps = 4;  // taps per side of the centre: a 9 × 9 grid at most

float shadowFactor(int i, vec3 posWorld, vec3 geomNormalWorld, vec3 L) {
    int layer = uShadowLayer[i];
    if (layer < 0) return 1.0;
    // Normal offset for curved receivers: a texel's footprint along the geometric normal,
    // scaled by sin θ, zero for a surface facing the light, whose plane alone is exact.
    float NdotL = clamp(dot(geomNormalWorld, L), 0.0, 1.0);
    float sinTheta = sqrt(max(1.0 - NdotL * NdotL, 0.0));
    vec3 p = posWorld + geomNormalWorld * (uShadowNormalOffset[i] * sinTheta);
    vec4 s = uShadowMatrix[i] * vec4(p, 1.0);
    s.xyz /= s.w;
    if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0))) || s.z > 1.0) return 1.0;
    // Receiver-plane depth: the tangent plane through p, carried into shadow texture space
    // (planes map to planes under the light's projection, the perspective one included),
    // gives the depth the receiver itself has under each filter tap, so taps spread across
    // a surface lit at a grazing angle compare against their own depth, not the centre's.
    vec4 plane = uShadowPlaneMatrix[i] * vec4(geomNormalWorld, -dot(geomNormalWorld, p));
    vec2 dzds = abs(plane.z) > 1e-12 ? -plane.xy / plane.z : vec2(0.0);
    vec2 texel = 1.0 / vec2(textureSize(uShadowMaps, 0).xy);
    // Trusted up to tan θ = 2 (63°; a shadow texel spans about as much depth as width, so
    // the slope is in texels of depth per texel). Steeper, a tap's extrapolated depth runs
    // toward the light faster than curved receivers follow their plane, and light leaks
    // past close casters (an ear over the skin behind it); the normal offset and the
    // casters' slope-scaled offset take over there.
    dzds = clamp(dzds, vec2(-2.0), vec2(2.0));
    float radius = uShadowPcfRadius[i];
    int steps = radius > 0.0 ? min(int(ceil(radius - 1e-3)), kShadowPcfMaxSteps) : 0;
    vec2 stepTex = steps > 0 ? texel * (radius / float(steps)) : vec2(0.0);
    float lit = 0.0;
    for (int y = -steps; y <= steps; ++y)
        for (int x = -steps; x <= steps; ++x) {
            vec2 d = vec2(x, y) * stepTex;
            float z = s.z + dot(dzds, d) - 1e-4;
            lit += texture(uShadowMaps, vec4(s.xy + d, float(layer), z));
        }
    float side = float(2 * steps + 1);
    return lit / (side * side);
}
