// Parsing: defaults, every key, and the round trip through sceneToJson.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "support/TestSupport.h"
#include "unit/scene/SceneTestSupport.h"

using namespace dermis;
using dermis::test::parseText;
using json = nlohmann::json;

namespace {

// Writes empty files for the assets a scene names; only their existence is checked here.
std::filesystem::path makeAssets(const std::string& testName,
                                 const std::vector<std::string>& names) {
    const auto dir = dermis::test::scratchDir(testName);
    for (const auto& n : names) {
        std::filesystem::create_directories((dir / n).parent_path());
        std::ofstream(dir / n) << "x";
    }
    return dir;
}

// A scene that sets every key the parser accepts to a value other than its default.
const char* kEveryKey = R"({
  "units_mm": 18.5,
  "camera": {"projection": "orthographic", "eye": [1, 2, 3], "target": [0, 1, 0], "up": [0, 0, 2],
             "fov_y_deg": 45, "ortho_height": 12.5},
  "lights": [
    {"type": "spot", "to_light": [0, 3, 4], "position": [1, 5, 2], "direction": [0, -2, 0],
     "inner_cone_deg": 10, "outer_cone_deg": 25, "color": [1, 0.5, 0.25], "intensity": 3,
     "shadow": false, "shadow_bias_texels": 2.5, "shadow_pcf_radius_texels": 0},
    {"type": "point"}
  ],
  "ambient": [0.1, 0.2, 0.3],
  "environment": "env/studio.hdr",
  "environment_intensity": 0.5,
  "environment_rotation_deg": 90,
  "objects": [
    {"mesh": "mesh/head.glb", "transform": {"translate": [1, 2, 3], "rotate_deg": [0, 90, 0],
                                             "scale": [1, 2, 3]}, "material": "lips", "flip_v": true,
     "animation": {"clip": "walk", "time": 0.5, "speed": 2, "loop": false},
     "pose": [{"joint": "elbow", "rotate_deg": [10, 0, 0], "translate": [0, 1, 0]}],
     "morph_weights": [0.25, 1]},
    {"mesh": "builtin:sphere", "transform": {"scale": 2}}
  ],
  "materials": {
    "skin": {"albedo": "maps/col.jpg", "normal_map": "maps/n.jpg", "specular_map": "maps/s.jpg",
             "ao_map": "maps/ao.png", "roughness_map": "maps/r.png", "mix": 0.82, "transmission": 0.7, "profile": "gdc-2007",
             "rim": {"intensity": 0.2, "color": [1, 0.9, 0.8], "power": 3},
             "detail": {"tiles": [{"scale": 40, "weight": 0.5}, {"scale": 13, "weight": 1}],
                        "strength": 2048, "seed": 7, "tile_size": 128, "combine": "normals"},
             "specular": {"model": "blinn-phong", "rho_s": 0.3, "ior": 1.5,
                          "lobes": [{"weight": 0.1, "roughness": 0.05}, {"weight": 0.5, "roughness": 0.3}],
                          "lut": false},
             "medium": "skin2"},
    "lips": {"albedo": [0.7, 0.2, 0.2], "profile": {"gaussians": [
                {"variance_mm2": 2.0, "weights": [0.5, 0.1, 0.0]},
                {"variance_mm2": 0.01, "weights": [0.5, 0.9, 1.0]}]},
             "specular": {"f0": 0.04},
             "medium": {"sigma_a_per_mm": [0.1, 0.2, 0.3], "sigma_s_per_mm": [4, 5, 6],
                        "g": 0.8, "ior": 1.33}}
  },
  "render": {"method": "pre-integrated", "width": 640, "height": 480, "irradiance_size": 512, "shadow_size": 1024,
             "stretch_correction": false, "blurred_stretch": false, "energy_conservation": false, "gamma": false, "transmission": false,
             "seams": "clear-color", "culling": false, "lod": false, "lod_texels_per_pixel": 2.0,
             "exposure": -1.5, "tonemap": "aces", "view": "blur:3", "msaa": 8, "specular_aa": false,
             "background": [0.1, 0.1, 0.2]}
})";

const std::vector<std::string> kEveryKeyAssets{"env/studio.hdr", "mesh/head.glb", "maps/col.jpg",
                                               "maps/n.jpg",     "maps/s.jpg",    "maps/ao.png",
                                               "maps/r.png"};

void expectVec(const glm::vec3& v, float x, float y, float z) {
    EXPECT_FLOAT_EQ(v.x, x);
    EXPECT_FLOAT_EQ(v.y, y);
    EXPECT_FLOAT_EQ(v.z, z);
}

// Every key path in a document, in the table's notation (lights[], materials.NAME).
void collectPaths(const json& j, const std::string& path, std::set<std::string>& out,
                  bool isMaterials = false) {
    if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it) {
            const std::string key = isMaterials ? "NAME" : it.key();
            const std::string p = path.empty() ? key : path + "." + key;
            out.insert(p);
            collectPaths(it.value(), p, out, p == "materials");
        }
    } else if (j.is_array()) {
        for (const auto& e : j)
            if (e.is_object()) collectPaths(e, path + "[]", out);
    }
}

}  // namespace

TEST(SceneParse, EmptyDocumentGivesTheDocumentedDefaults) {
    const Scene s = parseText("{}");
    const Scene d;
    EXPECT_EQ(s.unitsMm, 1.0);
    EXPECT_EQ(s.camera.projection, Projection::Perspective);
    expectVec(s.camera.eye, 0, 0, 10);
    EXPECT_FLOAT_EQ(s.camera.fovYDeg, 30.0f);
    EXPECT_TRUE(s.lights.empty());
    EXPECT_TRUE(s.objects.empty());  // valid here; `dermis render` refuses it
    EXPECT_TRUE(s.environment.empty());
    ASSERT_EQ(s.materials.size(), 1u);  // the default "skin" material
    const MaterialDesc& skin = s.materials.at("skin");
    EXPECT_FLOAT_EQ(skin.mix, 0.5f);
    EXPECT_FLOAT_EQ(skin.transmission, 1.0f);
    EXPECT_EQ(skin.profile.kind, ProfileKind::GpuGems3);
    EXPECT_EQ(skin.specular.model, SpecularModel::Ksk);
    EXPECT_FLOAT_EQ(skin.specular.f0, 0.02778f);
    EXPECT_EQ(s.render.width, d.render.width);
    EXPECT_EQ(s.render.view, "final");
    EXPECT_EQ(s.sourcePath, std::filesystem::path("head.json"));
}

TEST(SceneParse, EveryKeyIsRead) {
    const auto dir = makeAssets("SceneParse.EveryKeyIsRead", kEveryKeyAssets);
    const Scene s = parseScene(json::parse(kEveryKey), dir / "scene.json");

    EXPECT_DOUBLE_EQ(s.unitsMm, 18.5);
    EXPECT_EQ(s.camera.projection, Projection::Orthographic);
    expectVec(s.camera.eye, 1, 2, 3);
    expectVec(s.camera.target, 0, 1, 0);
    expectVec(s.camera.up, 0, 0, 2);  // up is checked, not normalised
    EXPECT_FLOAT_EQ(s.camera.fovYDeg, 45.0f);
    EXPECT_FLOAT_EQ(s.camera.orthoHeight, 12.5f);

    ASSERT_EQ(s.lights.size(), 2u);
    const LightDesc& spot = s.lights[0];
    EXPECT_EQ(spot.type, LightType::Spot);
    expectVec(spot.toLight, 0, 0.6f, 0.8f);  // normalised
    expectVec(spot.position, 1, 5, 2);
    expectVec(spot.direction, 0, -1, 0);  // normalised
    EXPECT_FLOAT_EQ(spot.innerConeDeg, 10.0f);
    EXPECT_FLOAT_EQ(spot.outerConeDeg, 25.0f);
    expectVec(spot.color, 1, 0.5f, 0.25f);
    EXPECT_FLOAT_EQ(spot.intensity, 3.0f);
    EXPECT_FALSE(spot.shadow);
    EXPECT_FLOAT_EQ(spot.shadowBiasTexels, 2.5f);
    EXPECT_FLOAT_EQ(spot.shadowPcfRadiusTexels, 0.0f);
    EXPECT_EQ(s.lights[1].type, LightType::Point);
    EXPECT_TRUE(s.lights[1].shadow);  // unset keys keep their defaults
    EXPECT_FLOAT_EQ(s.lights[1].shadowBiasTexels, 1.0f);
    EXPECT_FLOAT_EQ(s.lights[1].shadowPcfRadiusTexels, 1.0f);

    expectVec(s.ambient, 0.1f, 0.2f, 0.3f);
    EXPECT_EQ(s.environment, (dir / "env/studio.hdr").string());
    EXPECT_FLOAT_EQ(s.environmentIntensity, 0.5f);
    EXPECT_FLOAT_EQ(s.environmentRotationDeg, 90.0f);
    EXPECT_TRUE(s.objects[0].flipV);
    EXPECT_FALSE(s.objects[1].flipV);
    EXPECT_EQ(s.objects[0].animation.clip, "walk");
    EXPECT_DOUBLE_EQ(s.objects[0].animation.time, 0.5);
    EXPECT_DOUBLE_EQ(s.objects[0].animation.speed, 2.0);
    EXPECT_FALSE(s.objects[0].animation.loop);
    ASSERT_EQ(s.objects[0].pose.size(), 1u);
    EXPECT_EQ(s.objects[0].pose[0].joint, "elbow");
    expectVec(s.objects[0].pose[0].rotateDeg, 10, 0, 0);
    expectVec(s.objects[0].pose[0].translate, 0, 1, 0);
    EXPECT_EQ(s.objects[0].morphWeights, (std::vector<float>{0.25f, 1.0f}));
    EXPECT_TRUE(s.objects[1].animation.clip.empty());
    EXPECT_TRUE(s.objects[1].animation.loop);
    {
        const MaterialDesc& skin = s.materials.at("skin");
        EXPECT_TRUE(skin.roughnessMap.ends_with("maps/r.png"));
        EXPECT_FLOAT_EQ(skin.rim.intensity, 0.2f);
        expectVec(skin.rim.color, 1.0f, 0.9f, 0.8f);
        EXPECT_FLOAT_EQ(skin.rim.power, 3.0f);
        ASSERT_EQ(skin.detail.tiles.size(), 2u);
        EXPECT_FLOAT_EQ(skin.detail.tiles[0].scale, 40.0f);
        EXPECT_FLOAT_EQ(skin.detail.tiles[1].weight, 1.0f);
        EXPECT_FLOAT_EQ(skin.detail.strength, 2048.0f);
        EXPECT_EQ(skin.detail.seed, 7);
        EXPECT_EQ(skin.detail.tileSizeTexels, 128);
        EXPECT_EQ(skin.detail.combine, DetailCombine::Normals);
    }

    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(s.objects[0].mesh, (dir / "mesh/head.glb").string());
    expectVec(s.objects[0].transform.translate, 1, 2, 3);
    expectVec(s.objects[0].transform.rotateDeg, 0, 90, 0);
    expectVec(s.objects[0].transform.scale, 1, 2, 3);
    EXPECT_EQ(s.objects[0].material, "lips");
    EXPECT_EQ(s.objects[1].mesh, "builtin:sphere");
    expectVec(s.objects[1].transform.scale, 2, 2, 2);  // a number scales uniformly
    EXPECT_EQ(s.objects[1].material, "skin");

    ASSERT_EQ(s.materials.size(), 2u);
    const MaterialDesc& skin = s.materials.at("skin");
    EXPECT_EQ(skin.albedoMap, (dir / "maps/col.jpg").string());
    EXPECT_EQ(skin.normalMap, (dir / "maps/n.jpg").string());
    EXPECT_EQ(skin.specularMap, (dir / "maps/s.jpg").string());
    EXPECT_EQ(skin.aoMap, (dir / "maps/ao.png").string());
    EXPECT_FLOAT_EQ(skin.mix, 0.82f);
    EXPECT_FLOAT_EQ(skin.transmission, 0.7f);
    EXPECT_EQ(skin.profile.kind, ProfileKind::Gdc2007);
    EXPECT_EQ(skin.specular.model, SpecularModel::BlinnPhong);
    EXPECT_FLOAT_EQ(skin.specular.rhoS, 0.3f);
    EXPECT_FLOAT_EQ(skin.specular.f0, 0.04f);  // ((1.5 - 1) / (1.5 + 1))²
    ASSERT_EQ(skin.specular.lobes.size(), 2u);
    EXPECT_FLOAT_EQ(skin.specular.lobes[0].weight, 0.1f);
    EXPECT_FLOAT_EQ(skin.specular.lobes[0].roughness, 0.05f);
    EXPECT_FALSE(skin.specular.lut);

    const MaterialDesc& lips = s.materials.at("lips");
    EXPECT_TRUE(lips.albedoMap.empty());
    expectVec(lips.albedo, 0.7f, 0.2f, 0.2f);
    EXPECT_EQ(lips.profile.kind, ProfileKind::Custom);
    const auto g = lips.profile.gaussians();
    ASSERT_EQ(g.terms.size(), 2u);
    EXPECT_DOUBLE_EQ(g.terms[0].varianceMm2, 0.01);  // sorted by variance
    EXPECT_DOUBLE_EQ(g.terms[0].weightsRgb.z, 1.0);
    EXPECT_DOUBLE_EQ(g.terms[1].varianceMm2, 2.0);
    EXPECT_FLOAT_EQ(lips.specular.f0, 0.04f);
    ASSERT_TRUE(lips.medium.has_value());
    EXPECT_TRUE(lips.medium->preset.empty());
    expectVec(lips.medium->sigmaAPerMm, 0.1f, 0.2f, 0.3f);
    expectVec(lips.medium->sigmaSPerMm, 4.0f, 5.0f, 6.0f);
    EXPECT_FLOAT_EQ(lips.medium->g, 0.8f);
    EXPECT_FLOAT_EQ(lips.medium->ior, 1.33f);
    ASSERT_TRUE(s.materials.at("skin").medium.has_value());
    EXPECT_EQ(s.materials.at("skin").medium->preset, "skin2");

    EXPECT_EQ(s.render.method, RenderMethod::PreIntegrated);
    EXPECT_EQ(s.render.width, 640);
    EXPECT_EQ(s.render.height, 480);
    EXPECT_EQ(s.render.irradianceSize, 512);
    EXPECT_EQ(s.render.shadowSize, 1024);
    EXPECT_FALSE(s.render.stretchCorrection);
    EXPECT_FALSE(s.render.blurredStretch);
    EXPECT_FALSE(s.render.energyConservation);
    EXPECT_FALSE(s.render.gamma);
    EXPECT_FALSE(s.render.transmission);
    EXPECT_EQ(s.render.seams, SeamMode::ClearColor);
    EXPECT_FLOAT_EQ(s.render.exposure, -1.5f);
    EXPECT_EQ(s.render.tonemap, Tonemap::Aces);
    EXPECT_EQ(s.render.msaa, 8);
    EXPECT_FALSE(s.render.specularAa);
    EXPECT_EQ(s.render.view, "blur:3");
    expectVec(s.render.background, 0.1f, 0.1f, 0.2f);
}

TEST(SceneParse, EveryKeySampleCoversTheKeyTable) {
    // Keeps EveryKeyIsRead honest: a key added to the table must be added to the sample.
    std::set<std::string> sample;
    collectPaths(json::parse(kEveryKey), "", sample);
    for (const auto& k : sceneKeys()) {
        EXPECT_TRUE(sample.count(k.path)) << k.path << " is missing from kEveryKey";
    }
}

TEST(SceneParse, ProfilePresetsGiveTheirTables) {
    auto preset = [](ProfileKind kind) {
        ProfileDesc p;
        p.kind = kind;
        return p.gaussians();
    };
    EXPECT_EQ(preset(ProfileKind::GpuGems3).terms.size(), 6u);
    EXPECT_DOUBLE_EQ(preset(ProfileKind::GpuGems3).terms[5].varianceMm2, 7.41);
    EXPECT_NEAR(preset(ProfileKind::Gdc2007).terms[0].varianceMm2, 0.042 * 0.042, 1e-12);
    EXPECT_TRUE(preset(ProfileKind::None).terms.empty());
    EXPECT_TRUE(parseText(R"({"materials": {"skin": {"profile": "none"}}})")
                    .materials.at("skin")
                    .profile.gaussians()
                    .terms.empty());
}

TEST(SceneParse, IorAndSingleLobeDefaultsAreConsistent) {
    // The f0 default is IOR 1.4 (technique §5.1): (0.4/2.4)² = 0.027778.
    const Scene s = parseText(R"({"materials": {"skin": {"specular": {"ior": 1.4}}}})");
    EXPECT_NEAR(s.materials.at("skin").specular.f0, SpecularDesc{}.f0,
                1e-5);  // the default is rounded
}

TEST(SceneParse, SceneToJsonRoundTrips) {
    const auto dir = makeAssets("SceneParse.SceneToJsonRoundTrips", kEveryKeyAssets);
    const Scene first = parseScene(json::parse(kEveryKey), dir / "scene.json");
    const json written = sceneToJson(first);
    const Scene second = parseScene(written, dir / "copy.json");
    // Written twice, the documents agree: nothing was lost or changed on the way.
    EXPECT_EQ(sceneToJson(second).dump(), written.dump());
    EXPECT_FLOAT_EQ(second.materials.at("skin").specular.f0, 0.04f);
    EXPECT_EQ(written["materials"]["skin"]["specular"].count("ior"), 0u);  // written as f0
    EXPECT_EQ(written["objects"][1]["transform"]["scale"], json(2.0));
    // Floats are written as their shortest decimals.
    EXPECT_EQ(written["materials"]["skin"]["mix"].dump(), "0.82");

    // Relative to the folder a scene is saved in, assets are written relative.
    const json relative = sceneToJson(first, dir);
    EXPECT_EQ(relative["materials"]["skin"]["albedo"], "maps/col.jpg");
    EXPECT_EQ(relative["objects"][1]["mesh"], "builtin:sphere");
    EXPECT_EQ(sceneToJson(parseScene(relative, dir / "copy.json")).dump(), written.dump());
}

TEST(SceneParse, DefaultsRoundTrip) {
    const json written = sceneToJson(Scene{});
    EXPECT_EQ(sceneToJson(parseScene(written, {})).dump(), sceneToJson(parseText("{}")).dump());
}

TEST(SceneParse, DescribeListsEveryKeyOnce) {
    std::set<std::string> seen;
    for (const auto& k : sceneKeys()) {
        EXPECT_TRUE(seen.insert(k.path).second) << k.path;
        EXPECT_FALSE(k.meaning.empty()) << k.path;
        EXPECT_FALSE(k.source.empty()) << k.path;
        EXPECT_FALSE(k.defaultValue.empty()) << k.path;
    }
    EXPECT_TRUE(seen.count("materials.NAME.specular.lobes[].roughness"));
    EXPECT_TRUE(seen.count("materials.NAME.profile.gaussians[].variance_mm2"));
    const std::string text = describeSceneKeys();
    EXPECT_NE(text.find("render.irradiance_size"), std::string::npos);
    EXPECT_NE(text.find("[1, 16384]"), std::string::npos);
}
