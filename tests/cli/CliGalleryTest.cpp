// dermis gallery (docs/gallery.md): every panel exists, the page references every image
// and no missing one, the panels that must differ do, equal configurations give equal
// bytes, a recorded command reproduces its panel, two runs write the same bytes, the page
// renders in a real browser, and bad options fail cleanly. One small gallery (128² panels,
// 256² irradiance) is built once for the suite.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli/CliTestUtil.h"
#include "dermis/io/image/ImageFile.h"

namespace dermis::clitest {
namespace {

using dermis::test::runDermis;

constexpr const char* kSmall =
    " --size 128 --set render.irradiance_size=256 --set render.shadow_size=512";

std::map<std::string, std::string> readTree(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file()) files[e.path().filename().string()] = readAll(e.path());
    return files;
}

// One gallery built and read back. gtest_discover_tests runs every TEST in its own process,
// so the checks that share the (half-minute) small gallery are one TEST below.
struct Built {
    fs::path dir, out;
    CommandResult run;
    std::map<std::string, std::string> files;
    nlohmann::json record;
};

Built build(const fs::path& dir, const std::string& args) {
    Built b;
    b.dir = dir;
    b.out = dir / "gallery";
    b.run = runDermis("gallery --out " + q(b.out) + args);
    if (b.run.exitCode == 0) {
        b.files = readTree(b.out);
        b.record = nlohmann::json::parse(b.files["gallery.json"]);
    }
    return b;
}

const nlohmann::json& rowNumber(const Built& b, int n) {
    for (const auto& r : b.record["rows"])
        if (r["number"] == n) return r;
    throw std::runtime_error("row " + std::to_string(n) + " missing");
}

void checkEveryRenderableRowHasItsPanelsAndThePendingOneIsListed(const Built& g) {
    const auto& rows = g.record["rows"];
    ASSERT_EQ(rows.size(), 18u) << "rows 1-16, 18 and 19 render; 17 (bloom) is pending";
    for (const auto& r : rows) {
        SCOPED_TRACE("row " + std::to_string(r["number"].get<int>()));
        ASSERT_GE(r["panels"].size(), 2u);
        for (const auto& p : r["panels"]) {
            const std::string file = p["file"];
            ASSERT_TRUE(g.files.count(file)) << file;
            const Image8 img = io::loadImage8(g.out / file);
            if (r["number"] != 5) {
                EXPECT_EQ(img.width, 128);
                EXPECT_EQ(img.height, 128);
            }
        }
        if (r["number"] != 5) {
            EXPECT_TRUE(g.files.count(r["difference"]["file"]));
        }
    }
    ASSERT_EQ(g.record["pending"].size(), 1u);
    EXPECT_EQ(g.record["pending"][0]["number"], 17);
    EXPECT_NE(g.run.err.find("wrote"), std::string::npos) << trace(g.run);
    EXPECT_NE(g.run.err.find(" s on "), std::string::npos) << "total time printed" << trace(g.run);
    EXPECT_NE(g.run.err.find("39/39"), std::string::npos) << "progress shown" << trace(g.run);
}

void checkPageReferencesEveryImageAndNoMissingOne(const Built& g) {
    const std::string html = g.files.at("index.html");
    std::set<std::string> referenced;
    const std::regex ref(R"re((?:src|href)="([^"#:]+)")re");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), ref);
         it != std::sregex_iterator(); ++it)
        referenced.insert((*it)[1]);
    for (const auto& name : referenced)
        EXPECT_TRUE(g.files.count(name)) << "the page references a missing file: " << name;
    for (const auto& [name, bytes] : g.files)
        if (name.size() > 4 && name.substr(name.size() - 4) == ".png") {
            EXPECT_TRUE(referenced.count(name)) << "an image the page does not show: " << name;
        }
    EXPECT_NE(html.find("not rendered yet"), std::string::npos);
    EXPECT_NE(html.find("bloom"), std::string::npos);
}

// Thresholds are about a third of what llvmpipe measured at this size (docs/gallery.md), so
// a row that stopped changing anything fails, and driver noise does not.
void checkPanelsThatMustDifferDiffer(const Built& g) {
    const std::map<int, double> minChangedPercent = {
        {1, 2.0},  {2, 1.0}, {3, 0.05}, {4, 2.0},  {6, 3.0},   {7, 5.0},  {8, 1.0},   {9, 2.0},
        {10, 0.8}, {11, 10}, {12, 5.0}, {13, 5.0}, {14, 0.08}, {15, 0.4}, {16, 0.003}};
    for (const auto& [row, threshold] : minChangedPercent) {
        const std::string text =
            rowNumber(g, row)["figures"]["pixels changed by more than 2 levels"];
        EXPECT_GT(std::stod(text), threshold) << "row " << row << ": " << text;
    }
    // Figures that carry the row's point.
    const auto& f14 = rowNumber(g, 14)["figures"];
    const std::string gain = f14["mean B - A there, R / G / B (levels)"];
    double red = 0, green = 0, blue = 0;
    ASSERT_EQ(std::sscanf(gain.c_str(), "%lf / %lf / %lf", &red, &green, &blue), 3) << gain;
    EXPECT_GT(red, 10.0 * std::max(1.0, std::max(green, blue)))
        << "the light through the ear is red: " << gain;
    const auto& f12 = rowNumber(g, 12)["figures"];
    double band = 0, inside = 0;
    for (const auto& [k, v] : f12.items()) {
        if (k.find("silhouette") != std::string::npos) band = std::stod(v.get<std::string>());
        if (k.find("inside") != std::string::npos) inside = std::stod(v.get<std::string>());
    }
    EXPECT_GT(band, inside) << "energy conservation acts most at the silhouettes";
    // Row 18: the render is near its reference but not identical to it (64 spp of noise).
    const std::string flip = rowNumber(g, 18)["figures"]["LDR-FLIP of A against B (0: identical)"];
    EXPECT_GT(std::stod(flip), 0.005) << flip;
    EXPECT_LT(std::stod(flip), 0.2) << flip;
    // Row 19: both methods near the one reference, and not the same image.
    const auto& f19 = rowNumber(g, 19)["figures"];
    for (const char* key : {"LDR-FLIP of A against B (0: identical)", "LDR-FLIP of C against B"}) {
        const std::string v = f19[key];
        EXPECT_GT(std::stod(v), 0.005) << key << " " << v;
        EXPECT_LT(std::stod(v), 0.2) << key << " " << v;
    }
    EXPECT_GT(
        std::stod(
            rowNumber(g, 19)["figures"]["pixels changed by more than 2 levels"].get<std::string>()),
        1.0);
    EXPECT_EQ(rowNumber(g, 5)["figures"]["A: 2-term fit, rel. RMS error (green)"], "9.56 %");
    EXPECT_EQ(rowNumber(g, 5)["figures"]["B: 4-term fit, rel. RMS error (green)"], "1.25 %");
}

void checkBaselinePanelsSharedByRowsAreIdentical(const Built& g) {
    EXPECT_TRUE(g.record["equal_configurations_identical"].get<bool>());
    EXPECT_GE(g.record["baseline_renders"].get<int>(), 10);
    for (int row : {1, 2, 3, 4, 6, 7, 8, 11, 12, 13})
        EXPECT_EQ(g.files.at(fmt::format("row{:02d}-b.png", row)), g.files.at("row01-b.png"))
            << row;
    EXPECT_EQ(g.files.at("row09-a.png"), g.files.at("row01-b.png"));
    EXPECT_EQ(g.files.at("row10-c.png"), g.files.at("row01-b.png"));
    EXPECT_EQ(g.files.at("row15-b.png"), g.files.at("row01-b.png"));
    EXPECT_NE(g.files.at("row01-a.png"), g.files.at("row01-b.png"));
}

void checkARecordedCommandReproducesItsPanel(const Built& g) {
    for (int row : {2, 16}) {
        const auto& panel = rowNumber(g, row)["panels"][0];
        std::string command = panel["command"];
        ASSERT_EQ(command.rfind("dermis render ", 0), 0u) << command;
        const std::string file = panel["file"];
        const fs::path out = g.dir / ("again-" + file);
        const size_t at = command.find(" --out " + file);
        ASSERT_NE(at, std::string::npos) << command;
        command.replace(at, 7 + file.size(), " --out " + q(out));
        const auto r = runDermis(command.substr(std::string("dermis ").size()) + " --quiet");
        ASSERT_EQ(r.exitCode, 0) << command << trace(r);
        EXPECT_TRUE(readAll(out) == g.files.at(file)) << "row " << row << ": " << command;
    }
}

void checkTheSameCommandWritesTheSameBytes(const Built& g) {
    const fs::path again = g.dir / "again";
    fs::create_directories(again);
    // The command names its --out on the page, so run it with the same --out, from a copy.
    const fs::path saved = g.dir / "first";
    fs::remove_all(saved);
    fs::rename(g.out, saved);
    const auto r = runDermis("gallery --quiet --out " + q(g.out) + kSmall);
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    const auto second = readTree(g.out);
    fs::remove_all(g.out);
    fs::rename(saved, g.out);
    ASSERT_EQ(second.size(), g.files.size());
    for (const auto& [name, bytes] : g.files) {
        ASSERT_TRUE(second.count(name)) << name;
        EXPECT_TRUE(second.at(name) == bytes) << name << " differs between two runs";
    }
}

// The page in a real browser: headless Chromium loads every image (the page's own check,
// read from the DOM) and its screenshot shows rendered skin, not a blank or broken page.
void checkPageRendersInHeadlessChromium(const Built& g, const char* chromium, int minImages) {
    const std::string flags =
        " --headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run "
        "--user-data-dir=" +
        q(g.dir / "chromium-profile") + " ";
    const std::string url = "file://" + fs::absolute(g.out / "index.html").string();
    const fs::path dom = g.dir / "dom.html", shot = g.dir / "page.png";
    const std::string dump = std::string(chromium) + flags +
                             "--virtual-time-budget=10000 --dump-dom " + q(url) + " > " + q(dom) +
                             " 2>/dev/null";
    ASSERT_EQ(std::system(("timeout 120 " + dump).c_str()), 0) << dump;
    const std::string domText = readAll(dom);
    std::smatch m;
    ASSERT_TRUE(
        std::regex_search(domText, m, std::regex(R"re(data-images-loaded="(\d+)/(\d+)")re")))
        << "the page's load check did not run";
    EXPECT_EQ(m[1], m[2]) << "images that failed to load in the browser";
    EXPECT_GE(std::stoi(m[2]), minImages);

    const std::string capture = std::string(chromium) + flags +
                                "--window-size=1280,1400 --screenshot=" + q(shot) + " " + q(url) +
                                " > /dev/null 2>&1";
    ASSERT_EQ(std::system(("timeout 120 " + capture).c_str()), 0) << capture;
    const Image8 page = io::loadImage8(shot, 3);
    ASSERT_EQ(page.width, 1280);
    // Skin-coloured pixels (red > green > blue, lit) from the first rows' panels, and the
    // page's dark text on its light background.
    size_t skin = 0, text = 0;
    const size_t n = size_t(page.width) * page.height;
    for (size_t i = 0; i < n; ++i) {
        const uint8_t* p = &page.pixels[i * 3];
        if (p[0] > 90 && p[0] > p[1] + 10 && p[1] > p[2]) ++skin;
        if (p[0] < 60 && p[1] < 60 && p[2] < 60) ++text;
    }
    EXPECT_GT(double(skin) / double(n), 0.003) << "no rendered panels visible in " << shot;
    EXPECT_GT(double(text) / double(n), 0.002) << "no text visible in " << shot;
}

std::optional<fs::path> headAssets() {
    return dermis::test::findAssetDir("lee-perry-smith/LeePerrySmith.glb");
}

TEST(CliGallery, SmallGalleryIsCompleteMeasuredReproducibleAndDeterministic) {
    if (!headAssets())
        GTEST_SKIP() << "lee-perry-smith/LeePerrySmith.glb not found on DERMIS_ASSET_PATH";
    const Built g = build(testDir(), kSmall);
    ASSERT_EQ(g.run.exitCode, 0) << trace(g.run);
    {
        SCOPED_TRACE("every panel");
        checkEveryRenderableRowHasItsPanelsAndThePendingOneIsListed(g);
    }
    {
        SCOPED_TRACE("page references");
        checkPageReferencesEveryImageAndNoMissingOne(g);
    }
    {
        SCOPED_TRACE("panels differ");
        checkPanelsThatMustDifferDiffer(g);
    }
    {
        SCOPED_TRACE("shared baseline");
        checkBaselinePanelsSharedByRowsAreIdentical(g);
    }
    {
        SCOPED_TRACE("recorded command");
        checkARecordedCommandReproducesItsPanel(g);
    }
    {
        SCOPED_TRACE("determinism");
        checkTheSameCommandWritesTheSameBytes(g);
    }
}

TEST(CliGallery, PageRendersInHeadlessChromium) {
    if (!headAssets())
        GTEST_SKIP() << "lee-perry-smith/LeePerrySmith.glb not found on DERMIS_ASSET_PATH";
    const char* chromium = nullptr;
    for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
        if (fs::exists(c)) chromium = c;
    if (!chromium) GTEST_SKIP() << "chromium not installed (scripts/setup installs it)";
    const Built g = build(testDir(),
                          " --only 1,14,17 --size 160 --set render.irradiance_size=256 "
                          "--set render.shadow_size=512");
    ASSERT_EQ(g.run.exitCode, 0) << trace(g.run);
    checkPageRendersInHeadlessChromium(g, chromium, 6);
}

TEST(CliGalleryBadInput, OptionsAndScenesAreRefusedWithOneLine) {
    const fs::path dir = testDir();
    writeText(dir / "file.txt", "x");
    writeText(dir / "bad.json", "{ not json");
    expectBadInput(dir, {"unknown row",
                         "gallery --only 20 --out " + q(dir / "g"),
                         "--only 20",
                         {"row 20", "1 to 19"},
                         dir / "g"});
    expectBadInput(dir, {"malformed rows",
                         "gallery --only 3,x --out " + q(dir / "g"),
                         "--only",
                         {"row numbers"},
                         dir / "g"});
    // An empty list used to render every row.
    expectBadInput(dir, {"empty rows",
                         "gallery --only '' --out " + q(dir / "g"),
                         "--only",
                         {"row numbers", "''"},
                         dir / "g"});
    // Found before any rendering (it used to be after, and the message was cut before the
    // reason).
    expectBadInput(dir, {"out name too long",
                         "gallery --out " + q(dir / std::string(300, 'a')),
                         "--out",
                         {"longer than 255 bytes"},
                         {}});
    expectBadInput(dir, {"out is a file",
                         "gallery --out " + q(dir / "file.txt"),
                         "file.txt",
                         {"not a folder"},
                         {}});
    expectBadInput(dir, {"out parent missing",
                         "gallery --out " + q(dir / "no" / "g"),
                         "no/g",
                         {"does not exist"},
                         {}});
    expectBadInput(dir, {"scene not JSON",
                         "gallery --scene " + q(dir / "bad.json") + " --out " + q(dir / "g"),
                         "bad.json",
                         {"json"},
                         dir / "g"});
    writeScene(dir / "plane.json", planeScene());
    expectBadInput(dir, {"bad --set",
                         "gallery --set render.bogus=1 --scene " + q(dir / "plane.json") +
                             " --out " + q(dir / "g"),
                         "render.bogus",
                         {"unknown"},
                         dir / "g"});
}

}  // namespace
}  // namespace dermis::clitest
