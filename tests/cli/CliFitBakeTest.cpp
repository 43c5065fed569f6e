// dermis fit and dermis bake ao: happy paths and bad inputs through the executable.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CliTestUtil.h"

using namespace dermis::clitest;
using dermis::test::runDermis;

TEST(CliFit, WritesAProfileASceneAccepts) {
    const auto dir = testDir();
    const auto json = dir / "marble.json";
    const auto plot = dir / "marble.svg";
    const auto r =
        runDermis("fit --preset marble --count 2 --json " + q(json) + " --plot " + q(plot));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("relative RMS error"), std::string::npos) << r.out;
    const auto doc = nlohmann::json::parse(readAll(json));
    ASSERT_TRUE(doc.contains("gaussians"));
    EXPECT_EQ(doc["gaussians"].size(), 2u);
    EXPECT_NE(readAll(plot).find("<svg"), std::string::npos);
    // The written profile drives a render.
    auto scene = planeScene();
    scene["materials"]["skin"]["profile"] = doc;
    writeScene(dir / "scene.json", scene);
    const auto render =
        runDermis("render " + q(dir / "scene.json") + " --out " + q(dir / "out.png") + " -q");
    EXPECT_EQ(render.exitCode, 0) << render.err;
    EXPECT_TRUE(fs::exists(dir / "out.png"));
}

TEST(CliFit, BadParametersAreOneLineErrors) {
    const auto dir = testDir();
    const auto out = dir / "fit.json";
    expectBadInput(dir, {"negative sigma_a",
                         "fit --model dipole --sigma-a -0.1 --sigma-s 1 --json " + q(out),
                         "sigma",
                         {"sigma_a|σa|absorption"},
                         out});
    expectBadInput(dir, {"eta <= 1",
                         "fit --model dipole --sigma-a 0.1 --sigma-s 1 --eta 1.0 --json " + q(out),
                         "eta",
                         {"eta|η"},
                         out});
    expectBadInput(
        dir, {"unknown preset", "fit --preset marbel --json " + q(out), "marbel", {"preset"}, out});
}

TEST(CliBake, BakesAPlaneAndRejectsAMeshWithoutUvs) {
    const auto dir = testDir();
    writeText(dir / "quad.obj",
              "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
              "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n");
    const auto ao = dir / "ao.png";
    const auto r =
        runDermis("bake ao " + q(dir / "quad.obj") + " --size 16 --rays 16 -q --out " + q(ao));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string png = readAll(ao);
    EXPECT_EQ(png.substr(1, 3), "PNG");

    writeText(dir / "nouv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
    const auto out = dir / "nouv-ao.png";
    expectBadInput(dir, {"mesh without UVs",
                         "bake ao " + q(dir / "nouv.obj") + " --size 16 --out " + q(out),
                         "nouv.obj",
                         {"uv|texcoord"},
                         out});
    expectBadInput(dir, {"missing mesh",
                         "bake ao " + q(dir / "missing.obj") + " --size 16 --out " + q(out),
                         "missing.obj",
                         {"not found|no such|cannot"},
                         out});
}
