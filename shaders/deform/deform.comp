// The deformation pre-pass (core/scene/Rig.h, glTF 2.0 §3.7.2.2 and §3.7.3): per vertex,
// morph deltas Σ m_t Δ_t added to the rest position, normal and tangent, then linear blend
// skinning with the joint matrices J = global × inverse bind:
//     M = Σ_i w_i J_{j_i},  p' = M p,  n' = normalize(inverse(transpose(mat3 M)) n),
//     t' = mat3(M) t made perpendicular to n' (w kept).
// The result is written in dermis::Vertex's layout (12 floats) into the buffer every pass's
// vertex array reads, so shadow, translucency, stretch, irradiance and composite all draw
// the same deformed mesh. deformCpu (Rig.cpp) is the reference it is tested against.
#include "common/limits.h"
layout(local_size_x = DERMIS_DEFORM_GROUP) in;

struct Skin {
    uvec4 joints;
    vec4 weights;
};
layout(std430, binding = 0) readonly buffer RestVertices { float restVertex[]; };
layout(std430, binding = 1) writeonly buffer DeformedVertices { float outVertex[]; };
layout(std430, binding = 2) readonly buffer SkinData { Skin skin[]; };
// Per target t and vertex v: deltas[(t * N + v) * 3 + {0, 1, 2}] = position, normal, tangent.
layout(std430, binding = 3) readonly buffer MorphDeltas { vec4 delta[]; };
layout(std430, binding = 4) readonly buffer JointMatrices { mat4 joint[]; };
layout(std430, binding = 5) readonly buffer MorphWeights { float morphWeight[]; };

uniform int uVertexCount;
uniform int uMorphCount;

void main() {
    const int v = int(gl_GlobalInvocationID.x);
    if (v >= uVertexCount) return;
    const int b = v * 12;
    vec3 p = vec3(restVertex[b + 0], restVertex[b + 1], restVertex[b + 2]);
    vec3 n = vec3(restVertex[b + 3], restVertex[b + 4], restVertex[b + 5]);
    vec2 uv = vec2(restVertex[b + 6], restVertex[b + 7]);
    vec3 t = vec3(restVertex[b + 8], restVertex[b + 9], restVertex[b + 10]);
    const float handedness = restVertex[b + 11];
    for (int m = 0; m < uMorphCount; ++m) {
        const float w = morphWeight[m];
        const int d = (m * uVertexCount + v) * 3;
        p += w * delta[d + 0].xyz;
        n += w * delta[d + 1].xyz;
        t += w * delta[d + 2].xyz;
    }
    const Skin s = skin[v];
    const mat4 M = s.weights.x * joint[s.joints.x] + s.weights.y * joint[s.joints.y] +
                   s.weights.z * joint[s.joints.z] + s.weights.w * joint[s.joints.w];
    const mat3 L = mat3(M);
    p = (M * vec4(p, 1.0)).xyz;
    n = normalize(transpose(inverse(L)) * n);
    t = L * t;
    t = normalize(t - n * dot(n, t));
    outVertex[b + 0] = p.x;
    outVertex[b + 1] = p.y;
    outVertex[b + 2] = p.z;
    outVertex[b + 3] = n.x;
    outVertex[b + 4] = n.y;
    outVertex[b + 5] = n.z;
    outVertex[b + 6] = uv.x;
    outVertex[b + 7] = uv.y;
    outVertex[b + 8] = t.x;
    outVertex[b + 9] = t.y;
    outVertex[b + 10] = t.z;
    outVertex[b + 11] = handedness;
}
