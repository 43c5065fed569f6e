// Hostile scene input (parseSceneText, loadScene, --set): nesting, numbers that overflow
// a double, files that are not regular or too large, assets that are no file, and profiles
// that cannot be renormalised. Each is one line that names the file (or --set) and the
// key, and fails fast. Then the scene fuzz target's inputs: each parses or ends in a
// dermis::Error (as in tests/fuzz/FuzzScene.cpp, leading "//set key=value" lines are also
// --set overrides), and --set refuses values that are not UTF-8.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/scene/SceneLoader.h"
#include "hostile/HostileSupport.h"
#include "support/TestSupport.h"
#include "unit/scene/SceneTestSupport.h"

using namespace dermis;
namespace fs = std::filesystem;

using dermis::test::errorOf;
using dermis::test::parseError;
using dermis::test::hostile::secondsOf;

namespace {

std::string nested(size_t depth) {
    return std::string(depth, '[') + std::string(depth, ']');
}

}  // namespace

TEST(SceneHostile, DeepNestingFailsBeforeTheTreeIsBuilt) {
    // 100,000 levels took 25 s and gigabytes (the duplicate-key finder keeps a path per
    // level) and ended in std::bad_alloc.
    const std::string text = "{\"extras\": " + nested(100000) + "}";
    std::string msg;
    const double s = secondsOf([&] { msg = errorOf([&] { parseSceneText(text, "deep.json"); }); });
    EXPECT_EQ(msg, "deep.json: arrays and objects are nested more than 256 levels deep");
    EXPECT_LT(s, 1.0);
    // 256 levels are fine for the parser (the key is then unknown, which is another error).
    msg = errorOf([&] { parseSceneText("{\"extras\": " + nested(255) + "}", "ok.json"); });
    EXPECT_EQ(msg.find("nested"), std::string::npos) << msg;
}

TEST(SceneHostile, DeepSetValueFails) {
    const std::string value = nested(60000);
    const std::string msg = parseError("{}", {"materials.skin.albedo=" + value});
    EXPECT_NE(msg.find("--set: 'materials.skin.albedo=[[[["), std::string::npos)
        << msg.substr(0, 200);
    EXPECT_NE(msg.find("nested more than 256 levels deep"), std::string::npos)
        << msg.substr(0, 200);
    EXPECT_LT(msg.size(), 300u);
}

TEST(SceneHostile, SetNumberThatOverflowsADoubleIsOutOfRange) {
    std::string msg = parseError("{}", {"units_mm=1e999"});
    EXPECT_EQ(msg,
              "--set: 'units_mm=1e999': units_mm: number '1e999' is out of range (it overflows a "
              "double, |x| > 1.79769e+308)");
    msg = parseError("{}", {"camera.eye=[0,-1e400,1]"});
    EXPECT_NE(msg.find("camera.eye: number '-1e400' is out of range"), std::string::npos) << msg;
    // Not a number at all: still a string, reported by the key's type check.
    msg = parseError("{}", {"units_mm=1e999x"});
    EXPECT_NE(msg.find("units_mm: expected a number, got string"), std::string::npos) << msg;
}

TEST(SceneHostile, ParserMessagesAreClipped) {
    const std::string text = "{\"units_mm\": 1" + std::string(1000000, '0') + "}";
    const std::string msg = errorOf([&] { parseSceneText(text, "big.json"); });
    EXPECT_EQ(msg.rfind("big.json: not valid JSON: number overflow", 0), 0u) << msg.substr(0, 200);
    EXPECT_LT(msg.size(), 400u);
}

TEST(SceneHostile, SceneFileMustBeARegularFileOfBoundedSize) {
    std::string msg;
    const double s = secondsOf([&] { msg = errorOf([] { loadScene("/dev/zero"); }); });
    EXPECT_EQ(msg, "/dev/zero: is not a regular file (a device, FIFO or socket)");
    EXPECT_LT(s, 1.0);
    const auto dir = dermis::test::scratchDir("SceneHostile.Size");
    const auto big = dir / "big.json";
    std::ofstream(big) << "{}";
    std::filesystem::resize_file(big, base::kMaxDocumentFileBytes + 1);  // sparse
    msg = errorOf([&] { loadScene(big); });
    EXPECT_EQ(msg, big.string() + ": file is too large (268435457 bytes; the limit is 256 MiB)");
}

// An asset name that exists but is no file (a symlink to a device, a folder) is named as
// what it is, not reported as missing.
TEST(SceneHostile, AssetThatIsNoFileIsNamedAsSuch) {
    const auto dir = dermis::test::scratchDir("SceneHostile.NoFile");
    std::filesystem::create_symlink("/dev/zero", dir / "zero.glb");
    std::filesystem::create_directory(dir / "folder.png");
    std::ofstream(dir / "scene.json") << R"({"objects": [{"mesh": "zero.glb"}]})";
    std::string msg = errorOf([&] { loadScene(dir / "scene.json"); });
    EXPECT_NE(msg.find("objects[0].mesh: '" + (dir / "zero.glb").string() +
                       "' is a device, not a regular file"),
              std::string::npos)
        << msg;
    std::ofstream(dir / "scene.json") << R"({"materials": {"skin": {"albedo": "folder.png"}}})";
    msg = errorOf([&] { loadScene(dir / "scene.json"); });
    EXPECT_NE(msg.find("' is a directory, not a regular file"), std::string::npos) << msg;
}

TEST(SceneHostile, ProfileChannelWithOnlyZeroWeightsIsRefused) {
    const std::string msg = parseError(
        R"({"materials": {"skin": {"profile": {"gaussians": [{"variance_mm2": 0.1, "weights": [1, 0, 1]}]}}}})");
    EXPECT_EQ(
        msg,
        "head.json: materials.skin.profile.gaussians: every green weight is 0; each channel is "
        "renormalised to sum 1, so it needs a weight > 0 in some term");
    // Zero in one term only is fine.
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"profile": {"gaussians": [
                {"variance_mm2": 0.1, "weights": [1, 0, 1]}, {"variance_mm2": 1, "weights": [0, 1, 0]}]}}}})"),
              "(no error)");
    // Through --set, the override is named.
    const std::string set = parseError(
        "{}", {R"(materials.skin.profile={"gaussians":[{"variance_mm2":0.1,"weights":[0,1,1]}]})"});
    EXPECT_NE(set.find("every red weight is 0"), std::string::npos) << set;
    EXPECT_NE(set.find("(from --set"), std::string::npos) << set;
}

// ---- the scene fuzz target's inputs ----------------------------------------------------

TEST(FuzzRegression, SceneInputsParseOrThrowError) {
    const fs::path fuzzDir = fs::path(DERMIS_SOURCE_DIR) / "tests" / "fuzz";
    std::vector<fs::path> inputs;
    for (const char* folder : {"corpus", "regressions"}) {
        const fs::path dir = fuzzDir / folder / "scene";
        if (!fs::is_directory(dir)) continue;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file()) inputs.push_back(e.path());
    }
    std::sort(inputs.begin(), inputs.end());
    ASSERT_FALSE(inputs.empty());
    // Asset names resolve against an empty folder, as in the fuzz target.
    const fs::path dir = fs::temp_directory_path() / "dermis-fuzz-regression-scene";
    fs::create_directories(dir);
    for (const fs::path& input : inputs) {
        SCOPED_TRACE(input.string());
        std::ifstream in(input, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        const std::string text = ss.str();
        std::vector<std::string> overrides;
        size_t pos = 0;
        while (text.compare(pos, 6, "//set ") == 0 && overrides.size() < 16) {
            const size_t end = text.find('\n', pos);
            const size_t stop = end == std::string::npos ? text.size() : end;
            overrides.push_back(text.substr(pos + 6, stop - pos - 6));
            if (end == std::string::npos) break;
            pos = end + 1;
        }
        try {
            const Scene scene = parseSceneText(text, dir / "scene.json", overrides);
            (void)sceneToJson(scene).dump();
        } catch (const Error&) {
        }
    }
    fs::remove_all(dir);
}

// tests/fuzz/regressions/scene/set-invalid-utf8.json: a --set value that is not UTF-8 was
// taken as a string, so the scene parsed and sceneToJson(scene).dump() threw
// nlohmann's type_error 316. It is refused where it comes in, as a scene file's would be.
TEST(FuzzRegression, SetRefusesInvalidUtf8) {
    nlohmann::json doc = nlohmann::json::object();
    for (const std::string bad :
         {"objects.0.mesh=builtin:pl\x99il\x93", "render.view=\xc3", "a\xff=1", "x=\xed\xa0\x80",
          "x=\xc0\xaf", "x=\xf4\x90\x80\x80"}) {
        SCOPED_TRACE(bad);
        try {
            applyOverride(doc, bad, "--set");
            ADD_FAILURE() << "accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("not valid UTF-8"), std::string::npos) << e.what();
        }
    }
    // Valid UTF-8 is still taken as text.
    applyOverride(doc, "materials.h\xc3\xa9.profile=n\xe2\x82\xacne", "--set");
    EXPECT_EQ(doc["materials"]["h\xc3\xa9"]["profile"], "n\xe2\x82\xacne");
}
