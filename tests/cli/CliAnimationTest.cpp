// dermis render --time / --frames / --fps and dermis bench --animation (issue 12), on the
// morph-plane fixture (tests/support/RigFixtures.h): tiny targets, a few frames.
#include "CliTestUtil.h"
#include "support/RigFixtures.h"

using namespace dermis::clitest;
using dermis::test::runDermis;

namespace {
std::string trace(const dermis::test::CommandResult& r) {
    return "\n--- stdout:\n" + r.out + "\n--- stderr:\n" + r.err;
}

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
