// Each validation failure: one line that names the file and the key path.
#include <gtest/gtest.h>

#include <fstream>

#include "support/TestSupport.h"
#include "unit/scene/SceneTestSupport.h"

using namespace dermis;
using dermis::test::errorOf;
using dermis::test::parseError;

TEST(SceneValidation, UnknownKeySuggestsTheClosest) {
    EXPECT_EQ(parseError(R"({"render": {"irradiance_sise": 512}})"),
              "head.json: render.irradiance_sise: unknown key (did you mean 'irradiance_size'?)");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"albdeo": [1, 1, 1]}}})"),
              "head.json: materials.skin.albdeo: unknown key (did you mean 'albedo'?)");
    EXPECT_EQ(parseError(R"({"lights": [{}, {"colour": [1, 1, 1]}]})"),
              "head.json: lights[1].colour: unknown key (did you mean 'color'?)");
    EXPECT_EQ(parseError(R"({"camera": {"fov": 40}})"),
              "head.json: camera.fov: unknown key (did you mean 'fov_y_deg'?)");
    EXPECT_EQ(parseError(R"({"unit_mm": 2})"),
              "head.json: unit_mm: unknown key (did you mean 'units_mm'?)");
}

TEST(SceneValidation, UnknownKeyFarFromAllListsTheKeys) {
    EXPECT_EQ(parseError(R"({"camera": {"banana": 1}})"),
              "head.json: camera.banana: unknown key (keys here: projection, eye, target, up, "
              "fov_y_deg, ortho_height)");
}

TEST(SceneValidation, FeaturesThatDoNotExistYetAreUnknownKeys) {
    // docs/scene-format.md lists rim and translucency; until the renderer has them, accepting the
    // keys would promise something that does nothing.
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"translucency": {}}}})")
                  .rfind("head.json: materials.skin.translucency: unknown key", 0),
              0u);
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"translucency": {}}}})")
                  .rfind("head.json: materials.skin.translucency: unknown key", 0),
              0u);
}

TEST(SceneValidation, WrongTypesNameTheExpectedType) {
    EXPECT_EQ(parseError(R"({"lights": [{"color": "red"}]})"),
              "head.json: lights[0].color: expected an array of 3 numbers, got string");
    EXPECT_EQ(
        parseError(R"({"lights": [{"color": [1, 1]}]})"),
        "head.json: lights[0].color: expected an array of 3 numbers, got an array of 2 elements");
    EXPECT_EQ(parseError(R"({"lights": [{"color": [1, "x", 1]}]})"),
              "head.json: lights[0].color[1]: expected a number, got string");
    EXPECT_EQ(parseError(R"({"render": {"width": "wide"}})"),
              "head.json: render.width: expected an integer, got string");
    EXPECT_EQ(parseError(R"({"render": {"width": 512.5}})"),
              "head.json: render.width: expected an integer, got 512.5");
    EXPECT_EQ(parseError(R"({"render": {"gamma": 1}})"),
              "head.json: render.gamma: expected true or false, got number");
    EXPECT_EQ(parseError(R"({"camera": []})"),
              "head.json: camera: expected an object, got an empty array");
    EXPECT_EQ(parseError(R"({"lights": {}})"),
              "head.json: lights: expected an array of objects, got object");
    EXPECT_EQ(parseError(R"([1, 2])"),
              "head.json: expected a JSON object at the top level, got an array of 2 elements");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"albedo": 1}}})"),
              "head.json: materials.skin.albedo: expected a file name or an array of 3 numbers, "
              "got number");
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": 3}]})"),
              "head.json: objects[0].mesh: expected a file name, got number");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"mix": null}}})"),
              "head.json: materials.skin.mix: expected a number, got null");
}

TEST(SceneValidation, OutOfRangeValues) {
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"mix": 1.5}}})"),
              "head.json: materials.skin.mix: must be in [0, 1], got 1.5");
    EXPECT_EQ(parseError(R"({"units_mm": 0})"), "head.json: units_mm: must be > 0, got 0");
    EXPECT_EQ(parseError(R"({"camera": {"fov_y_deg": 180}})"),
              "head.json: camera.fov_y_deg: must be in (0, 180), got 180");
    EXPECT_EQ(parseError(R"({"camera": {"ortho_height": -1}})"),
              "head.json: camera.ortho_height: must be > 0, got -1");
    EXPECT_EQ(parseError(R"({"render": {"irradiance_size": 0}})"),
              "head.json: render.irradiance_size: must be in [1, 16384], got 0");
    EXPECT_EQ(parseError(R"({"render": {"msaa": 3}})"),
              "head.json: render.msaa: 3 is not a power of two (1, 2, 4, 8 or 16)");
    EXPECT_EQ(parseError(R"({"render": {"msaa": 32}})"),
              "head.json: render.msaa: must be in [1, 16], got 32");
    EXPECT_EQ(parseError(R"({"lights": [{"shadow_bias_texels": -0.5}]})"),
              "head.json: lights[0].shadow_bias_texels: must be in [0, 16], got -0.5");
    EXPECT_EQ(parseError(R"({"lights": [{}, {"shadow_pcf_radius_texels": 4.5}]})"),
              "head.json: lights[1].shadow_pcf_radius_texels: must be in [0, 4], got 4.5");
    EXPECT_EQ(parseError(R"({"render": {"shadow_size": 32768}})"),
              "head.json: render.shadow_size: must be in [1, 16384], got 32768");
    EXPECT_EQ(parseError(R"({"render": {"width": 1e30}})"),
              "head.json: render.width: must be in [1, 16384], got 1e+30");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"specular": {"lobes": [{"roughness": 0}]}}}})"),
              "head.json: materials.skin.specular.lobes[0].roughness: must be in (0, 1], got 0");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"specular": {"rho_s": -0.1}}}})"),
              "head.json: materials.skin.specular.rho_s: must be >= 0, got -0.1");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"specular": {"f0": 1.2}}}})"),
              "head.json: materials.skin.specular.f0: must be in [0, 1], got 1.2");
    EXPECT_EQ(parseError(R"({"lights": [{"intensity": -2}]})"),
              "head.json: lights[0].intensity: must be >= 0, got -2");
    EXPECT_EQ(parseError(R"({"lights": [{"color": [1, -0.5, 1]}]})"),
              "head.json: lights[0].color[1]: must be >= 0, got -0.5");
    EXPECT_EQ(parseError(R"({"ambient": [0, 0, -1]})"),
              "head.json: ambient[2]: must be >= 0, got -1");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"albedo": [1.2, 0, 0]}}})"),
              "head.json: materials.skin.albedo[0]: must be in [0, 1], got 1.2");
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": "builtin:plane", "transform": {"scale": 0}}]})"),
              "head.json: objects[0].transform.scale: must be > 0, got 0");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"specular": {"ior": 0.5}}}})"),
              "head.json: materials.skin.specular.ior: must be >= 1, got 0.5");
}

TEST(SceneValidation, NumbersMustFitAFloat) {
    EXPECT_EQ(parseError(R"({"camera": {"eye": [1e39, 0, 0]}})"),
              "head.json: camera.eye[0]: 1e+39 does not fit a 32-bit float");
    // A document built in code can hold what JSON text cannot.
    nlohmann::json doc = {{"materials", {{"skin", {{"mix", std::nan("")}}}}}};
    EXPECT_EQ(errorOf([&] { parseScene(doc, "head.json"); }),
              "head.json: materials.skin.mix: must be a finite number, got nan");
}

TEST(SceneValidation, OverriddenNonNumbersAreTypeErrors) {
    // `--set …=nan` is not JSON, so it arrives as a string.
    EXPECT_EQ(parseError("{}", {"materials.skin.mix=nan"}),
              "head.json: materials.skin.mix: expected a number, got string "
              "(from --set materials.skin.mix=nan)");
    EXPECT_EQ(parseError("{}", {"camera.eye=inf"}),
              "head.json: camera.eye: expected an array of 3 numbers, got string "
              "(from --set camera.eye=inf)");
}

TEST(SceneValidation, EnumsSuggestAndListTheirValues) {
    EXPECT_EQ(parseError(R"({"render": {"tonemap": "acse"}})"),
              "head.json: render.tonemap: unknown value 'acse' (did you mean 'aces'?); expected "
              "one of: none, reinhard, aces");
    EXPECT_EQ(parseError(R"({"render": {"seams": 2}})"),
              "head.json: render.seams: expected a string (one of: mask, dilate, clear-color, "
              "none), got number");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"profile": "gpu-gems3"}}})"),
              "head.json: materials.skin.profile: unknown value 'gpu-gems3' (did you mean "
              "'gpu-gems-3'?); expected one of: gpu-gems-3, gdc-2007, none, or an object "
              "{\"gaussians\": [...]}");
    EXPECT_EQ(
        parseError(R"({"render": {"view": "blur:0"}})")
            .rfind("head.json: render.view: unknown value 'blur:0' (did you mean 'blur:1'?)", 0),
        0u);
    EXPECT_EQ(parseError(R"({"render": {"view": "blur:17"}})")
                  .rfind("head.json: render.view: unknown value 'blur:17'", 0),
              0u);
    EXPECT_EQ(parseError(R"({"render": {"view": "blur:16"}})"), "(no error)");
    EXPECT_EQ(parseError(R"({"lights": [{"type": "area"}]})"),
              "head.json: lights[0].type: unknown value 'area'; expected one of: directional, "
              "point, spot");
}

TEST(SceneValidation, CameraGeometry) {
    EXPECT_EQ(parseError(R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})"),
              "head.json: camera.eye: must differ from camera.target");
    EXPECT_EQ(parseError(R"({"camera": {"eye": [0, 5, 0], "target": [0, 0, 0]}})"),
              "head.json: camera.up: must not be parallel to eye - target");
    EXPECT_EQ(parseError(R"({"camera": {"up": [0, 0, 0]}})"),
              "head.json: camera.up: must be non-zero, got [0, 0, 0]");
}

TEST(SceneValidation, LightGeometry) {
    EXPECT_EQ(parseError(R"({"lights": [{"to_light": [0, 0, 0]}]})"),
              "head.json: lights[0].to_light: must be non-zero, got [0, 0, 0]");
    EXPECT_EQ(parseError(R"({"lights": [{"type": "spot", "direction": [0, 0, 0]}]})"),
              "head.json: lights[0].direction: must be non-zero, got [0, 0, 0]");
    EXPECT_EQ(parseError(R"({"lights": [{"inner_cone_deg": 40, "outer_cone_deg": 30}]})"),
              "head.json: lights[0].inner_cone_deg: must be <= outer_cone_deg (30), got 40");
    EXPECT_EQ(parseError(R"({"lights": [{"outer_cone_deg": 90}]})"),
              "head.json: lights[0].outer_cone_deg: must be in (0, 90), got 90");
    std::string many = R"({"lights": [{})";
    for (int i = 1; i <= kMaxSceneLights; ++i) many += ", {}";
    EXPECT_EQ(parseError(many + "]}"),
              fmt::format("head.json: lights: must have 0 to {} elements, got {}", kMaxSceneLights,
                          kMaxSceneLights + 1));
}

TEST(SceneValidation, MaterialReferences) {
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": "builtin:plane", "material": "skn"}],
                            "materials": {"skin": {}, "lips": {}}})"),
              "head.json: objects[0].material: 'skn' is not defined in materials, did you mean "
              "'skin'? (defined: lips, skin)");
    // No materials at all: the default "skin" exists, and only it.
    EXPECT_EQ(
        parseError(R"({"objects": [{"mesh": "builtin:plane", "material": "marble"}]})"),
        "head.json: objects[0].material: 'marble' is not defined in materials (defined: skin)");
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": "builtin:plane"}]})"), "(no error)");
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": "builtin:plane"}], "materials": {"lips": {}}})"),
              "head.json: objects[0].material: 'skin' is not defined in materials (defined: lips)");
    EXPECT_EQ(parseError(R"({"objects": [{"material": "skin"}]})"),
              "head.json: objects[0].mesh: required key is missing");
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": "builtin:"}]})"),
              "head.json: objects[0].mesh: 'builtin:' needs a mesh name, e.g. 'builtin:plane'");
    EXPECT_EQ(parseError(R"({"materials": {"": {}}})"),
              "head.json: materials: a material name must not be empty");
}

TEST(SceneValidation, SpecularAndProfileRules) {
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"specular": {"f0": 0.03, "ior": 1.4}}}})"),
              "head.json: materials.skin.specular.ior: give either f0 or ior, not both");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"specular": {"lobes": []}}}})"),
              "head.json: materials.skin.specular.lobes: must have 1 to 8 elements, got 0");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"profile": {}}}})"),
              "head.json: materials.skin.profile.gaussians: required key is missing");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"profile": {"gaussians": []}}}})"),
              "head.json: materials.skin.profile.gaussians: must have 1 to 16 elements, got 0");
    EXPECT_EQ(
        parseError(R"({"materials": {"skin": {"profile": {"gaussians": [{"variance_mm2": 1}]}}}})"),
        "head.json: materials.skin.profile.gaussians[0].weights: required key is missing");
    EXPECT_EQ(
        parseError(
            R"({"materials": {"skin": {"profile": {"gaussians": [{"variance_mm2": 0, "weights": [1, 1, 1]}]}}}})"),
        "head.json: materials.skin.profile.gaussians[0].variance_mm2: must be > 0, got 0");
    EXPECT_EQ(
        parseError(R"({"materials": {"skin": {"profile": {"gaussian": {}}}}})"),
        "head.json: materials.skin.profile.gaussian: unknown key (did you mean 'gaussians'?)");
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"profile": 3}}})"),
              "head.json: materials.skin.profile: expected one of: gpu-gems-3, gdc-2007, none, or "
              "an object {\"gaussians\": [...]}, got number");
}

TEST(SceneValidation, MediumRules) {
    EXPECT_EQ(test::parseText(R"({"materials": {"skin": {"medium": "SKIN1"}}})")
                  .materials.at("skin")
                  .medium->preset,
              "skin1");  // case-insensitive, stored as the preset's own name
    EXPECT_FALSE(test::parseText(R"({"materials": {"skin": {}}})").materials.at("skin").medium);
    EXPECT_NE(parseError(R"({"materials": {"skin": {"medium": "skin9"}}})")
                  .find("head.json: materials.skin.medium: unknown value 'skin9'"),
              std::string::npos);
    EXPECT_NE(parseError(R"({"materials": {"skin": {"medium": "skin3"}}})")
                  .find("head.json: materials.skin.medium: 'skin3' is layered; a volume walk "
                        "needs one medium"),
              std::string::npos);
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"medium": {"sigma_a_per_mm": [1, 1, 1]}}}})"),
              "head.json: materials.skin.medium.sigma_s_per_mm: required key is missing");
    EXPECT_EQ(
        parseError(
            R"({"materials": {"skin": {"medium": {"sigma_a_per_mm": [0, 1, 1], "sigma_s_per_mm": [0, 1, 1]}}}})"),
        "head.json: materials.skin.medium: sigma_a_per_mm + sigma_s_per_mm is 0 in red; a "
        "medium must attenuate every channel");
    EXPECT_NE(
        parseError(
            R"({"materials": {"skin": {"medium": {"sigma_a_per_mm": [1, 1, 1], "sigma_s_per_mm": [1, 1, 1], "g": 1}}}})")
            .find("head.json: materials.skin.medium.g: "),
        std::string::npos);
    EXPECT_NE(
        parseError(
            R"({"materials": {"skin": {"medium": {"sigma_a_per_mm": [1, 1, 1], "sigma_s_per_mm": [1, 1, 1], "ior": 0.5}}}})")
            .find("head.json: materials.skin.medium.ior: "),
        std::string::npos);
    EXPECT_NE(parseError(R"({"materials": {"skin": {"medium": 2}}})")
                  .find("head.json: materials.skin.medium: expected one of: "),
              std::string::npos);
}

TEST(SceneValidation, EnvironmentMustBeHdrOrExr) {
    EXPECT_EQ(parseError(R"({"environment": "sky.png"})"),
              "head.json: environment: expected a .hdr or .exr file, got 'sky.png'");
    // An .exr passes the extension check and is then looked for like any asset.
    EXPECT_NE(
        parseError(R"({"environment": "missing-sky.exr"})").find("'missing-sky.exr' not found"),
        std::string::npos);
    EXPECT_EQ(parseError(R"({"environment": ""})"), "(no error)");  // "" means none
}

TEST(SceneValidation, MessagesStayOnOneLine) {
    const std::string msg = parseError("{\"camera\": {\"a\\nb\": 1}}");
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find("camera.a\\nb: unknown key"), std::string::npos) << msg;
}

TEST(SceneFile, MissingFileCannotBeOpened) {
    const auto dir = dermis::test::scratchDir("SceneFile.Missing");
    const auto file = dir / "nope.json";
    EXPECT_EQ(errorOf([&] { loadScene(file); }), file.string() + ": cannot open scene file");
    EXPECT_EQ(errorOf([&] { loadScene(dir); }), dir.string() + ": cannot open scene file");
}

TEST(SceneFile, NonJsonNamesLineAndColumn) {
    const auto dir = dermis::test::scratchDir("SceneFile.NonJson");
    const auto file = dir / "bad.json";
    std::ofstream(file) << "{\n  \"units_mm\": 18,\n  oops\n}\n";
    const std::string msg = errorOf([&] { loadScene(file); });
    EXPECT_EQ(msg.rfind(file.string() + ": not valid JSON: parse error at line 3, column 3", 0), 0u)
        << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;

    std::ofstream(dir / "empty.json") << "";
    EXPECT_EQ(errorOf([&] {
                  loadScene(dir / "empty.json");
              }).rfind((dir / "empty.json").string() + ": not valid JSON: ", 0),
              0u);
}

TEST(SceneFile, DuplicateKeysAreErrors) {
    const auto dir = dermis::test::scratchDir("SceneFile.Duplicate");
    const auto file = dir / "dup.json";
    std::ofstream(file) << R"({"lights": [{}, {"intensity": 1, "intensity": 2}]})";
    EXPECT_EQ(errorOf([&] { loadScene(file); }),
              file.string() + ": lights[1].intensity: duplicate key");
}

TEST(SceneFile, CommentsAreAllowedAndOverridesApply) {
    const auto dir = dermis::test::scratchDir("SceneFile.Comments");
    const auto file = dir / "c.json";
    std::ofstream(file) << "{\n  // millimetres per unit\n  \"units_mm\": 18, /* a head */\n"
                           "  \"render\": {\"width\": 100}\n}\n";
    const Scene s = loadScene(file, {"render.width=200", "render.width=300"});  // last one wins
    EXPECT_DOUBLE_EQ(s.unitsMm, 18.0);
    EXPECT_EQ(s.render.width, 300);
    EXPECT_EQ(s.sourcePath, file);
    EXPECT_EQ(errorOf([&] { loadScene(file, {"render.irradiance_sise=512"}); }),
              file.string() +
                  ": render.irradiance_sise: unknown key (did you mean "
                  "'irradiance_size'?) (from --set render.irradiance_sise=512)");
}

TEST(SceneFile, TextInMemoryParsesLikeAFile) {
    // The built-in scene is text compiled into the binary; it has no file name or folder.
    const Scene s =
        parseSceneText("{\"render\": {\"width\": 64} // small\n}", {}, {"render.height=32"});
    EXPECT_EQ(s.render.width, 64);
    EXPECT_EQ(s.render.height, 32);
    EXPECT_EQ(errorOf([] {
                  parseSceneText("{\"units_mm\": }", {});
              }).rfind("built-in scene: not valid JSON: parse error at line 1, column 14", 0),
              0u);
    EXPECT_EQ(errorOf([] { parseSceneText(R"({"units_mm": -1})", {}); }),
              "built-in scene: units_mm: must be > 0, got -1");
}
