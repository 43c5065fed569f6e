// Punctual lights (docs/scene-format.md conventions). Colour is premultiplied by intensity:
// a directional light delivers irradiance uLightColor on a surface facing it, a point
// or spot light uLightColor / d² at distance d (scene units).
#include "common/limits.h"
#define MAX_LIGHTS DERMIS_MAX_LIGHTS
#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2
uniform int uLightCount;
uniform int uLightType[MAX_LIGHTS];
uniform vec3 uLightVector[MAX_LIGHTS];     // directional: unit to_light; point/spot: position (world)
uniform vec3 uLightColor[MAX_LIGHTS];      // linear RGB × intensity
uniform vec3 uLightSpotDir[MAX_LIGHTS];    // spot: unit direction the cone points to
uniform vec2 uLightSpotCos[MAX_LIGHTS];    // spot: cos(inner), cos(outer)

// Unit vector toward light i and the irradiance it delivers on a surface facing it.
void lightIncidence(int i, vec3 posWorld, out vec3 L, out vec3 E) {
    if (uLightType[i] == LIGHT_DIRECTIONAL) {
        L = uLightVector[i];
        E = uLightColor[i];
        return;
    }
    vec3 d = uLightVector[i] - posWorld;
    float dist2 = max(dot(d, d), 1e-8);
    L = d * inversesqrt(dist2);
    E = uLightColor[i] / dist2;
    if (uLightType[i] == LIGHT_SPOT) {
        float c = dot(-L, uLightSpotDir[i]);
        E *= smoothstep(uLightSpotCos[i].y, uLightSpotCos[i].x, c);
    }
}
