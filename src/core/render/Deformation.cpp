#include "dermis/render/Deformation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/base/Error.h"

namespace dermis {

ObjectDeformation resolveDeformation(const ObjectDesc& object, const Rig* rig, size_t index) {
    ObjectDeformation d;
    const std::string key = fmt::format("objects[{}]", index);
    const bool asks =
        !object.animation.clip.empty() || !object.pose.empty() || !object.morphWeights.empty();
    if (!rig) {
        if (asks)
            throw Error(
                "{}: animation, pose and morph_weights need a glTF mesh with skins, morph "
                "targets or animations; {} has none",
                key, object.mesh);
        return d;
    }
    d.rig = rig;
    d.clip = object.animation;
    if (!d.clip.clip.empty()) {
        for (size_t a = 0; a < rig->animations.size() && d.animation < 0; ++a)
            if (rig->animations[a].name == d.clip.clip) d.animation = int(a);
        if (d.animation < 0) {
            unsigned long long i = 0;
            const char* b = d.clip.clip.data();
            const char* e = b + d.clip.clip.size();
            const auto r = std::from_chars(b, e, i);
            if (r.ec == std::errc{} && r.ptr == e && i < rig->animations.size())
                d.animation = int(i);
        }
        if (d.animation < 0) {
            std::string names;
            for (size_t a = 0; a < rig->animations.size(); ++a)
                names += fmt::format("{}{} '{}'", a ? ", " : "", a, rig->animations[a].name);
            throw Error("{}.animation.clip: '{}' is not an animation of {} (it has {})", key,
                        d.clip.clip, object.mesh, names.empty() ? std::string("none") : names);
        }
    }
    for (size_t i = 0; i < object.pose.size(); ++i) {
        const JointPoseDesc& p = object.pose[i];
        const int node = findNode(*rig, p.joint);
        if (node < 0)
            throw Error("{}.pose[{}].joint: '{}' is not a node of {}", key, i, p.joint,
                        object.mesh);
        if (rig->nodes[size_t(node)].hasMatrix)
            throw Error("{}.pose[{}].joint: node '{}' has a matrix, which cannot be posed", key, i,
                        p.joint);
        JointEdit e;
        e.node = node;
        const glm::vec3 r = glm::radians(p.rotateDeg);
        e.rotation = glm::angleAxis(r.z, glm::vec3(0, 0, 1)) *
                     glm::angleAxis(r.y, glm::vec3(0, 1, 0)) *
                     glm::angleAxis(r.x, glm::vec3(1, 0, 0));
        e.translation = p.translate;
        d.edits.push_back(e);
    }
    if (object.morphWeights.size() > rig->morphs.size())
        throw Error("{}.morph_weights: {} weights, but {} has {} morph targets", key,
                    object.morphWeights.size(), object.mesh, rig->morphs.size());
    d.morphWeights = object.morphWeights;
    return d;
}

float clipTimeAt(const ObjectDeformation& d, double sceneTime) {
    if (!d.rig || d.animation < 0) return 0.0f;
    const float duration = d.rig->animations[size_t(d.animation)].duration;
    return clipTime(duration, d.clip.time + d.clip.speed * sceneTime, d.clip.loop);
}

double sceneSecondsPerClip(const ObjectDeformation& d) {
    if (!d.animated()) return 0.0;
    return double(d.rig->animations[size_t(d.animation)].duration) / std::abs(d.clip.speed);
}

RigFrame frameAt(const ObjectDeformation& d, double sceneTime) {
    DERMIS_ASSERT(d.rig);
    const Rig& rig = *d.rig;
    RigPose pose = restPose(rig);
    if (d.animation >= 0) applyAnimation(rig, d.animation, clipTimeAt(d, sceneTime), pose);
    for (const JointEdit& e : d.edits) {
        pose.rotation[size_t(e.node)] = pose.rotation[size_t(e.node)] * e.rotation;
        pose.translation[size_t(e.node)] += e.translation;
    }
    RigFrame f = evaluateRig(rig, pose);
    for (size_t i = 0; i < d.morphWeights.size(); ++i) f.morphWeights[i] = d.morphWeights[i];
    return f;
}

void deformedBounds(const Mesh& rest, const ObjectDeformation& d, int samples, glm::vec3& lo,
                    glm::vec3& hi) {
    lo = rest.boundsMin;
    hi = rest.boundsMax;
    if (!d.rig) return;
    const int n = d.animated() ? std::max(samples, 1) : 1;
    const float duration = d.animation >= 0 ? d.rig->animations[size_t(d.animation)].duration : 0;
    for (int s = 0; s < n; ++s) {
        // Scene times that sweep the whole clip whatever its time offset and speed.
        const double t =
            n > 1 ? (double(s) / (n - 1) * duration - d.clip.time) / d.clip.speed : 0.0;
        const Mesh m = deformCpu(rest, *d.rig, frameAt(d, t));
        lo = s == 0 ? m.boundsMin : glm::min(lo, m.boundsMin);
        hi = s == 0 ? m.boundsMax : glm::max(hi, m.boundsMax);
    }
}

}  // namespace dermis
