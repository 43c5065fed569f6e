// `dermis reference`: the same units as `dermis render` (a plane reads the same in both),
// the same bytes whatever --threads, a second estimate for the noise floor that `dermis
// compare --noise-floor` reports, and its refusals (docs/reference.md).
#include <sys/wait.h>

#include <array>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "CliTestUtil.h"
#include "dermis/io/image/ImageFile.h"

using namespace dermis::clitest;
using dermis::test::runDermis;

namespace {

double meanRed(const fs::path& exr) {
    const dermis::ImageF im = dermis::io::loadImageF(exr);
    double s = 0.0;
    for (size_t i = 0; i < size_t(im.width) * size_t(im.height); ++i)
        s += im.pixels[i * size_t(im.channels)];
    return s / double(size_t(im.width) * size_t(im.height));
}

}  // namespace

// The suite's plane (albedo 0.5, irradiance 1, profile gpu-gems-3, 100 mm wide): render
// reads 0.5 and so must the reference, within its noise at 128 spp (about 1 %).
TEST(CliReference, PlaneReadsWhatRenderReads) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    auto r = runDermis("reference " + q(dir / "plane.json") + " --out " + q(dir / "ref.exr") +
                       " --spp 128 -q");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_TRUE(r.err.empty()) << trace(r);
    r = runDermis("render " + q(dir / "plane.json") + " --out " + q(dir / "gpu.exr") + " -q");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    const double reference = meanRed(dir / "ref.exr"), rendered = meanRed(dir / "gpu.exr");
    EXPECT_NEAR(rendered, 0.5, 0.01);
    EXPECT_NEAR(reference, rendered, 0.03 * rendered);
}

// What users bring: the head scan with its maps, normal map, AO and four KSK lobes, and a
// real HDR environment turned 90° on a sphere. The reference's channel means must stay within
// a few per cent of render's (measured at 128²: 2 % on the head; 0.7 % on the sphere), so a
// map decoded, posed, rotated or scaled differently from the renderer fails.
TEST(CliReference, RealAssetsReadWhatRenderReads) {
    if (!dermis::test::findAssetDir("lee-perry-smith/LeePerrySmith.glb") ||
        !dermis::test::findAssetDir("hdri/studio_small_03_1k.hdr"))
        GTEST_SKIP() << "the head or the studio HDR is not on DERMIS_ASSET_PATH";
    const fs::path dir = testDir();
    auto means = [](const fs::path& exr) {
        const dermis::ImageF im = dermis::io::loadImageF(exr);
        std::array<double, 3> m{0, 0, 0};
        for (size_t i = 0; i < size_t(im.width) * size_t(im.height); ++i)
            for (size_t c = 0; c < 3; ++c) m[c] += im.pixels[i * size_t(im.channels) + c];
        for (double& v : m) v /= double(size_t(im.width) * size_t(im.height));
        return m;
    };
    auto run = [&](const std::string& scene, const std::string& name, double tolerance) {
        SCOPED_TRACE(name);
        auto r = runDermis("reference " + scene + " --out " + q(dir / (name + "-ref.exr")) +
                           " --spp 16 -q");
        ASSERT_EQ(r.exitCode, 0) << trace(r);
        r = runDermis("render " + scene + " --out " + q(dir / (name + "-gpu.exr")) + " -q");
        ASSERT_EQ(r.exitCode, 0) << trace(r);
        const auto ref = means(dir / (name + "-ref.exr")), gpu = means(dir / (name + "-gpu.exr"));
        for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(ref[c], gpu[c], tolerance * gpu[c]) << c;
    };
    run("--width 96 --height 96", "head", 0.05);
    nlohmann::json sphere = nlohmann::json::parse(R"({
      "units_mm": 1.0,
      "camera": {"projection": "orthographic", "eye": [0, 0, 10], "target": [0, 0, 0], "ortho_height": 2.5},
      "lights": [],
      "environment": "hdri/studio_small_03_1k.hdr", "environment_rotation_deg": 90,
      "objects": [{"mesh": "builtin:sphere", "material": "white"}],
      "materials": {"white": {"albedo": [1, 1, 1], "profile": "none", "specular": {"model": "none"}}},
      "render": {"width": 48, "height": 48}
    })");
    writeScene(dir / "sphere.json", sphere);
    run(q(dir / "sphere.json"), "sphere", 0.03);
}

TEST(CliReference, SameBytesWhateverTheThreadsAndASecondEstimateForTheFloor) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const std::string base = "reference " + q(dir / "plane.json") + " --spp 8 -q";
    auto r = runDermis(base + " --threads 1 --out " + q(dir / "one.exr"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    r = runDermis(base + " --threads 3 --out " + q(dir / "three.exr") + " --second " +
                  q(dir / "second.exr"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_EQ(readAll(dir / "one.exr"), readAll(dir / "three.exr"));
    EXPECT_NE(readAll(dir / "one.exr"), readAll(dir / "second.exr"));
    // The noise floor: compare scores the reference against its second estimate too.
    r = runDermis("compare " + q(dir / "one.exr") + " " + q(dir / "one.exr") + " --noise-floor " +
                  q(dir / "second.exr") + " --json");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["flip"].get<double>(), 0.0);
    EXPECT_GT(j["noise_floor"]["flip"].get<double>(), 0.0);
    EXPECT_GT(j["noise_floor"]["rel_mse"].get<double>(), 0.0);
    r = runDermis("compare " + q(dir / "one.exr") + " " + q(dir / "three.exr") + " --noise-floor " +
                  q(dir / "second.exr"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.out.find("(noise floor "), std::string::npos) << trace(r);
}

// --view as render's: the plane has no specular, so diffuse is the final image to the byte,
// specular is black, and g is the green channel as grey.
TEST(CliReference, ViewsSplitTheImage) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const std::string base = "reference " + q(dir / "plane.json") + " --spp 4 -q";
    for (const char* view : {"final", "diffuse", "specular", "g"}) {
        const auto r =
            runDermis(base + " --view " + view + " --out " + q(dir / (std::string(view) + ".exr")));
        ASSERT_EQ(r.exitCode, 0) << view << trace(r);
    }
    EXPECT_EQ(readAll(dir / "final.exr"), readAll(dir / "diffuse.exr"));
    const dermis::ImageF specular = dermis::io::loadImageF(dir / "specular.exr");
    const dermis::ImageF final = dermis::io::loadImageF(dir / "final.exr");
    const dermis::ImageF green = dermis::io::loadImageF(dir / "g.exr");
    for (size_t i = 0; i < specular.pixels.size(); i += 4) {
        EXPECT_EQ(specular.pixels[i + 1], 0.0f);
        EXPECT_EQ(green.pixels[i], final.pixels[i + 1]);
        EXPECT_EQ(green.pixels[i + 2], final.pixels[i + 1]);
    }
}

// Volume mode on a closed sphere: a material without a medium walks skin1 and says so;
// one given by --set is walked without a word; the image is the same whatever --threads;
// normalised (the albedo is the colour) reads the albedo on the lit cap, within noise, while
// absolute keeps the medium's own, darker reflectance.
TEST(CliReference, VolumeModeWalksTheMediumOfAClosedMesh) {
    const fs::path dir = testDir();
    nlohmann::json scene = planeScene();
    scene["objects"][0]["mesh"] = "builtin:sphere";
    scene["objects"][0]["transform"]["scale"] = 200;  // radius 200 mm: flat to skin1
    scene["camera"]["ortho_height"] = 40;
    scene["camera"]["eye"] = {0, 0, 1000};
    writeScene(dir / "sphere.json", scene);
    const std::string base = "reference " + q(dir / "sphere.json") + " --mode volume --spp 64";
    auto r = runDermis(base + " --threads 1 --out " + q(dir / "one.exr"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.err.find("materials.skin has no medium; walking skin1"), std::string::npos)
        << trace(r);
    r = runDermis(base + " --threads 2 -q --out " + q(dir / "two.exr"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_TRUE(r.err.empty()) << trace(r);
    EXPECT_EQ(readAll(dir / "one.exr"), readAll(dir / "two.exr"));
    EXPECT_NEAR(meanRed(dir / "one.exr"), 0.5, 0.03);

    r = runDermis(base + " --medium-albedo absolute --set materials.skin.medium=\"skin1\" --out " +
                  q(dir / "absolute.exr"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_EQ(r.err.find("has no medium"), std::string::npos) << trace(r);
    // skin1's red reflectance is about 0.46 (docs/reference.md), under the albedo's 0.5.
    EXPECT_NEAR(meanRed(dir / "absolute.exr"), 0.5 * 0.46, 0.03);
}

TEST(CliReference, RefusesInOneLine) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const std::string scene = "reference " + q(dir / "plane.json");
    expectBadInput(dir, {"png output",
                         scene + " --out " + q(dir / "ref.png"),
                         "ref.png",
                         {".exr"},
                         dir / "ref.png"});
    expectBadInput(dir, {"open mesh in volume mode",
                         scene + " --mode volume --out " + q(dir / "v.exr"),
                         "plane.json",
                         {"not closed", "volume walk needs a closed surface"},
                         dir / "v.exr"});
    expectBadInput(dir,
                   {"medium albedo",
                    scene + " --mode volume --medium-albedo relative --out " + q(dir / "m.exr"),
                    "--medium-albedo",
                    {"normalised or absolute"},
                    dir / "m.exr"});
    expectBadInput(dir, {"layered medium",
                         scene + " --mode volume --set materials.skin.medium=\"skin3\" --out " +
                             q(dir / "l.exr"),
                         "materials.skin.medium",
                         {"layered"},
                         dir / "l.exr"});
    expectBadInput(dir, {"unknown mode",
                         scene + " --mode fast --out " + q(dir / "f.exr"),
                         "--mode",
                         {"profile or volume"},
                         dir / "f.exr"});
    expectBadInput(dir, {"texture view",
                         scene + " --view stretch --out " + q(dir / "t.exr"),
                         "plane.json",
                         {"stretch", "final, diffuse"},
                         dir / "t.exr"});
    expectBadInput(dir, {"seed",
                         scene + " --seed -3 --out " + q(dir / "s.exr"),
                         "--seed",
                         {"integer"},
                         dir / "s.exr"});
    expectBadInput(dir, {"second is out",
                         scene + " --out " + q(dir / "a.exr") + " --second " + q(dir / "a.exr"),
                         "a.exr",
                         {"two files"},
                         dir / "a.exr"});
    expectBadInput(dir, {"missing scene",
                         "reference " + q(dir / "none.json") + " --out " + q(dir / "n.exr"),
                         "none.json",
                         {"not found|no such|cannot"},
                         dir / "n.exr"});
    expectBadInput(dir, {"missing folder",
                         scene + " --out " + q(dir / "no-folder" / "x.exr"),
                         "no-folder",
                         {"does not exist"},
                         {}});
    writeText(dir / "notes.txt", "x");
    dermis::io::writeExr(dir / "a.exr", dermis::ImageF{4, 4, 3, std::vector<float>(48, 1.0f)});
    expectBadInput(dir, {"noise floor kind",
                         "compare " + q(dir / "a.exr") + " " + q(dir / "a.exr") +
                             " --noise-floor " + q(dir / "notes.txt"),
                         "notes.txt",
                         {".png", ".exr"},
                         {}});
}

// Ctrl-C: the render stops within a row of pixels, says so, exits 130 and writes nothing.
TEST(CliReference, InterruptWritesNothing) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const std::string command = "timeout --preserve-status -s INT 2 " +
                                q(std::string(DERMIS_EXECUTABLE)) + " reference " +
                                q(dir / "plane.json") + " --spp 1000000 --out " +
                                q(dir / "ref.exr") + " 2>" + q(dir / "err.txt");
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    EXPECT_NE(readAll(dir / "err.txt").find("interrupted; nothing written"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "ref.exr"));
}
