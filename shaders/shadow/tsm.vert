// Shadow map and modified translucent shadow map in one draw (technique §6.1): light-space
// depth, and for the fragment shader the surface's world position, normal and uv.
#include "common/mesh_inputs.glsl"
uniform mat4 uLightViewProj;
out vec3 vPosWorld;
out vec3 vNormalWorld;
out vec2 vUv;
void main() {
    vec4 posWorld = uModel * vec4(inPosObject, 1.0);
    vPosWorld = posWorld.xyz;
    vNormalWorld = mat3(uNormalMatrix) * inNormalObject;
    vUv = inUv;
    gl_Position = uLightViewProj * posWorld;
}
