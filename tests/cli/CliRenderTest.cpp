// `dermis render` / `dermis bench` / help: the happy paths of the command-line contract
// (README §Commands). Every render is 16×16 with a 32² irradiance and 64² shadow targets.
#include <regex>
#include <sstream>

#include "CliTestUtil.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/physics/Srgb.h"

using namespace dermis::clitest;
using dermis::test::runDermis;

namespace {

struct PngHeader {
    bool signature = false;
    bool ihdr = false;
    uint32_t width = 0, height = 0;
};

uint32_t bigEndian32(const std::string& s, size_t at) {
    return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) |
           (uint32_t(uint8_t(s[at + 2])) << 8) | uint32_t(uint8_t(s[at + 3]));
}

PngHeader readPngHeader(const fs::path& p) {
    const std::string bytes = readAll(p);
    PngHeader h;
    if (bytes.size() < 24) return h;
    h.signature = bytes.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0;
    h.ihdr = bytes.compare(12, 4, "IHDR") == 0;
    h.width = bigEndian32(bytes, 16);
    h.height = bigEndian32(bytes, 20);
    return h;
}

}  // namespace

TEST(CliRender, PngHasSignatureAndRequestedSize) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const fs::path out = dir / "plane.png";
    const auto r = runDermis("render " + q(dir / "plane.json") + " --out " + q(out));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.err.find("wrote"), std::string::npos) << trace(r);
    ASSERT_TRUE(fs::exists(out));
    const PngHeader h = readPngHeader(out);
    EXPECT_TRUE(h.signature) << "not a PNG signature";
    EXPECT_TRUE(h.ihdr) << "first chunk is not IHDR";
    EXPECT_EQ(h.width, 16u);
    EXPECT_EQ(h.height, 16u);
    EXPECT_EQ(listTree(dir), (std::set<std::string>{"plane.json", "plane.png"}))
        << "temporaries left behind";
}

TEST(CliRender, WidthHeightOptionsOverrideTheScene) {
    const fs::path dir = testDir();
    auto doc = planeScene();
    doc["render"]["width"] = 64;
    doc["render"]["height"] = 64;
    writeScene(dir / "plane.json", doc);
    const fs::path out = dir / "small.png";
    const auto r = runDermis("render " + q(dir / "plane.json") + " --out " + q(out) +
                             " --width 12 --height 8 -q");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_EQ(r.err, "") << "-q must print nothing on success";
    const PngHeader h = readPngHeader(out);
    EXPECT_TRUE(h.signature);
    EXPECT_EQ(h.width, 12u);
    EXPECT_EQ(h.height, 8u);
}

TEST(CliRender, ExrHasMagic) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const fs::path out = dir / "plane.exr";
    const auto r = runDermis("render " + q(dir / "plane.json") + " --out " + q(out));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    const std::string bytes = readAll(out);
    ASSERT_GE(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(0, 4), std::string("\x76\x2f\x31\x01", 4))
        << "not an OpenEXR magic number";
    EXPECT_EQ(listTree(dir), (std::set<std::string>{"plane.json", "plane.exr"}))
        << "temporaries left behind";
}

// The intermediate views. blur:2 needs at least three levels: at 32² over a 100 mm plane
// only the widest Gaussian is resolved, so the plane is shrunk to 10 mm (units_mm 0.1),
// which resolves five of the six GPU Gems 3 terms. The plane is uniformly lit, albedo
// (0.6, 0.3, 0.15) with mix 1, so every view has a known, uniform value: the irradiance
// and each blurred level hold E·albedo^mix = albedo, the final image albedo·E, `r` the
// red channel as grey, and `stretch` the mean stretch scaled to 0.18 in red and green.
struct ViewCase {
    const char* view;
    double linear[3];  // expected linear RGB of every pixel
};

class CliView : public ::testing::TestWithParam<ViewCase> {};

TEST_P(CliView, WritesTheSelectedImage) {
    const ViewCase& c = GetParam();
    const fs::path dir = testDir();
    auto doc = planeScene();
    doc["units_mm"] = 0.1;
    doc["materials"]["skin"]["albedo"] = {0.6, 0.3, 0.15};
    doc["materials"]["skin"]["mix"] = 1.0;
    writeScene(dir / "plane.json", doc);
    const fs::path out = dir / "view.png";
    const auto r = runDermis("render " + q(dir / "plane.json") + " --out " + q(out) + " --view " +
                             q(std::string(c.view)));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.err.find(std::string("view ") + c.view), std::string::npos) << trace(r);
    const dermis::Image8 img = dermis::io::loadImage8(out, 3);
    ASSERT_EQ(img.width, 16);
    ASSERT_EQ(img.height, 16);
    // ±2 codes: fp16 targets and the GPU's sRGB encode.
    for (int ch = 0; ch < 3; ++ch) {
        const int expected = dermis::physics::encodeSrgb8(static_cast<float>(c.linear[ch]));
        for (size_t i = 0; i < size_t(img.width) * img.height; ++i)
            ASSERT_NEAR(int(img.pixels[i * 3 + ch]), expected, 2)
                << c.view << " channel " << ch << " pixel " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Views, CliView,
    ::testing::Values(ViewCase{"final", {0.6, 0.3, 0.15}}, ViewCase{"irradiance", {0.6, 0.3, 0.15}},
                      ViewCase{"blur:2", {0.6, 0.3, 0.15}}, ViewCase{"r", {0.6, 0.6, 0.6}},
                      ViewCase{"g", {0.3, 0.3, 0.3}}, ViewCase{"stretch", {0.18, 0.18, 0.0}}),
    [](const ::testing::TestParamInfo<ViewCase>& param) {
        std::string n = param.param.view;
        std::replace(n.begin(), n.end(), ':', '_');
        return n;
    });

// `--view transmission`: a 2 mm slab (builtin:cube) lit only from behind shows, on its
// front face, the light that crossed it (red: the widest terms carry it); with
// render.transmission off the view is refused, naming the key, and nothing is written.
TEST(CliRender, TransmissionViewShowsLightThroughASlab) {
    const fs::path dir = testDir();
    auto doc = planeScene();
    doc["objects"][0]["mesh"] = "builtin:cube";
    doc["objects"][0]["transform"]["scale"] = {100, 100, 2};
    doc["lights"][0]["to_light"] = {0, 0, -1};
    doc["lights"][0]["shadow"] = true;
    doc["lights"][0]["intensity"] = 4.0;
    doc["render"]["irradiance_size"] = 256;
    doc["render"]["shadow_size"] = 512;
    writeScene(dir / "slab.json", doc);
    const fs::path out = dir / "transmission.png";
    auto r =
        runDermis("render " + q(dir / "slab.json") + " --out " + q(out) + " --view transmission");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    const dermis::Image8 img = dermis::io::loadImage8(out, 3);
    const size_t centre = (size_t(img.height / 2) * img.width + img.width / 2) * 3;
    EXPECT_GT(int(img.pixels[centre]), 100);                         // red crosses 2 mm
    EXPECT_GT(int(img.pixels[centre]), 3 * img.pixels[centre + 1]);  // far more than green
    const fs::path refused = dir / "refused.png";
    r = runDermis("render " + q(dir / "slab.json") + " --out " + q(refused) +
                  " --view transmission --set render.transmission=false");
    EXPECT_EQ(r.exitCode, 1) << trace(r);
    EXPECT_NE(r.err.find("'transmission' needs render.transmission true"), std::string::npos)
        << trace(r);
    EXPECT_FALSE(fs::exists(refused));
}

TEST(CliRender, SetOverrideChangesTheOutput) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const fs::path dark = dir / "dark.png", light = dir / "light.png";
    const auto a = runDermis("render " + q(dir / "plane.json") + " --out " + q(dark) +
                             " --set 'materials.skin.albedo=[0.1,0.1,0.1]' -q");
    const auto b = runDermis("render " + q(dir / "plane.json") + " --out " + q(light) +
                             " --set 'materials.skin.albedo=[0.9,0.9,0.9]' -q");
    ASSERT_EQ(a.exitCode, 0) << trace(a);
    ASSERT_EQ(b.exitCode, 0) << trace(b);
    const std::string da = readAll(dark), db = readAll(light);
    ASSERT_FALSE(da.empty());
    ASSERT_FALSE(db.empty());
    EXPECT_NE(da, db) << "--set materials.skin.albedo did not change the image";
}

// The ogre's material is "ogre": a --set of materials.skin.… used to change nothing, silently.
TEST(CliRender, SetOfAMaterialNoObjectUsesIsReported) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const auto r = runDermis("render " + q(dir / "plane.json") + " --out " + q(dir / "a.png") +
                             " --set materials.ogre.mix=1 --set materials.skin.mix=0.25 -q");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_EQ(r.err,
              "dermis: warning: --set materials.ogre.mix=1: no object uses material 'ogre' (the "
              "objects use 'skin')\n");
}

TEST(CliBench, JsonAndTable) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const fs::path json = dir / "bench.json";
    const auto r =
        runDermis("bench " + q(dir / "plane.json") + " --frames 2 --warmup 1 --json " + q(json));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.out.find("total"), std::string::npos) << "no total line in the table" << trace(r);
    EXPECT_NE(r.out.find("pass"), std::string::npos) << "no table header" << trace(r);
    ASSERT_TRUE(fs::exists(json));
    nlohmann::json doc;
    ASSERT_NO_THROW(doc = nlohmann::json::parse(readAll(json))) << readAll(json);
    for (const char* key : {"renderer", "width", "height", "frames", "passes", "total_ms"})
        EXPECT_TRUE(doc.contains(key)) << "bench JSON lacks '" << key << "': " << doc.dump();
    EXPECT_TRUE(doc.value("renderer", nlohmann::json()).is_string());
    EXPECT_EQ(doc.value("width", 0), 16);
    EXPECT_EQ(doc.value("height", 0), 16);
    EXPECT_EQ(doc.value("frames", 0), 2);
    ASSERT_TRUE(doc["passes"].is_array());
    EXPECT_FALSE(doc["passes"].empty());
    for (const auto& p : doc["passes"]) {
        EXPECT_TRUE(p.contains("name") && p["name"].is_string()) << p.dump();
        EXPECT_TRUE(p.contains("ms") && p["ms"].is_number()) << p.dump();
        if (p.contains("ms") && p["ms"].is_number()) {
            EXPECT_GE(p["ms"].get<double>(), 0.0);
        }
        // Every pass of the JSON is a row of the printed table.
        if (p.contains("name") && p["name"].is_string()) {
            EXPECT_NE(r.out.find(p["name"].get<std::string>()), std::string::npos) << p.dump();
        }
    }
    EXPECT_TRUE(doc["total_ms"].is_number());
    EXPECT_EQ(listTree(dir), (std::set<std::string>{"plane.json", "bench.json"}))
        << "temporaries left behind";
}

// --methods: the same scene once per render.method, each with its table and header, then
// the frame totals side by side; the JSON and a --set render.method are refused.
TEST(CliBench, MethodsSideBySide) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const auto r = runDermis("bench " + q(dir / "plane.json") + " --frames 1 --warmup 1 --methods");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.out.find("method texture-space (irradiance"), std::string::npos) << trace(r);
    EXPECT_NE(r.out.find("method pre-integrated (no UV-space targets)"), std::string::npos)
        << trace(r);
    const size_t summary = r.out.find("methods (median frame total; ratio to texture-space):");
    ASSERT_NE(summary, std::string::npos) << trace(r);
    const std::string tail = r.out.substr(summary);
    EXPECT_NE(tail.find("texture-space"), std::string::npos) << tail;
    EXPECT_NE(tail.find("1.00x"), std::string::npos) << tail;
    EXPECT_NE(tail.find("pre-integrated"), std::string::npos) << tail;
    for (const std::string& bad : {std::string(" --methods --json ") + q(dir / "b.json"),
                                   std::string(" --methods --set render.method=pre-integrated")}) {
        const auto refused = runDermis("bench " + q(dir / "plane.json") + bad);
        EXPECT_EQ(refused.exitCode, 1) << trace(refused);
        EXPECT_NE(refused.err.find("--methods"), std::string::npos) << trace(refused);
    }
    EXPECT_EQ(listTree(dir), (std::set<std::string>{"plane.json"})) << "nothing written";
}

// --camera-only: what the viewer's orbiting costs. The UV-space passes of the warm-up are
// reused (the plane's levels hold every tile the turned view reads), so the measured frames
// run only the culling's visibility pass, the composite and the output.
TEST(CliBench, CameraOnlyRunsNoUvSpacePass) {
    const fs::path dir = testDir();
    writeScene(dir / "plane.json", planeScene());
    const fs::path json = dir / "bench.json";
    const auto r = runDermis("bench " + q(dir / "plane.json") +
                             " --frames 2 --warmup 1 --camera-only --json " + q(json));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    nlohmann::json doc;
    ASSERT_NO_THROW(doc = nlohmann::json::parse(readAll(json))) << readAll(json);
    std::set<std::string> passes;
    for (const auto& p : doc["passes"]) passes.insert(p.value("name", ""));
    EXPECT_EQ(passes, (std::set<std::string>{"visibility", "composite", "output"})) << doc.dump();
    EXPECT_EQ(doc.value("camera_only", false), true) << doc.dump();
    // The plan's blur chain is reported even when no measured frame ran it.
    EXPECT_GE(doc.value("blur_levels", 0), 1) << doc.dump();
    EXPECT_GE(doc.value("blur_steps", 0), doc.value("blur_levels", 0)) << doc.dump();
}

// Orbiting the head, the culling's visible set changes now and then and the irradiance
// and blur passes re-run in a frame or two of ten. Their share used to be their median over
// the frames they ran in, so the column added to well over 100 %; a pass now counts 0 ms in
// a frame that reused it, and the shares are of the mean frame: they add to 100 %.
TEST(CliBench, CameraOnlySharesAddToAHundredPercent) {
    const auto assets = dermis::test::findAssetDir("lee-perry-smith/LeePerrySmith.glb");
    if (!assets) GTEST_SKIP() << "lee-perry-smith/LeePerrySmith.glb not found on DERMIS_ASSET_PATH";
    ScopedEnv env("DERMIS_ASSET_PATH", assets->string());
    const auto r = runDermis("bench " + q(fs::path(DERMIS_SOURCE_DIR) / "scenes/head.json") +
                             " --frames 10 --camera-only --width 96 --height 96"
                             " --set render.irradiance_size=256 --set render.shadow_size=256");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    std::istringstream lines(r.out);
    std::string line;
    double sum = 0.0;
    int rows = 0;
    const std::regex row(R"(^\S+( \S+)?\s+[0-9.]+\s+[0-9.]+\s+[0-9.]+\s+([0-9.]+)%)");
    while (std::getline(lines, line)) {
        std::smatch m;
        if (!std::regex_search(line, m, row)) continue;
        sum += std::stod(m[2]);
        ++rows;
    }
    EXPECT_GE(rows, 3) << r.out;
    EXPECT_NEAR(sum, 100.0, 0.5) << r.out;
    // Ten frames: a progress line at each.
    EXPECT_NE(r.err.find("dermis bench: frame 10/10"), std::string::npos) << trace(r);
}

// bench-plot: a line plot described in JSON (what bench/run writes) becomes a PNG.
TEST(CliBenchPlot, WritesThePng) {
    const fs::path dir = testDir();
    writeText(dir / "plot.json", R"({"title": "t", "panels": [
        {"title": "a", "x_label": "x", "y_label": "ms", "log_x": true, "log_y": true,
         "x_ticks": [[262144, "512^2"], [1048576, "1024^2"]],
         "series": [{"name": "blur chain", "points": [[262144, 89.2], [1048576, 431.2]]},
                    {"name": "total", "points": [[262144, 330], [1048576, 864]], "dashed": true}]},
        {"title": "b", "series": [{"name": "one point", "points": [[1, 2]]}]}]})");
    const auto r = runDermis("bench-plot " + q(dir / "plot.json") + " --out " + q(dir / "p.png"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    const dermis::Image8 img = dermis::io::loadImage8(dir / "p.png");
    EXPECT_GT(img.width, 1000);
    EXPECT_GT(img.height, 300);
}

// No SCENE: the built-in default. The asset path is pinned for each case so the expected
// scene does not depend on the environment the suite runs in.
TEST(CliDefaultScene, ProceduralWhenNoAssets) {
    const fs::path dir = testDir();
    fs::create_directories(dir / "no-assets");
    ScopedEnv env("DERMIS_ASSET_PATH", (dir / "no-assets").string());
    const fs::path out = dir / "default.png";
    const auto r = runDermis(
        "render --out " + q(out) +
        " --width 16 --height 16 --set render.irradiance_size=64 --set render.shadow_size=64");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.err.find("procedural"), std::string::npos) << trace(r);
    EXPECT_EQ(r.err.find("head scene"), std::string::npos) << trace(r);
    const PngHeader h = readPngHeader(out);
    EXPECT_TRUE(h.signature);
    EXPECT_EQ(h.width, 16u);
    EXPECT_EQ(h.height, 16u);
}

TEST(CliDefaultScene, HeadWhenAssetsFound) {
    const auto assets = dermis::test::findAssetDir("lee-perry-smith/LeePerrySmith.glb");
    if (!assets) GTEST_SKIP() << "lee-perry-smith/LeePerrySmith.glb not found on DERMIS_ASSET_PATH";
    const fs::path dir = testDir();
    ScopedEnv env("DERMIS_ASSET_PATH", assets->string());
    const fs::path out = dir / "default.png";
    const auto r = runDermis(
        "render --out " + q(out) +
        " --width 16 --height 16 --set render.irradiance_size=64 --set render.shadow_size=64");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.err.find("head"), std::string::npos) << trace(r);
    EXPECT_EQ(r.err.find("procedural"), std::string::npos) << trace(r);
    const PngHeader h = readPngHeader(out);
    EXPECT_TRUE(h.signature);
    EXPECT_EQ(h.width, 16u);
    EXPECT_EQ(h.height, 16u);
}

TEST(CliHelp, RootHelpListsCommandsAndCredits) {
    const auto r = runDermis("--help");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    for (const char* s : {"render", "bench", "fit", "Lee Perry-Smith", "CC BY 3.0"})
        EXPECT_NE(r.out.find(s), std::string::npos)
            << "`dermis --help` lacks '" << s << "'" << trace(r);
}

TEST(CliHelp, RenderHelpListsEveryOption) {
    const auto r = runDermis("render --help");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    for (const char* s : {"--out", "--width", "--height", "--view", "--set", ".png", ".exr"})
        EXPECT_NE(r.out.find(s), std::string::npos)
            << "`dermis render --help` lacks '" << s << "'" << trace(r);
}

TEST(CliHelp, BenchHelpListsEveryOption) {
    const auto r = runDermis("bench --help");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    for (const char* s : {"--frames", "--warmup", "--width", "--height", "--json", "--set"})
        EXPECT_NE(r.out.find(s), std::string::npos)
            << "`dermis bench --help` lacks '" << s << "'" << trace(r);
}

TEST(CliHelp, FitHelpMentionsCount) {
    const auto r = runDermis("fit --help");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.out.find("--count"), std::string::npos) << trace(r);
}

TEST(CliHelp, VersionPrintsAVersion) {
    const auto r = runDermis("--version");
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.out.find_first_of("0123456789"), std::string::npos) << trace(r);
}
