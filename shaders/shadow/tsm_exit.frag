// Where the light's path first leaves the tissue (technique §6.3, our addition): the
// distance along the path of every surface facing away from the light, min-blended, no
// depth test. A shaded point farther than this lies behind an air gap (a cheek behind an
// ear), whose width the entry distance alone would count as thickness.
#define DERMIS_TSM_WRITER
#include "common/tsm.glsl"
in vec3 vPosWorld;
in vec3 vNormalWorld;
in vec2 vUv;
uniform vec4 uLightPath;  // lightPathDistance's light
layout(location = 0) out vec4 outExit;
void main() {
    vec3 toLight = uLightPath.w > 0.5 ? uLightPath.xyz - vPosWorld : -uLightPath.xyz;
    if (dot(vNormalWorld, toLight) > 0.0) discard;  // facing the light: an entry, not an exit
    outExit = vec4(lightPathDistance(uLightPath, vPosWorld), 0.0, 0.0, 0.0);
}
