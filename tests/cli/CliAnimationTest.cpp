// dermis render --time / --frames / --fps and dermis bench --animation, on the
// morph-plane fixture (tests/support/RigFixtures.h): tiny targets, a few frames.
#include "CliTestUtil.h"
#include "support/RigFixtures.h"

using namespace dermis::clitest;
using dermis::test::runDermis;

namespace {
nlohmann::json morphPlaneScene(const fs::path& dir) {
    auto doc = planeScene();
    doc["objects"][0] = {{"mesh", dermis::test::writeMorphPlane(dir / "plane.gltf", 4).string()},
                         {"material", "skin"},
                         {"animation", {{"clip", "stretch"}, {"speed", 1}, {"loop", false}}}};
    return doc;
}
}  // namespace

TEST(CliAnimation, FramesWriteANumberedSequenceWithProgress) {
    const fs::path dir = testDir();
    writeScene(dir / "anim.json", morphPlaneScene(dir));
    const auto r = runDermis("render " + q(dir / "anim.json") +
                             " --frames 3 --fps 4 --time 0.25 --out " + q(dir / "f_%03d.png"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    for (const char* f : {"f_000.png", "f_001.png", "f_002.png"})
        EXPECT_TRUE(fs::exists(dir / f)) << f << trace(r);
    EXPECT_NE(r.err.find("frame 3/3 (t = 0.750 s)"), std::string::npos) << trace(r);
    EXPECT_NE(r.err.find("wrote 3 frames"), std::string::npos) << trace(r);
}

TEST(CliAnimation, SequenceNamesNeedOneFrameNumber) {
    const fs::path dir = testDir();
    writeScene(dir / "anim.json", morphPlaneScene(dir));
    for (const char* name : {"plain.png", "two_%d_%d.png", "bad_%s.png"}) {
        const auto r =
            runDermis("render " + q(dir / "anim.json") + " --frames 2 --out " + q(dir / name));
        EXPECT_NE(r.exitCode, 0) << name << trace(r);
        EXPECT_NE(r.err.find("--out"), std::string::npos) << trace(r);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << trace(r);
    }
}

// A sequence that fails part-way (frame 2's name is taken by a folder) removes the frames
// it wrote (they used to stay behind) and says so, in one line, exit 1.
TEST(CliAnimation, FailedSequenceLeavesNoFramesBehind) {
    const fs::path dir = testDir();
    writeScene(dir / "anim.json", morphPlaneScene(dir));
    fs::create_directories(dir / "f_2.png");
    const auto r = runDermis("render " + q(dir / "anim.json") + " --frames 4 --quiet --out " +
                             q(dir / "f_%d.png"));
    EXPECT_EQ(r.exitCode, 1) << trace(r);
    EXPECT_NE(r.err.find("f_2.png"), std::string::npos) << trace(r);
    EXPECT_NE(r.err.find("the 2 frames written before it were removed"), std::string::npos)
        << trace(r);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << trace(r);
    for (const char* f : {"f_0.png", "f_1.png", "f_3.png"})
        EXPECT_FALSE(fs::exists(dir / f)) << f << trace(r);
    // A frame name past the system's limit is found before the first frame renders.
    const auto longName = runDermis("render " + q(dir / "anim.json") + " --frames 2 --out " +
                                    q(dir / (std::string(260, 'f') + "_%d.png")));
    EXPECT_EQ(longName.exitCode, 1) << trace(longName);
    EXPECT_NE(longName.err.find("longer than 255 bytes"), std::string::npos) << trace(longName);
}

TEST(CliAnimation, BenchOverTheAnimationListsDeformAndStretch) {
    const fs::path dir = testDir();
    writeScene(dir / "anim.json", morphPlaneScene(dir));
    const auto r =
        runDermis("bench " + q(dir / "anim.json") + " --animation --frames 3 --warmup 1");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.out.find("\ndeform "), std::string::npos) << trace(r);
    EXPECT_NE(r.out.find("\nstretch "), std::string::npos) << trace(r);
    EXPECT_NE(r.out.find("1 deforming object"), std::string::npos) << trace(r);
    // A scene without an animation cannot be benched over one.
    writeScene(dir / "plane.json", planeScene());
    const auto bad = runDermis("bench " + q(dir / "plane.json") + " --animation --frames 1");
    EXPECT_NE(bad.exitCode, 0) << trace(bad);
    EXPECT_NE(bad.err.find("no object of the scene plays an animation"), std::string::npos)
        << trace(bad);
}

// The demo scenes: scenes/hand.json renders as shipped; scenes/head-cheeks.json renders
// with the mesh tools/add-cheek-morph.py writes (the tool is the only source of that asset,
// so it runs here, not only by hand), and the cheeks move between t = 0 and t = 1.
TEST(CliAnimation, DemoScenesRenderAndTheCheekMorphToolFeedsItsScene) {
    const auto head = dermis::test::findAssetDir("lee-perry-smith/LeePerrySmith.glb");
    const auto hand = dermis::test::findAssetDir("generic-hand/right.glb");
    if (!head || !hand) GTEST_SKIP() << "the head or hand assets are not on DERMIS_ASSET_PATH";
    if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
    const fs::path dir = testDir();
    const std::string small =
        " --width 48 --height 48 --set render.irradiance_size=128 --set render.shadow_size=256";
    const fs::path src = DERMIS_SOURCE_DIR;
    const auto handRun = runDermis("render " + q(src / "scenes" / "hand.json") + " --out " +
                                   q(dir / "hand.png") + small);
    ASSERT_EQ(handRun.exitCode, 0) << trace(handRun);

    const fs::path assets = dir / "assets";
    fs::create_directories(assets);
    const std::string tool = "python3 " + q(src / "tools" / "add-cheek-morph.py") + " " +
                             q(*head / "lee-perry-smith" / "LeePerrySmith.glb") + " " +
                             q(assets / "lee-perry-smith-puffed.glb") + " > /dev/null";
    ASSERT_EQ(std::system(tool.c_str()), 0) << tool;
    ScopedEnv env("DERMIS_ASSET_PATH", head->string() + ":" + assets.string());
    const std::string scene = q(src / "scenes" / "head-cheeks.json");
    for (const char* t : {"0", "1"}) {
        const auto r = runDermis("render " + scene + " --time " + t + " --out " +
                                 q(dir / (std::string("cheeks-") + t + ".png")) + small);
        ASSERT_EQ(r.exitCode, 0) << t << trace(r);
    }
    EXPECT_NE(readAll(dir / "cheeks-0.png"), readAll(dir / "cheeks-1.png"))
        << "the morph target must change the head";
}
