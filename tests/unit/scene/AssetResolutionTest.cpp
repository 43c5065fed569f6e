// Asset search order (docs/scene-format.md): absolute as is, then the scene's folder, then each
// DERMIS_ASSET_PATH folder in order.
#include <gtest/gtest.h>

#include <fstream>

#include "support/TestSupport.h"
#include "unit/scene/SceneTestSupport.h"

using namespace dermis;
using dermis::test::AssetPathGuard;
using dermis::test::errorOf;
namespace fs = std::filesystem;

namespace {

void touch(const fs::path& p) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x";
}

}  // namespace

TEST(AssetResolution, SceneFolderFirstThenAssetPathInOrder) {
    const auto root = dermis::test::scratchDir("AssetResolution.Order");
    const auto sceneDir = root / "scenes", a = root / "a", b = root / "b";
    touch(sceneDir / "m/mesh.glb");
    touch(a / "m/mesh.glb");
    touch(a / "m/only_a.png");
    touch(b / "m/only_a.png");
    touch(b / "m/only_b.png");
    fs::create_directories(root / "empty");
    AssetPathGuard env((root / "empty").string() + "::" + a.string() + ":" + b.string());

    EXPECT_EQ(resolveAsset("m/mesh.glb", sceneDir), sceneDir / "m/mesh.glb");
    EXPECT_EQ(resolveAsset("m/only_a.png", sceneDir), a / "m/only_a.png");  // first hit wins
    EXPECT_EQ(resolveAsset("m/only_b.png", sceneDir), b / "m/only_b.png");
    EXPECT_EQ(resolveAsset("m/only_b.png", {}), b / "m/only_b.png");  // built-in scene: no folder
    const auto absolute = sceneDir / "m/mesh.glb";
    EXPECT_EQ(resolveAsset(absolute.string(), a), absolute);
    EXPECT_EQ(resolveAsset("builtin:sphere", sceneDir), fs::path("builtin:sphere"));
    EXPECT_EQ(assetSearchPath(), (std::vector<fs::path>{root / "empty", a, b}));
}

TEST(AssetResolution, NotFoundListsWhereItLooked) {
    const auto root = dermis::test::scratchDir("AssetResolution.NotFound");
    const auto sceneDir = root / "scenes", a = root / "a";
    fs::create_directories(sceneDir);
    fs::create_directories(a);
    {
        AssetPathGuard env(a.string());
        EXPECT_EQ(errorOf([&] {
                      resolveAsset("LeePerrySmith.glb", sceneDir, "head.json: objects[0].mesh");
                  }),
                  "head.json: objects[0].mesh: 'LeePerrySmith.glb' not found (looked in: " +
                      sceneDir.string() + ", " + a.string() + "; set DERMIS_ASSET_PATH)");
        // A folder of that name is not a file, and is named as what it is.
        fs::create_directories(a / "LeePerrySmith.glb");
        EXPECT_EQ(errorOf([&] {
                      resolveAsset("LeePerrySmith.glb", sceneDir, "head.json: objects[0].mesh");
                  }),
                  "head.json: objects[0].mesh: '" + (a / "LeePerrySmith.glb").string() +
                      "' is a directory, not a regular file");
        EXPECT_EQ(errorOf([&] { resolveAsset("/no/such/file.glb", sceneDir); }),
                  "'/no/such/file.glb' not found");
    }
    AssetPathGuard unset(std::nullopt);
    EXPECT_EQ(errorOf([&] { resolveAsset("x.png", {}); }),
              "'x.png' not found (no scene folder and DERMIS_ASSET_PATH is empty; set "
              "DERMIS_ASSET_PATH)");
}

TEST(AssetResolution, SceneKeysResolveAndNameTheKey) {
    const auto root = dermis::test::scratchDir("AssetResolution.Keys");
    touch(root / "maps/col.jpg");
    AssetPathGuard unset(std::nullopt);
    const auto file = root / "head.json";
    const Scene s = parseScene(
        nlohmann::json::parse(R"({"materials": {"skin": {"albedo": "maps/col.jpg"}}})"), file);
    EXPECT_EQ(s.materials.at("skin").albedoMap, (root / "maps/col.jpg").string());
    EXPECT_EQ(errorOf([&] {
                  parseScene(
                      nlohmann::json::parse(R"({"objects": [{"mesh": "LeePerrySmith.glb"}]})"),
                      file);
              }),
              file.string() + ": objects[0].mesh: 'LeePerrySmith.glb' not found (looked in: " +
                  root.string() + "; set DERMIS_ASSET_PATH)");
}

// Parsing never touches the filesystem: every key is checked, file keys keep their names;
// the files are looked up as a second step, whose messages still name the key.
TEST(AssetResolution, ParsingAndResolvingAreTwoSteps) {
    const auto root = dermis::test::scratchDir("AssetResolution.TwoSteps");
    AssetPathGuard unset(std::nullopt);
    const auto file = root / "head.json";
    const auto doc = nlohmann::json::parse(R"({
        "environment": "sky/studio.hdr",
        "objects": [{"mesh": "builtin:sphere"}, {"mesh": "meshes/face.glb"}],
        "materials": {"skin": {"albedo": "maps/col.jpg", "normal_map": "maps/n.png"}}})");
    Scene s = parseSceneUnresolved(doc, file);
    EXPECT_EQ(s.environment, "sky/studio.hdr");
    EXPECT_EQ(s.objects[1].mesh, "meshes/face.glb");
    EXPECT_EQ(s.materials.at("skin").albedoMap, "maps/col.jpg");
    EXPECT_EQ(s.sourcePath, file);
    // A bad value is still found by the first step, before any file is looked for.
    EXPECT_EQ(errorOf([&] { parseSceneUnresolved(doc, file, {"materials.skin.mix=2"}); }),
              file.string() +
                  ": materials.skin.mix: must be in [0, 1], got 2 (from --set "
                  "materials.skin.mix=2)");

    // The second step, key by key in document order.
    EXPECT_EQ(errorOf([&] { resolveSceneAssets(s); }),
              file.string() + ": environment: 'sky/studio.hdr' not found (looked in: " +
                  root.string() + "; set DERMIS_ASSET_PATH)");
    touch(root / "sky/studio.hdr");
    EXPECT_NE(errorOf([&] {
                  resolveSceneAssets(s);
              }).find(": objects[1].mesh: 'meshes/face.glb' not found"),
              std::string::npos);
    touch(root / "meshes/face.glb");
    touch(root / "maps/col.jpg");
    EXPECT_NE(errorOf([&] {
                  resolveSceneAssets(s);
              }).find(": materials.skin.normal_map: 'maps/n.png' not found"),
              std::string::npos);
    touch(root / "maps/n.png");
    resolveSceneAssets(s);
    EXPECT_EQ(s.environment, (root / "sky/studio.hdr").string());
    EXPECT_EQ(s.objects[0].mesh, "builtin:sphere");
    EXPECT_EQ(s.objects[1].mesh, (root / "meshes/face.glb").string());
    EXPECT_EQ(s.materials.at("skin").normalMap, (root / "maps/n.png").string());
    EXPECT_EQ(sceneToJson(s), sceneToJson(parseScene(doc, file)));
}

// Written relative to a folder, a file gets the shortest name that finds it again from
// there: under the folder, else under a DERMIS_ASSET_PATH folder (as the shipped scenes
// name their assets), else with "..".
TEST(AssetResolution, WrittenNamesFindTheSameFiles) {
    const auto root = dermis::test::scratchDir("AssetResolution.Written");
    const auto scenes = root / "repo/scenes", assets = root / "shared/assets";
    touch(scenes / "baked/ao.png");
    touch(assets / "head/face.glb");
    touch(root / "elsewhere/n.png");
    AssetPathGuard env(assets.string());
    const auto file = scenes / "head.json";
    const auto doc = nlohmann::json::parse(R"({
        "objects": [{"mesh": "head/face.glb"}],
        "materials": {"skin": {"ao_map": "baked/ao.png", "normal_map": "../../elsewhere/n.png"}}})");
    const Scene s = parseScene(doc, file);
    const auto written = sceneToJson(s, scenes);
    EXPECT_EQ(written["objects"][0]["mesh"], "head/face.glb");
    EXPECT_EQ(written["materials"]["skin"]["ao_map"], "baked/ao.png");
    EXPECT_EQ(written["materials"]["skin"]["normal_map"], "../../elsewhere/n.png");
    EXPECT_EQ(sceneToJson(parseScene(written, file)), sceneToJson(s));
    // A file of the same name in the scene's folder would shadow the asset path's: then the
    // name stays one that finds the asset.
    touch(scenes / "head/face.glb");
    const auto shadowed = sceneToJson(s, scenes);
    EXPECT_EQ(shadowed["objects"][0]["mesh"], "../../shared/assets/head/face.glb");
    EXPECT_EQ(sceneToJson(parseScene(shadowed, file)), sceneToJson(s));
    // Without a folder, the stored (absolute) names.
    EXPECT_EQ(sceneToJson(s)["objects"][0]["mesh"], (assets / "head/face.glb").string());
}
