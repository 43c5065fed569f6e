// --set key.path=value (docs/scene-format.md), applied to the JSON before validation.
#include <gtest/gtest.h>

#include "unit/scene/SceneTestSupport.h"

using namespace dermis;
using dermis::test::errorOf;
using dermis::test::parseText;
using json = nlohmann::json;

TEST(SceneOverride, ValuesParseAsJsonOrFallBackToStrings) {
    json doc = json::object();
    applyOverride(doc, "a.number=2.5", "--set");
    applyOverride(doc, "a.flag=false", "--set");
    applyOverride(doc, "a.vec=[1,0,0]", "--set");
    applyOverride(doc, "a.obj={\"k\": 1}", "--set");
    applyOverride(doc, "a.word=none", "--set");
    applyOverride(doc, "a.quoted=\"12\"", "--set");
    applyOverride(doc, "a.empty=", "--set");
    applyOverride(doc, "a.eq=x=y", "--set");  // only the first '=' splits
    EXPECT_EQ(doc["a"]["number"], json(2.5));
    EXPECT_EQ(doc["a"]["flag"], json(false));
    EXPECT_EQ(doc["a"]["vec"], json::parse("[1,0,0]"));
    EXPECT_EQ(doc["a"]["obj"], json::parse(R"({"k": 1})"));
    EXPECT_EQ(doc["a"]["word"], json("none"));
    EXPECT_EQ(doc["a"]["quoted"], json("12"));
    EXPECT_EQ(doc["a"]["empty"], json(""));
    EXPECT_EQ(doc["a"]["eq"], json("x=y"));
}

TEST(SceneOverride, CreatesMissingObjectsAndArrays) {
    json doc = json::object();
    applyOverride(doc, "render.irradiance_size=512", "--set");
    EXPECT_EQ(doc["render"]["irradiance_size"], json(512));
    // The next segment is an index, so the missing container is an array.
    applyOverride(doc, "lights.0.intensity=2", "--set");
    ASSERT_TRUE(doc["lights"].is_array());
    EXPECT_EQ(doc["lights"][0]["intensity"], json(2));
    applyOverride(doc, "lights.1.type=point", "--set");  // index == size appends
    EXPECT_EQ(doc["lights"].size(), 2u);
}

TEST(SceneOverride, AddressesArrayElementsByIndex) {
    json doc = json::parse(R"({"lights": [{"intensity": 1}, {"intensity": 1}]})");
    applyOverride(doc, "lights.1.intensity=3", "--set");
    applyOverride(doc, "lights[0].color=[1,0,0]", "--set");  // the notation messages use
    applyOverride(doc, "lights[0].color[2]=0.5", "--set");
    EXPECT_EQ(doc["lights"][1]["intensity"], json(3));
    EXPECT_EQ(doc["lights"][0]["color"], json::parse("[1, 0, 0.5]"));
}

TEST(SceneOverride, BadAssignments) {
    json doc = json::parse(R"({"lights": [{}], "units_mm": 18})");
    EXPECT_EQ(errorOf([&] { applyOverride(doc, "render.width", "--set"); }),
              "--set: 'render.width': expected key.path=value");
    EXPECT_EQ(errorOf([&] { applyOverride(doc, "=3", "--set"); }),
              "--set: '=3': empty key before '='");
    EXPECT_EQ(errorOf([&] { applyOverride(doc, "render..width=3", "--set"); }),
              "--set: 'render..width=3': empty key in the path");
    EXPECT_EQ(errorOf([&] { applyOverride(doc, "render.=3", "--set"); }),
              "--set: 'render.=3': empty key in the path");
    EXPECT_EQ(errorOf([&] { applyOverride(doc, "lights.3.intensity=1", "--set"); }),
              "--set: 'lights.3.intensity=1': lights has 1 element; index 3 would leave a gap");
    EXPECT_EQ(errorOf([&] { applyOverride(doc, "lights.first.intensity=1", "--set"); }),
              "--set: 'lights.first.intensity=1': lights is an array; address its elements by "
              "index, e.g. lights.0");
    EXPECT_EQ(errorOf([&] { applyOverride(doc, "units_mm.x=1", "--set"); }),
              "--set: 'units_mm.x=1': units_mm is a number, so it has no key 'x'");
    EXPECT_EQ(errorOf([&] { applyOverride(doc, "lights[=1", "--set"); }),
              "--set: 'lights[=1': '[' without an index and ']'");
    EXPECT_EQ(errorOf([&] { applyOverride(doc, "lights[0]x=1", "--set"); }),
              "--set: 'lights[0]x=1': expected '.' after ']'");
}

TEST(SceneOverride, AppliesBeforeValidation) {
    const std::string text =
        R"({"materials": {"skin": {"mix": 0.5}}, "lights": [{"intensity": 1}]})";
    const Scene s = parseText(
        text, {"materials.skin.mix=1", "materials.skin.profile=none", "lights.0.intensity=2",
               "render.irradiance_size=512", "materials.skin.albedo=[1,0,0]"});
    EXPECT_FLOAT_EQ(s.materials.at("skin").mix, 1.0f);
    EXPECT_EQ(s.materials.at("skin").profile.kind, ProfileKind::None);
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 2.0f);
    EXPECT_EQ(s.render.irradianceSize, 512);
    EXPECT_FLOAT_EQ(s.materials.at("skin").albedo.y, 0.0f);

    // The override is checked like the file, and the message says where the value came from.
    EXPECT_EQ(dermis::test::parseError(text, {"materials.skin.mix=1.5"}),
              "head.json: materials.skin.mix: must be in [0, 1], got 1.5 (from --set "
              "materials.skin.mix=1.5)");
    EXPECT_EQ(dermis::test::parseError(text, {"lights.0.colour=[1,1,1]"}),
              "head.json: lights[0].colour: unknown key (did you mean 'color'?) (from --set "
              "lights.0.colour=[1,1,1])");
}

TEST(SceneOverride, DoesNotChangeTheCallersDocument) {
    const json doc = json::parse(R"({"render": {"width": 100}})");
    const Scene s = parseScene(doc, {}, {"render.width=200"});
    EXPECT_EQ(s.render.width, 200);
    EXPECT_EQ(doc["render"]["width"], json(100));
}

TEST(SceneOverride, NonObjectDocuments) {
    json list = json::array();
    EXPECT_EQ(errorOf([&] { applyOverride(list, "render.width=1", "--set"); }),
              "--set: 'render.width=1': the document is an array; address its elements by index, "
              "e.g. 0");
    json null;  // an empty document becomes an object
    applyOverride(null, "units_mm=2", "--set");
    EXPECT_EQ(null, json::parse(R"({"units_mm": 2})"));
}
