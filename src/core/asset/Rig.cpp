#include "dermis/asset/Rig.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/asset/Mesh.h"
#include "dermis/base/Error.h"

namespace dermis {

RigPose restPose(const Rig& rig) {
    RigPose p;
    for (const RigNode& n : rig.nodes) {
        p.translation.push_back(n.translation);
        p.rotation.push_back(n.rotation);
        p.scale.push_back(n.scale);
        p.weights.push_back(n.weights);
    }
    return p;
}

glm::quat slerpShortest(glm::quat a, glm::quat b, float t) {
    float d = glm::dot(a, b);
    if (d < 0.0f) {  // q and −q are the same rotation: take the shorter arc
        b = -b;
        d = -d;
    }
    if (d > 0.9995f) return glm::normalize(a * (1.0f - t) + b * t);
    const float angle = std::acos(std::min(d, 1.0f));
    const float s = std::sin(angle);
    return glm::normalize(a * (std::sin((1.0f - t) * angle) / s) + b * (std::sin(t * angle) / s));
}

std::vector<float> sampleAnimation(const AnimSampler& s, AnimPath path, int components, float t) {
    const size_t keys = s.input.size();
    const size_t n = size_t(components);
    const bool cubic = s.interpolation == Interpolation::CubicSpline;
    const size_t stride = cubic ? 3 * n : n;
    // The value of key k (for cubic splines the middle of its three elements).
    auto value = [&](size_t k, size_t c) { return s.output[k * stride + (cubic ? n : 0) + c]; };
    std::vector<float> out(n, 0.0f);
    if (keys == 0) return out;
    size_t k = 0;
    float u = 0.0f;
    if (t <= s.input.front()) {
        k = 0;
    } else if (t >= s.input.back()) {
        k = keys - 1;
    } else {
        k = size_t(std::upper_bound(s.input.begin(), s.input.end(), t) - s.input.begin()) - 1;
        u = (t - s.input[k]) / (s.input[k + 1] - s.input[k]);
    }
    const bool between = u > 0.0f && k + 1 < keys;
    if (!between || s.interpolation == Interpolation::Step) {
        for (size_t c = 0; c < n; ++c) out[c] = value(k, c);
    } else if (s.interpolation == Interpolation::Linear) {
        if (path == AnimPath::Rotation) {
            const glm::quat a(value(k, 3), value(k, 0), value(k, 1), value(k, 2));
            const glm::quat b(value(k + 1, 3), value(k + 1, 0), value(k + 1, 1), value(k + 1, 2));
            const glm::quat q = slerpShortest(a, b, u);
            out = {q.x, q.y, q.z, q.w};
            return out;
        }
        for (size_t c = 0; c < n; ++c) out[c] = value(k, c) * (1.0f - u) + value(k + 1, c) * u;
    } else {
        // glTF §3.11 appendix C: Hermite spline with tangents scaled by the key interval.
        const float td = s.input[k + 1] - s.input[k];
        const float u2 = u * u, u3 = u2 * u;
        const float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
                    h11 = u3 - u2;
        for (size_t c = 0; c < n; ++c) {
            const float vk = value(k, c), vk1 = value(k + 1, c);
            const float outTangent = s.output[k * stride + 2 * n + c];  // b_k
            const float inTangent = s.output[(k + 1) * stride + c];     // a_{k+1}
            out[c] = h00 * vk + h10 * td * outTangent + h01 * vk1 + h11 * td * inTangent;
        }
    }
    if (path == AnimPath::Rotation) {
        glm::quat q(out[3], out[0], out[1], out[2]);
        const float len = glm::length(q);
        q = len > 0.0f ? q / len : glm::quat(1, 0, 0, 0);
        out = {q.x, q.y, q.z, q.w};
    }
    return out;
}

void applyAnimation(const Rig& rig, int a, float t, RigPose& pose) {
    if (a < 0 || size_t(a) >= rig.animations.size()) return;
    const Animation& anim = rig.animations[size_t(a)];
    for (const AnimChannel& ch : anim.channels) {
        const AnimSampler& s = anim.samplers[size_t(ch.sampler)];
        const size_t node = size_t(ch.node);
        switch (ch.path) {
            case AnimPath::Translation: {
                const auto v = sampleAnimation(s, ch.path, 3, t);
                pose.translation[node] = {v[0], v[1], v[2]};
                break;
            }
            case AnimPath::Scale: {
                const auto v = sampleAnimation(s, ch.path, 3, t);
                pose.scale[node] = {v[0], v[1], v[2]};
                break;
            }
            case AnimPath::Rotation: {
                const auto v = sampleAnimation(s, ch.path, 4, t);
                pose.rotation[node] = glm::quat(v[3], v[0], v[1], v[2]);
                break;
            }
            case AnimPath::Weights:
                pose.weights[node] = sampleAnimation(s, ch.path, int(pose.weights[node].size()), t);
                break;
        }
    }
}

RigFrame evaluateRig(const Rig& rig, const RigPose& pose) {
    std::vector<glm::mat4> global(rig.nodes.size(), glm::mat4(1.0f));
    for (int i : rig.order) {
        const RigNode& n = rig.nodes[size_t(i)];
        glm::mat4 local = n.matrix;
        if (!n.hasMatrix) {
            local = glm::translate(glm::mat4(1.0f), pose.translation[size_t(i)]) *
                    glm::mat4_cast(pose.rotation[size_t(i)]) *
                    glm::scale(glm::mat4(1.0f), pose.scale[size_t(i)]);
        }
        global[size_t(i)] = n.parent >= 0 ? global[size_t(n.parent)] * local : local;
    }
    RigFrame f;
    f.jointMatrices.reserve(rig.palette.size());
    for (const JointRef& j : rig.palette)
        f.jointMatrices.push_back(j.node >= 0 ? global[size_t(j.node)] * j.inverseBind
                                              : j.inverseBind);  // −1: never moves
    f.morphWeights.reserve(rig.morphs.size());
    for (const MorphTarget& m : rig.morphs) {
        const auto& w = pose.weights[size_t(m.node)];
        f.morphWeights.push_back(size_t(m.index) < w.size() ? w[size_t(m.index)] : 0.0f);
    }
    return f;
}

Mesh deformCpu(const Mesh& rest, const Rig& rig, const RigFrame& frame) {
    Mesh out = rest;
    for (size_t i = 0; i < out.vertices.size(); ++i) {
        Vertex& v = out.vertices[i];
        glm::vec3 p = v.posObject, n = v.normalObject, t = glm::vec3(v.tangentObject);
        for (size_t m = 0; m < rig.morphs.size(); ++m) {
            const float w = frame.morphWeights[m];
            const MorphTarget& target = rig.morphs[m];
            if (!target.position.empty()) p += w * target.position[i];
            if (!target.normal.empty()) n += w * target.normal[i];
            if (!target.tangent.empty()) t += w * target.tangent[i];
        }
        glm::mat4 skin(0.0f);
        for (int k = 0; k < 4; ++k)
            skin += rig.weights[i][k] * frame.jointMatrices[rig.joints[i][k]];
        const glm::mat3 linear(skin);
        p = glm::vec3(skin * glm::vec4(p, 1.0f));
        n = glm::normalize(glm::inverseTranspose(linear) * n);
        t = linear * t;
        t = glm::normalize(t - n * glm::dot(n, t));
        v.posObject = p;
        v.normalObject = n;
        v.tangentObject = glm::vec4(t, v.tangentObject.w);
    }
    out.rig = nullptr;
    if (!out.vertices.empty()) {
        out.boundsMin = out.boundsMax = out.vertices.front().posObject;
        for (const Vertex& v : out.vertices) {
            out.boundsMin = glm::min(out.boundsMin, v.posObject);
            out.boundsMax = glm::max(out.boundsMax, v.posObject);
        }
    }
    return out;
}

int findNode(const Rig& rig, const std::string& name) {
    for (size_t i = 0; i < rig.nodes.size(); ++i)
        if (rig.nodes[i].name == name) return int(i);
    return -1;
}

float clipTime(float duration, double t, bool loop) {
    if (!(duration > 0.0f)) return 0.0f;
    if (loop) {
        double w = std::fmod(t, double(duration));
        if (w < 0.0) w += duration;
        return float(w);
    }
    return float(std::clamp(t, 0.0, double(duration)));
}

}  // namespace dermis
