// Determinism: the same input gives the same bytes. Two processes render the
// same scene to identical PNG and EXR files; `bake ao` writes the same map with 1 and 2
// threads; `fit` writes the same terms twice.
#include "CliTestUtil.h"

using namespace dermis::clitest;
using dermis::test::runDermis;

TEST(CliDeterminism, TwoProcessesRenderTheSameBytes) {
    const fs::path dir = testDir();
    auto doc = planeScene();
    doc["lights"][0]["shadow"] = true;
    doc["lights"][0]["to_light"] = {0.3, 0.4, 1.0};
    doc["materials"]["skin"]["specular"] = {{"model", "ksk"}};
    writeScene(dir / "plane.json", doc);
    for (const char* ext : {".png", ".exr"}) {
        const fs::path a = dir / (std::string("a") + ext), b = dir / (std::string("b") + ext);
        ASSERT_EQ(runDermis("render " + q(dir / "plane.json") + " -q --out " + q(a)).exitCode, 0);
        ASSERT_EQ(runDermis("render " + q(dir / "plane.json") + " -q --out " + q(b)).exitCode, 0);
        const std::string bytesA = readAll(a), bytesB = readAll(b);
        EXPECT_FALSE(bytesA.empty());
        EXPECT_TRUE(bytesA == bytesB) << ext << " files differ between two runs";
    }
}

TEST(CliDeterminism, BakeAoIsTheSameWithOneAndTwoThreads) {
    const fs::path dir = testDir();
    // A bent quad strip, so rays are occluded and the map is not uniform.
    writeText(
        dir / "fold.obj",
        "v -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nv 1 -1 1\nv 1 1 1\n"
        "vt 0 0\nvt 0.5 0\nvt 0.5 1\nvt 0 1\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
        "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\nf 2/2/1 5/5/1 6/6/1\nf 2/2/1 6/6/1 3/3/1\n");
    const fs::path one = dir / "one.png", two = dir / "two.png";
    const std::string bake =
        "bake ao " + q(dir / "fold.obj") + " --size 32 --rays 32 -q --threads ";
    ASSERT_EQ(runDermis(bake + "1 --out " + q(one)).exitCode, 0);
    ASSERT_EQ(runDermis(bake + "2 --out " + q(two)).exitCode, 0);
    EXPECT_TRUE(readAll(one) == readAll(two)) << "the AO map depends on the thread count";
}

TEST(CliDeterminism, FitWritesTheSameTermsTwice) {
    const fs::path dir = testDir();
    const fs::path a = dir / "a.json", b = dir / "b.json";
    ASSERT_EQ(runDermis("fit --preset marble --count 3 -q --json " + q(a)).exitCode, 0);
    ASSERT_EQ(runDermis("fit --preset marble --count 3 -q --json " + q(b)).exitCode, 0);
    EXPECT_FALSE(readAll(a).empty());
    EXPECT_TRUE(readAll(a) == readAll(b));
}
