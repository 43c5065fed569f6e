#include "common/mesh_inputs.glsl"
uniform mat4 uViewProj;
// centroid: with render.msaa > 1 a pixel whose centre lies outside the triangle still
// shades it (some of its samples are inside); centre-interpolated attributes would be
// extrapolated there (normals past the silhouette, UVs off the chart).
centroid out vec3 vPosWorld;
centroid out vec3 vNormalWorld;
centroid out vec4 vTangentWorld;
centroid out vec2 vUv;
#ifdef DERMIS_PRE_INTEGRATED
// |mean curvature| per vertex, 1/scene unit (GpuMesh::curvature, core/asset/Curvature.h).
layout(location = 4) in float inCurvature;
centroid out float vCurvature;
#endif
void main() {
    vec4 posWorld = uModel * vec4(inPosObject, 1.0);
    vPosWorld = posWorld.xyz;
    vNormalWorld = mat3(uNormalMatrix) * inNormalObject;
    vTangentWorld = vec4(mat3(uModel) * inTangentObject.xyz, inTangentObject.w);
    vUv = inUv;
#ifdef DERMIS_PRE_INTEGRATED
    vCurvature = inCurvature;
#endif
    gl_Position = uViewProj * posWorld;
}
