// Rasterise the mesh at its texture coordinates (technique §4.1): clip = 2·uv − 1, with the
// true world-space position, normal and tangent passed on for lighting.
#include "common/mesh_inputs.glsl"
out vec3 vPosWorld;
out vec3 vNormalWorld;
out vec4 vTangentWorld;
out vec2 vUv;
void main() {
    vec4 posWorld = uModel * vec4(inPosObject, 1.0);
    mat3 normalMatrix = mat3(uNormalMatrix);
    vPosWorld = posWorld.xyz;
    vNormalWorld = normalMatrix * inNormalObject;
    vTangentWorld = vec4(mat3(uModel) * inTangentObject.xyz, inTangentObject.w);
    vUv = inUv;
    gl_Position = vec4(inUv * 2.0 - 1.0, 0.0, 1.0);
}
