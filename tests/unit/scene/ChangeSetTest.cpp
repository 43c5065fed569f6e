// scene::changesBetween: what a change of scene invalidates, from the key table's tags
// (dermis/scene/ChangeSet.h). One representative key per tag, arrays of another size,
// materials matched by name; then a table with a row for every key of the key table (a
// test fails when a key is added without one), each row the tag that key must carry.
#include <gtest/gtest.h>

#include <cctype>
#include <set>

#include "dermis/scene/ChangeSet.h"
#include "unit/scene/SceneTestSupport.h"

using namespace dermis;
using dermis::scene::changesBetween;
using dermis::scene::ChangeSet;
using dermis::scene::Invalidates;
using json = nlohmann::json;

namespace {

json baseDoc() {
    return json::parse(R"({
        "camera": {"eye": [0, 0, 10], "target": [0, 0, 0]},
        "lights": [{"type": "directional", "to_light": [0, 0, 1]}],
        "objects": [{"mesh": "builtin:plane", "material": "skin"}],
        "materials": {"skin": {"profile": "gpu-gems-3"}, "spare": {"profile": "gdc-2007"}}
    })");
}

Scene parse(const json& doc) {
    return parseScene(doc, "head.json", {});
}

// The change of one key (a JSON pointer) from the base scene.
ChangeSet changeOf(const char* pointer, const json& value) {
    json doc = baseDoc();
    doc[json::json_pointer(pointer)] = value;
    return changesBetween(parse(baseDoc()), parse(doc));
}

}  // namespace

TEST(ChangeSet, SameSceneChangesNothing) {
    const ChangeSet c = changesBetween(parse(baseDoc()), parse(baseDoc()));
    EXPECT_TRUE(c.empty());
    EXPECT_TRUE(c.viewOnly());
}

TEST(ChangeSet, CameraAndOutputKeysAreViewOnly) {
    for (const auto& [key, value] :
         std::vector<std::pair<const char*, json>>{{"/camera/eye", {1, 2, 10}},
                                                   {"/camera/fov_y_deg", 45},
                                                   {"/render/exposure", 1.0},
                                                   {"/render/tonemap", "aces"},
                                                   {"/render/background", {0.1, 0.1, 0.1}},
                                                   {"/render/view", "diffuse"}}) {
        const ChangeSet c = changeOf(key, value);
        EXPECT_EQ(c.scene, Invalidates::View) << key;
        EXPECT_TRUE(c.viewOnly()) << key;
    }
}

TEST(ChangeSet, OutputSizeReallocatesTheScreenOnly) {
    const ChangeSet c = changeOf("/render/width", 24);
    EXPECT_EQ(c.scene, Invalidates::Screen);
    EXPECT_TRUE(c.viewOnly());
}

TEST(ChangeSet, AnUntaggedKeyRerunsTheUvWork) {
    for (const auto& [key, value] :
         std::vector<std::pair<const char*, json>>{{"/ambient", {0.1, 0.1, 0.1}},
                                                   {"/lights/0/to_light", {0, 0.3, 1}},
                                                   {"/render/stretch_correction", false},
                                                   {"/render/shadow_size", 64},
                                                   {"/materials/skin/mix", 0.8}}) {
        const ChangeSet c = changeOf(key, value);
        EXPECT_TRUE(c.has(Invalidates::UvWork)) << key;
        EXPECT_FALSE(c.has(Invalidates::Upload | Invalidates::Layout | Invalidates::Environment))
            << key;
        EXPECT_FALSE(c.viewOnly()) << key;
    }
    EXPECT_EQ(changeOf("/materials/skin/mix", 0.8).material("skin"), Invalidates::UvWork);
}

TEST(ChangeSet, EnvironmentKeysReloadTheEnvironment) {
    const ChangeSet c = changeOf("/environment_intensity", 2.0);
    EXPECT_EQ(c.scene, Invalidates::Environment);
    EXPECT_FALSE(c.viewOnly());
    EXPECT_EQ(changeOf("/environment_rotation_deg", 90).scene, Invalidates::Environment);
}

TEST(ChangeSet, MeshesAndMapsUploadAgain) {
    for (const auto& [key, value] :
         std::vector<std::pair<const char*, json>>{{"/render/gamma", false},
                                                   {"/objects/0/mesh", "builtin:sphere"},
                                                   {"/objects/0/flip_v", true},
                                                   {"/objects/0/material", "spare"},
                                                   {"/objects/0/transform/scale", 2.0},
                                                   {"/objects/0/transform/translate", {1, 0, 0}}}) {
        const ChangeSet c = changeOf(key, value);
        EXPECT_EQ(c.scene, Invalidates::Upload) << key;
        EXPECT_FALSE(c.viewOnly()) << key;
    }
    EXPECT_EQ(changeOf("/materials/skin/albedo", {0.5, 0.4, 0.3}).material("skin"),
              Invalidates::Upload);
    EXPECT_EQ(changeOf("/materials/skin/detail/seed", 7).material("skin"), Invalidates::Upload);
}

TEST(ChangeSet, TextureSpaceKeysChangeTheLayout) {
    for (const auto& [key, value] :
         std::vector<std::pair<const char*, json>>{{"/render/method", "pre-integrated"},
                                                   {"/render/irradiance_size", 64},
                                                   {"/render/seams", "dilate"},
                                                   {"/render/lod", false},
                                                   {"/units_mm", 2.0}}) {
        const ChangeSet c = changeOf(key, value);
        EXPECT_EQ(c.scene, Invalidates::Layout) << key;
        EXPECT_FALSE(c.viewOnly()) << key;
    }
}

TEST(ChangeSet, AProfileChangesItsMaterialsLayout) {
    const ChangeSet c = changeOf("/materials/spare/profile", "gpu-gems-3");
    EXPECT_EQ(c.scene, Invalidates::None);
    EXPECT_EQ(c.material("spare"), Invalidates::Layout | Invalidates::UvWork);
    EXPECT_EQ(c.material("skin"), Invalidates::None);
    EXPECT_TRUE(c.has(Invalidates::Layout));
}

TEST(ChangeSet, ArraysOfAnotherSizeCountForTheirOwnTag) {
    json twoLights = baseDoc();
    twoLights["lights"].push_back(twoLights["lights"][0]);
    EXPECT_EQ(changesBetween(parse(baseDoc()), parse(twoLights)).scene, Invalidates::UvWork);

    json twoObjects = baseDoc();
    twoObjects["objects"].push_back(twoObjects["objects"][0]);
    EXPECT_EQ(changesBetween(parse(baseDoc()), parse(twoObjects)).scene, Invalidates::Upload);

    // detail.tiles: another count of tiles uploads new detail maps; another scale of one
    // tile does not.
    json oneTile = baseDoc();
    oneTile["materials"]["skin"]["detail"]["tiles"] = json::parse(R"([{"scale": 4}])");
    json twoTiles = oneTile;
    twoTiles["materials"]["skin"]["detail"]["tiles"].push_back(json::parse(R"({"scale": 8})"));
    json otherScale = oneTile;
    otherScale["materials"]["skin"]["detail"]["tiles"][0]["scale"] = 6;
    EXPECT_EQ(changesBetween(parse(oneTile), parse(twoTiles)).material("skin"),
              Invalidates::Upload);
    EXPECT_EQ(changesBetween(parse(oneTile), parse(otherScale)).material("skin"),
              Invalidates::UvWork);
}

TEST(ChangeSet, MaterialsMatchByName) {
    json added = baseDoc();
    added["materials"]["new"] = json::object();
    const ChangeSet a = changesBetween(parse(baseDoc()), parse(added));
    EXPECT_EQ(a.scene, Invalidates::None);
    EXPECT_EQ(a.material("new"), Invalidates::Upload);
    EXPECT_EQ(a.materials.size(), 1u);

    json dropped = baseDoc();
    dropped["materials"].erase("spare");
    const ChangeSet d = changesBetween(parse(baseDoc()), parse(dropped));
    EXPECT_EQ(d.material("spare"), Invalidates::UvWork);
    EXPECT_FALSE(d.has(Invalidates::Upload));
    EXPECT_FALSE(d.viewOnly());
}

TEST(ChangeSet, EverythingIsWhatAFirstApplyDoes) {
    const ChangeSet c = ChangeSet::everything();
    for (Invalidates what : {Invalidates::View, Invalidates::Screen, Invalidates::UvWork,
                             Invalidates::Environment, Invalidates::Upload, Invalidates::Layout})
        EXPECT_TRUE(c.has(what));
    EXPECT_FALSE(c.viewOnly());
}

// ---- every key, one row each ---------------------------------------------------------

namespace {

// The base scene of the table: every array holds one element, every optional object is
// present, so each key below has a value to change.
json fullDoc() {
    return json::parse(R"({
        "camera": {"eye": [0, 0, 10], "target": [0, 0, 0]},
        "lights": [{"type": "directional", "to_light": [0, 0, 1], "shadow": true}],
        "objects": [{"mesh": "builtin:plane", "material": "skin",
                     "animation": {"clip": 0, "loop": true},
                     "pose": [{"joint": "root"}], "morph_weights": [0]}],
        "materials": {
            "skin": {"profile": "gpu-gems-3",
                     "specular": {"lobes": [{"weight": 1, "roughness": 0.3}], "lut": true},
                     "detail": {"tiles": [{"scale": 4, "weight": 1}]}},
            "spare": {"profile": {"gaussians": [{"variance_mm2": 1, "weights": [1, 1, 1]}]},
                      "medium": {"sigma_a_per_mm": [0.1, 0.2, 0.3],
                                 "sigma_s_per_mm": [1, 1, 1]}}},
        "render": {"msaa": 1, "transmission": true, "culling": true, "lod": true,
                   "specular_aa": true, "gamma": true}
    })");
}

struct KeyRow {
    const char* pointer;  // the key changed (JSON pointer into fullDoc)
    json value;           // its new value
    Invalidates scene;    // what the change invalidates outside materials
    Invalidates skin;     // what it invalidates in materials.skin (spare rows: in spare)
};

using I = Invalidates;
const I kProfile = I::Layout | I::UvWork;

const std::vector<KeyRow>& keyRows() {
    static const std::vector<KeyRow> rows = {
        {"/units_mm", 2.0, I::Layout, I::None},
        {"/camera/projection", "orthographic", I::View, I::None},
        {"/camera/eye", {1, 2, 10}, I::View, I::None},
        {"/camera/target", {0, 1, 0}, I::View, I::None},
        {"/camera/up", {1, 1, 0}, I::View, I::None},
        {"/camera/fov_y_deg", 45, I::View, I::None},
        {"/camera/ortho_height", 3, I::View, I::None},
        {"/lights/0/type", "point", I::UvWork, I::None},
        {"/lights/0/to_light", {0, 0.3, 1}, I::UvWork, I::None},
        {"/lights/0/position", {1, 2, 3}, I::UvWork, I::None},
        {"/lights/0/direction", {0, -1, 0}, I::UvWork, I::None},
        {"/lights/0/inner_cone_deg", 10, I::UvWork, I::None},
        {"/lights/0/outer_cone_deg", 40, I::UvWork, I::None},
        {"/lights/0/color", {1, 0.9, 0.8}, I::UvWork, I::None},
        {"/lights/0/intensity", 2, I::UvWork, I::None},
        {"/lights/0/shadow", false, I::UvWork, I::None},
        {"/lights/0/shadow_bias_texels", 2, I::UvWork, I::None},
        {"/lights/0/shadow_pcf_radius_texels", 2, I::UvWork, I::None},
        {"/ambient", {0.1, 0.1, 0.1}, I::UvWork, I::None},
        {"/environment", "sky.hdr", I::Environment, I::None},
        {"/environment_intensity", 2, I::Environment, I::None},
        {"/environment_rotation_deg", 90, I::Environment, I::None},
        {"/objects/0/mesh", "builtin:sphere", I::Upload, I::None},
        {"/objects/0/transform/translate", {1, 0, 0}, I::Upload, I::None},
        {"/objects/0/transform/rotate_deg", {0, 90, 0}, I::Upload, I::None},
        {"/objects/0/transform/scale", 2, I::Upload, I::None},
        {"/objects/0/flip_v", true, I::Upload, I::None},
        {"/objects/0/material", "spare", I::Upload, I::None},
        {"/objects/0/animation/clip", 1, I::UvWork, I::None},
        {"/objects/0/animation/time", 0.5, I::UvWork, I::None},
        {"/objects/0/animation/speed", 2, I::UvWork, I::None},
        {"/objects/0/animation/loop", false, I::UvWork, I::None},
        {"/objects/0/pose/0/joint", "spine", I::UvWork, I::None},
        {"/objects/0/pose/0/rotate_deg", {0, 10, 0}, I::UvWork, I::None},
        {"/objects/0/pose/0/translate", {0, 0.1, 0}, I::UvWork, I::None},
        {"/objects/0/morph_weights", {0.5}, I::UvWork, I::None},
        {"/materials/skin/albedo", {0.5, 0.4, 0.3}, I::None, I::Upload},
        {"/materials/skin/normal_map", "n.png", I::None, I::Upload},
        {"/materials/skin/specular_map", "s.png", I::None, I::Upload},
        {"/materials/skin/ao_map", "ao.png", I::None, I::Upload},
        {"/materials/skin/roughness_map", "r.png", I::None, I::Upload},
        {"/materials/skin/mix", 0.8, I::None, I::UvWork},
        {"/materials/skin/profile", "gdc-2007", I::None, kProfile},
        {"/materials/spare/profile/gaussians/0/variance_mm2", 2, I::None, kProfile},
        {"/materials/spare/profile/gaussians/0/weights", {1, 0.5, 0.25}, I::None, kProfile},
        {"/materials/skin/transmission", 0.5, I::None, I::UvWork},
        {"/materials/skin/specular/model", "blinn-phong", I::None, I::UvWork},
        {"/materials/skin/specular/rho_s", 0.3, I::None, I::UvWork},
        {"/materials/skin/specular/f0", 0.05, I::None, I::UvWork},
        {"/materials/skin/specular/ior", 1.5, I::None, I::UvWork},
        {"/materials/skin/specular/lobes/0/weight", 0.7, I::None, I::UvWork},
        {"/materials/skin/specular/lobes/0/roughness", 0.5, I::None, I::UvWork},
        {"/materials/skin/specular/lut", false, I::None, I::UvWork},
        {"/materials/skin/rim/intensity", 0.5, I::None, I::UvWork},
        {"/materials/skin/rim/color", {1, 0, 0}, I::None, I::UvWork},
        {"/materials/skin/rim/power", 3, I::None, I::UvWork},
        {"/materials/skin/detail/tiles/0/scale", 8, I::None, I::UvWork},
        {"/materials/skin/detail/tiles/0/weight", 0.5, I::None, I::UvWork},
        {"/materials/skin/detail/strength", 2, I::None, I::UvWork},  // a uniform
        {"/materials/skin/detail/seed", 7, I::None, I::Upload},
        {"/materials/skin/detail/tile_size", 128, I::None, I::Upload},
        {"/materials/skin/detail/combine", "normals", I::None, I::UvWork},  // a uniform
        // The medium is the reference's alone: nothing the renderer holds changes.
        {"/materials/skin/medium", "skin1", I::None, I::None},
        {"/materials/spare/medium/sigma_a_per_mm", {0.2, 0.2, 0.2}, I::None, I::None},
        {"/materials/spare/medium/sigma_s_per_mm", {2, 2, 2}, I::None, I::None},
        {"/materials/spare/medium/g", 0.8, I::None, I::None},
        {"/materials/spare/medium/ior", 1.3, I::None, I::None},
        {"/render/method", "pre-integrated", I::Layout, I::None},
        {"/render/width", 24, I::Screen, I::None},
        {"/render/height", 24, I::Screen, I::None},
        {"/render/irradiance_size", 64, I::Layout, I::None},
        {"/render/shadow_size", 64, I::UvWork, I::None},
        {"/render/stretch_correction", false, I::UvWork, I::None},
        {"/render/blurred_stretch", false, I::UvWork, I::None},
        {"/render/energy_conservation", false, I::UvWork, I::None},
        {"/render/gamma", false, I::Upload, I::None},
        {"/render/transmission", false, I::UvWork, I::None},
        {"/render/seams", "dilate", I::Layout, I::None},
        {"/render/culling", false, I::UvWork, I::None},
        {"/render/lod", false, I::Layout, I::None},
        {"/render/lod_texels_per_pixel", 2, I::UvWork, I::None},  // the sets stay
        {"/render/msaa", 4, I::Screen, I::None},
        {"/render/specular_aa", false, I::View, I::None},
        {"/render/exposure", 1, I::View, I::None},
        {"/render/tonemap", "aces", I::View, I::None},
        {"/render/view", "diffuse", I::View, I::None},
        {"/render/background", {0.1, 0.1, 0.1}, I::View, I::None},
    };
    return rows;
}

// "/materials/skin/specular/lobes/0/weight" as the key table writes it:
// "materials.NAME.specular.lobes[].weight".
std::string keyPattern(const std::string& pointer) {
    std::string out;
    size_t i = 1;
    int segment = 0;
    bool inMaterials = false;
    while (i <= pointer.size()) {
        const size_t end = std::min(pointer.find('/', i), pointer.size());
        const std::string part = pointer.substr(i, end - i);
        if (!part.empty() && std::isdigit(static_cast<unsigned char>(part[0])))
            out += "[]";
        else
            out += (out.empty() ? "" : ".") + (inMaterials && segment == 1 ? "NAME" : part);
        inMaterials = inMaterials || (segment == 0 && part == "materials");
        ++segment;
        i = end + 1;
    }
    return out;
}

}  // namespace

TEST(ChangeSet, EveryKeyInvalidatesWhatItsRowSays) {
    // Unresolved: the file keys name files that need not exist (the tags do not read them).
    const Scene base = parseSceneUnresolved(fullDoc(), "head.json");
    for (const KeyRow& row : keyRows()) {
        json doc = fullDoc();
        doc[json::json_pointer(row.pointer)] = row.value;
        const ChangeSet c = changesBetween(base, parseSceneUnresolved(doc, "head.json"));
        const bool spare = std::string(row.pointer).starts_with("/materials/spare/");
        EXPECT_EQ(int(c.scene), int(row.scene)) << row.pointer;
        EXPECT_EQ(int(c.material(spare ? "spare" : "skin")), int(row.skin)) << row.pointer;
        EXPECT_EQ(c.materials.size(), row.skin == I::None ? 0u : 1u) << row.pointer;
        EXPECT_EQ(c.viewOnly(),
                  (row.scene | row.skin | I::View | I::Screen) == (I::View | I::Screen))
            << row.pointer;
    }
}

TEST(ChangeSet, TheTableHasARowForEveryKey) {
    // A key added to the key table must be added here, with the tag it should carry:
    // otherwise its default (UvWork) is never looked at.
    std::set<std::string> rows;
    for (const KeyRow& row : keyRows()) rows.insert(keyPattern(row.pointer));
    size_t leaves = 0;
    for (const SceneKeyDoc& key : sceneKeys()) {
        // Keys that only hold other keys: their children have rows.
        if (key.type == "object" || key.type == "array of objects") continue;
        EXPECT_TRUE(rows.count(key.path)) << key.path << " has no row in keyRows()";
        ++leaves;
    }
    EXPECT_EQ(leaves, rows.size()) << "a row names a key the table does not have";
    EXPECT_EQ(keyPattern("/materials/skin/specular/lobes/0/weight"),
              "materials.NAME.specular.lobes[].weight");
}
