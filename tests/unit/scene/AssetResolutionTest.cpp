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
