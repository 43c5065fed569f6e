// The shipped scene files parse, and docs/scene-format.md documents exactly the keys the
// parser accepts (one table: the words never drift).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "support/TestSupport.h"
#include "unit/scene/SceneTestSupport.h"

using namespace dermis;
using dermis::test::AssetPathGuard;
namespace fs = std::filesystem;

namespace {

const fs::path kSourceDir = DERMIS_SOURCE_DIR;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The generated block of the document, between its two markers.
std::string docKeyTable() {
    const std::string doc = slurp(kSourceDir / "docs/scene-format.md");
    const std::string begin = "<!-- scene-keys:begin", end = "<!-- scene-keys:end -->";
    const size_t b = doc.find(begin), e = doc.find(end);
    if (b == std::string::npos || e == std::string::npos || e < b) return {};
    const size_t start = doc.find('\n', b) + 1;
    return doc.substr(start, e - start);
}

// The first cell of each table row: "| `camera.eye` | …" → "camera.eye".
std::set<std::string> documentedKeys(const std::string& table) {
    std::set<std::string> keys;
    const std::regex row(R"(^\| `([^`]+)` \|)");
    std::istringstream lines(table);
    std::string line;
    while (std::getline(lines, line)) {
        std::smatch m;
        if (std::regex_search(line, m, row)) keys.insert(m[1]);
    }
    return keys;
}

}  // namespace

TEST(SceneDoc, DocumentsExactlyTheKeysTheParserAccepts) {
    const std::string table = docKeyTable();
    ASSERT_FALSE(table.empty()) << "docs/scene-format.md lacks the scene-keys markers";
    const std::set<std::string> documented = documentedKeys(table);
    std::set<std::string> parsed;
    for (const auto& k : sceneKeys()) parsed.insert(k.path);
    for (const auto& k : parsed) EXPECT_TRUE(documented.count(k)) << "undocumented key: " << k;
    for (const auto& k : documented)
        EXPECT_TRUE(parsed.count(k)) << "documented but not parsed: " << k;
}

TEST(SceneDoc, KeyTableMatchesTheCodeRowForRow) {
    // Types, ranges, defaults and meanings too: the table is describeSceneKeys' output.
    const std::string expected = describeSceneKeys(KeyListFormat::Markdown);
    const std::string actual = docKeyTable();
    if (actual != expected) {
        const auto out = dermis::test::scratchDir("SceneDoc.KeyTable") / "scene-keys.md";
        std::ofstream(out) << expected;
        ADD_FAILURE() << "docs/scene-format.md's key table differs from the code; the table the "
                         "code describes is in "
                      << out << " (paste it between the scene-keys markers)";
    }
}

TEST(SceneDoc, EverySetExampleApplies) {
    // The document's example list ("- `--set key=value` — …") must name real keys and
    // valid values.
    const std::regex example(R"(^- `--set '?([^`']+)'?`)");
    const auto plane = nlohmann::json::parse(slurp(kSourceDir / "scenes/test/plane.json"));
    std::istringstream lines(slurp(kSourceDir / "docs/scene-format.md"));
    std::string line;
    int count = 0;
    while (std::getline(lines, line)) {
        std::smatch m;
        if (!std::regex_search(line, m, example)) continue;
        const std::string assignment = m[1];
        ++count;
        EXPECT_EQ(dermis::test::errorOf([&] { parseScene(plane, {}, {assignment}); }), "(no error)")
            << assignment;
    }
    EXPECT_GE(count, 5);
}

TEST(SceneFiles, PlaneTestSceneParses) {
    const Scene s = loadScene(kSourceDir / "scenes/test/plane.json");
    EXPECT_EQ(s.camera.projection, Projection::Orthographic);
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].mesh, "builtin:plane");
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_FLOAT_EQ(s.lights[0].toLight.z, 1.0f);                          // head-on
    EXPECT_TRUE(s.materials.at(s.objects[0].material).albedoMap.empty());  // constant albedo
}

TEST(SceneFiles, HeadSceneParses) {
    const auto assets = dermis::test::findAssetDir("lee-perry-smith/LeePerrySmith.glb");
    if (!assets) GTEST_SKIP() << "Lee Perry-Smith assets not found; set DERMIS_ASSET_PATH";
    AssetPathGuard env(assets->string());
    const Scene s = loadScene(kSourceDir / "scenes/head.json");
    EXPECT_NEAR(s.unitsMm, 18.0, 0.5);  // README §Credits: 8.6 units ≈ 155 mm
    ASSERT_EQ(s.objects.size(), 1u);
    // resolveAsset returns a lexically normal path; the asset folder may be given as
    // "checkout/../shared/assets", so compare the files, not the spellings.
    EXPECT_TRUE(fs::equivalent(fs::path(s.objects[0].mesh),
                               fs::path(*assets) / "lee-perry-smith/LeePerrySmith.glb"))
        << s.objects[0].mesh;
    const MaterialDesc& skin = s.materials.at(s.objects[0].material);
    EXPECT_FALSE(skin.albedoMap.empty());
    EXPECT_FALSE(skin.normalMap.empty());
    EXPECT_FALSE(skin.specularMap.empty());
    EXPECT_EQ(skin.profile.kind, ProfileKind::GpuGems3);
    EXPECT_FLOAT_EQ(skin.mix, 0.5f);
    ASSERT_EQ(skin.specular.lobes.size(), 4u);  // technique §5.4, the talk's four lobes
    EXPECT_FLOAT_EQ(skin.specular.lobes[3].roughness, 0.3f);
    EXPECT_FLOAT_EQ(skin.specular.lobes[3].weight, 0.5f);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_TRUE(s.lights[0].shadow);
    EXPECT_GT(s.lights[0].intensity, s.lights[1].intensity);  // key and fill
    EXPECT_GT(s.lights[0].toLight.y, 0.0f);                   // from above
}

TEST(SceneFiles, OgreSceneParses) {
    const auto assets = dermis::test::findAssetDir("ogre/bs_rest.obj");
    if (!assets) GTEST_SKIP() << "ogre assets not found; set DERMIS_ASSET_PATH";
    AssetPathGuard env(assets->string());
    const Scene s = loadScene(kSourceDir / "scenes/ogre.json");
    // The mesh is 1.056 units wide; 237 mm per unit makes a 250 mm head.
    EXPECT_NEAR(1.056 * s.unitsMm, 250.0, 2.0);
    ASSERT_EQ(s.objects.size(), 1u);
    const MaterialDesc& m = s.materials.at(s.objects[0].material);
    EXPECT_FALSE(m.albedoMap.empty());
    EXPECT_FALSE(m.aoMap.empty());
}

TEST(SceneFiles, ShippedScenesNeedTheirAssets) {
    // Without the assets, the message names the key and how to fix it.
    AssetPathGuard unset(std::nullopt);
    const std::string msg =
        dermis::test::errorOf([&] { loadScene(kSourceDir / "scenes/ogre.json"); });
    EXPECT_NE(msg.find("objects[0].mesh: 'ogre/bs_rest.obj' not found"), std::string::npos) << msg;
    EXPECT_NE(msg.find("set DERMIS_ASSET_PATH"), std::string::npos) << msg;
}
