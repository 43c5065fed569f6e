// The modified translucent shadow map (technique §6.1): the depth test keeps the surface
// nearest the light, the light-facing point A; this writes its distance along the light's
// path, uv, normal and object (layout: common/tsm.glsl).
#define DERMIS_TSM_WRITER
#include "common/tsm.glsl"
in vec3 vPosWorld;
in vec3 vNormalWorld;
in vec2 vUv;
uniform vec4 uLightPath;    // lightPathDistance's light: point (w = 1) or direction of travel (w = 0)
uniform int uTsmObjectId;   // object index + 1
layout(location = 0) out uvec4 outTsm;
void main() {
    outTsm = packTsm(lightPathDistance(uLightPath, vPosWorld), vUv, normalize(vNormalWorld), uint(uTsmObjectId));
}
