#pragma once
// An object's deformation as the scene asks for it (objects[].animation, .pose,
// .morph_weights), resolved against its mesh's rig once per setScene (unknown clips and
// joints fail there, never mid-frame), and the RigFrame it gives at a scene time.
#include <string>
#include <vector>

#include "dermis/asset/Mesh.h"
#include "dermis/asset/Rig.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis {

struct ObjectDeformation {
    const Rig* rig = nullptr;  // null: the object is rigid
    int animation = -1;        // index into rig->animations, -1: none
    AnimationDesc clip;
    std::vector<JointEdit> edits;
    std::vector<float> morphWeights;  // objects[].morph_weights
    // Whether the mesh changes with the scene time (an animation that moves).
    bool animated() const { return rig && animation >= 0 && clip.speed != 0.0; }
    bool operator==(const ObjectDeformation&) const = default;
};

// Throws dermis::Error "objects[i].…: …" for a clip or joint the mesh does not have, pose
// keys on a mesh without a rig, or more morph weights than it has targets.
ObjectDeformation resolveDeformation(const ObjectDesc& object, const Rig* rig, size_t index);
// The clip time at scene time t (AnimationDesc).
float clipTimeAt(const ObjectDeformation& d, double sceneTime);
// Scene seconds the clip takes to play once (duration / |speed|); 0 when not animated.
double sceneSecondsPerClip(const ObjectDeformation& d);
// Joint matrices and morph weights at scene time t.
RigFrame frameAt(const ObjectDeformation& d, double sceneTime);
// Object-space bounds of the deformed mesh over its clip (`samples` times across it), or
// at scene time 0 when it is not animated: the frame's camera and shadow fits use them.
void deformedBounds(const Mesh& rest, const ObjectDeformation& d, int samples, glm::vec3& lo,
                    glm::vec3& hi);

}  // namespace dermis
