// An object's keys (objects[].*): mesh, transform, material, animation, pose, morph weights.
#include "dermis/asset/Rig.h"
#include "keys/Schemas.h"

namespace dermis::scene_detail {

const Schema<TransformDesc>& transformSchema() {
    static const Schema<TransformDesc> s = [] {
        Schema<TransformDesc> t{
            {
                tagged(Invalidates::Upload,
                       vec3("translate", &TransformDesc::translate, VecKind::Point, "scene units",
                            "dermis", "Translation, applied after rotation and scale.")),
                tagged(Invalidates::Upload,
                       vec3("rotate_deg", &TransformDesc::rotateDeg, VecKind::Point, "degrees",
                            "dermis", "Euler angles, applied X, then Y, then Z.")),
            },
            {}};
        // A number scales uniformly. Zero and negative scales are refused: a mirrored mesh
        // flips its winding and tangent frames, which the passes do not handle.
        auto f = field<TransformDesc>("scale", "number or [x, y, z]", "—", "each > 0", "dermis",
                                      "Scale factors; a number scales uniformly.");
        f.read = [](const ParseContext& c, const json& j, const std::string& p, TransformDesc& o) {
            if (j.is_number())
                o.scale = glm::vec3(static_cast<float>(readNumber(c, j, p, above(0))));
            else if (j.is_array())
                o.scale = glm::vec3(readVec3(c, j, p, VecKind::Positive));
            else
                c.fail(p, fmt::format("expected a number or an array of 3 numbers, got {}",
                                      describeJson(j)));
        };
        f.write = [](const TransformDesc& o, const WriteOptions&) -> std::optional<json> {
            if (o.scale.x == o.scale.y && o.scale.y == o.scale.z) return jsonNumber(o.scale.x);
            return vecJson(o.scale);
        };
        f.invalidates = Invalidates::Upload;
        t.fields.push_back(std::move(f));
        return t;
    }();
    return s;
}

const Schema<AnimationDesc>& animationSchema() {
    static const Schema<AnimationDesc> s = [] {
        Schema<AnimationDesc> a{
            {
                number("time", &AnimationDesc::time, anyValue(), "s", "glTF 2.0 §3.11",
                       "Clip time at scene time 0 (dermis render --time T adds speed * T)."),
                number("speed", &AnimationDesc::speed, anyValue(), "—", "dermis",
                       "Clip seconds per scene second; 0 holds the clip at time."),
                boolean("loop", &AnimationDesc::loop, "dermis",
                        "Wrap the clip time into its duration; false clamps it to the clip."),
            },
            {}};
        auto f = field<AnimationDesc>(
            "clip", "string or integer", "—", "a glTF animation's name or index", "glTF 2.0 §3.11",
            "The mesh's animation to play; \"\" plays none (the rest pose, or objects[].pose).");
        f.read = [](const ParseContext& c, const json& j, const std::string& p, AnimationDesc& o) {
            if (j.is_number_integer() || j.is_number_unsigned()) {
                const long long v = j.get<long long>();
                if (v < 0) c.fail(p, fmt::format("expected an animation index >= 0, got {}", v));
                o.clip = std::to_string(v);
            } else if (j.is_string()) {
                o.clip = j.get<std::string>();
            } else {
                c.fail(p,
                       fmt::format("expected an animation name or index, got {}", describeJson(j)));
            }
        };
        f.write = [](const AnimationDesc& o, const WriteOptions&) -> std::optional<json> {
            return o.clip;
        };
        a.fields.insert(a.fields.begin(), std::move(f));
        return a;
    }();
    return s;
}

const Schema<JointPoseDesc>& jointPoseSchema() {
    static const Schema<JointPoseDesc> s = [] {
        Schema<JointPoseDesc> j{
            {
                vec3("rotate_deg", &JointPoseDesc::rotateDeg, VecKind::Point, "degrees", "dermis",
                     "Euler angles (X, then Y, then Z) about the joint's own axes, after its rest "
                     "or animated rotation."),
                vec3("translate", &JointPoseDesc::translate, VecKind::Point, "glTF units", "dermis",
                     "Added to the joint's rest or animated local translation."),
            },
            {}};
        auto f = field<JointPoseDesc>("joint", "string", "—", "a glTF node name", "glTF 2.0 §3.7.3",
                                      "The joint (node) this edit poses.");
        f.required = true;
        f.read = [](const ParseContext& c, const json& v, const std::string& p, JointPoseDesc& o) {
            o.joint = readString(c, v, p);
            if (o.joint.empty()) c.fail(p, "expected a joint name, got an empty string");
        };
        f.write = [](const JointPoseDesc& o, const WriteOptions&) -> std::optional<json> {
            return o.joint;
        };
        j.fields.insert(j.fields.begin(), std::move(f));
        return j;
    }();
    return s;
}

const Schema<ObjectDesc>& objectSchema() {
    static const Schema<ObjectDesc> s = [] {
        Schema<ObjectDesc> o{
            {
                tagged(Invalidates::Upload,
                       asset("mesh", &ObjectDesc::mesh, AssetRule{false, true, {}},
                             "file or builtin:NAME", "dermis",
                             "Mesh with UVs (.glb, .gltf, .obj), or a procedural mesh "
                             "such as builtin:plane.")),
                object("transform", &ObjectDesc::transform, &transformSchema, "dermis",
                       "Object to scene transform."),
                tagged(Invalidates::Upload,
                       boolean("flip_v", &ObjectDesc::flipV,
                               "src/core/asset/include/dermis/asset/Mesh.h",
                               "The mesh's UVs have v = 0 at the bottom of its images "
                               "(OpenGL convention); flip v on load.")),
            },
            {}};
        o.fields[0].required = true;
        auto m = field<ObjectDesc>("material", "string", "—", "a key of materials", "dermis",
                                   "Name of the material the object uses.");
        m.read = [](const ParseContext& c, const json& j, const std::string& p, ObjectDesc& d) {
            d.material = readString(c, j, p);
            if (d.material.empty()) c.fail(p, "expected a material name, got an empty string");
        };
        m.write = [](const ObjectDesc& d, const WriteOptions&) -> std::optional<json> {
            return d.material;
        };
        m.invalidates = Invalidates::Upload;
        o.fields.push_back(std::move(m));
        o.fields.push_back(object("animation", &ObjectDesc::animation, &animationSchema,
                                  "glTF 2.0 §3.11", "The glTF animation the mesh plays."));
        o.fields.push_back(array("pose", &ObjectDesc::pose, &jointPoseSchema, 0, size_t(kMaxJoints),
                                 "glTF 2.0 §3.7.3",
                                 "Joint edits on top of the animation or rest pose."));
        auto w = field<ObjectDesc>("morph_weights", "array of numbers", "—",
                                   fmt::format("finite, at most {}", kMaxMorphTargets),
                                   "glTF 2.0 §3.7.2.2",
                                   "Morph target weights in the mesh's target order; they "
                                   "override the file's and the animation's.");
        w.defaultText = "[] (the file's)";
        w.read = [](const ParseContext& c, const json& j, const std::string& p, ObjectDesc& d) {
            if (!j.is_array())
                c.fail(p, fmt::format("expected an array of numbers, got {}", describeJson(j)));
            if (j.size() > size_t(kMaxMorphTargets))
                c.fail(p, fmt::format("at most {} weights, got {}", kMaxMorphTargets, j.size()));
            d.morphWeights.clear();
            for (size_t i = 0; i < j.size(); ++i)
                d.morphWeights.push_back(
                    static_cast<float>(readNumber(c, j[i], indexKey(p, i), anyValue())));
        };
        w.write = [](const ObjectDesc& d, const WriteOptions&) -> std::optional<json> {
            json a = json::array();
            for (float v : d.morphWeights) a.push_back(jsonNumber(v));
            return a;
        };
        o.fields.push_back(std::move(w));
        return o;
    }();
    return s;
}

}  // namespace dermis::scene_detail
