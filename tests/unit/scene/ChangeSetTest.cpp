// scene::changesBetween: what a change of scene invalidates, from the key table's tags
// (dermis/scene/ChangeSet.h). One representative key per tag, arrays of another size,
// materials matched by name.
#include <gtest/gtest.h>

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
         std::vector<std::pair<const char*, json>>{{"/render/irradiance_size", 64},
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
