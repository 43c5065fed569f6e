// Hostile scene input (parseSceneText, loadScene, --set), one table: nesting, numbers that
// overflow a double, files that are not regular or too large, assets that are no file, and
// profiles that cannot be renormalised. Each must end in a dermis::Error whose message is
// one line that names the file (or --set) and the key, within its time. Then the scene fuzz
// target's inputs: each parses or ends in a dermis::Error (as in tests/fuzz/FuzzScene.cpp,
// leading "//set key=value" lines are also --set overrides), and --set refuses values that
// are not UTF-8.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/scene/SceneLoader.h"
#include "fuzz/FuzzSupport.h"
#include "hostile/HostileSupport.h"
#include "support/TestSupport.h"
#include "unit/scene/SceneTestSupport.h"

using namespace dermis;
namespace fs = std::filesystem;

using dermis::test::errorOf;
using dermis::test::parseError;
using dermis::test::hostile::expectOneLine;
using dermis::test::hostile::secondsOf;

namespace {

std::string nested(size_t depth) {
    return std::string(depth, '[') + std::string(depth, ']');
}

// One hostile input: `message` runs it and returns its Error's message ("(no error)" if it
// parsed); `expected` is a substring of that message, or all of it with `exact`.
struct SceneRefusal {
    const char* name;  // the test's name
    std::function<std::string()> message;
    const char* expected;
    const char* alsoExpected = "";
    bool exact = false;
    double maxSeconds = 1.0;
    size_t maxChars = 400;
};

class SceneReader : public ::testing::TestWithParam<SceneRefusal> {};

TEST_P(SceneReader, RefusesInOneLineNamingTheKey) {
    const SceneRefusal& r = GetParam();
    std::string m;
    const double s = secondsOf([&] { m = r.message(); });
    expectOneLine(m);
    if (r.exact)
        EXPECT_EQ(m, r.expected);
    else
        EXPECT_NE(m.find(r.expected), std::string::npos) << m.substr(0, 300);
    EXPECT_NE(m.find(r.alsoExpected), std::string::npos) << m.substr(0, 300);
    EXPECT_LT(s, r.maxSeconds);
    EXPECT_LT(m.size(), r.maxChars);
}

// A scene in its own folder whose one key names `asset`, made by `make` (a symlink to a
// device, a folder) beside it.
std::string assetError(const std::string& caseName, const std::string& document,
                       const std::function<void(const fs::path&)>& make) {
    const fs::path dir = dermis::test::scratchDir("SceneReader." + caseName);
    make(dir);
    std::ofstream(dir / "scene.json") << document;
    return errorOf([&] { loadScene(dir / "scene.json"); });
}

INSTANTIATE_TEST_SUITE_P(
    Hostile, SceneReader,
    ::testing::Values(
        // 100,000 levels took 25 s and gigabytes (the duplicate-key finder keeps a path per
        // level) and ended in std::bad_alloc.
        SceneRefusal{"DeepNesting",
                     [] {
                         return errorOf([] {
                             parseSceneText("{\"extras\": " + nested(100000) + "}", "deep.json");
                         });
                     },
                     "deep.json: arrays and objects are nested more than 256 levels deep", "",
                     true},
        SceneRefusal{"DeepSetValue",
                     [] { return parseError("{}", {"materials.skin.albedo=" + nested(60000)}); },
                     "--set: 'materials.skin.albedo=[[[[", "nested more than 256 levels deep",
                     false, 1.0, 300},
        SceneRefusal{"SetNumberThatOverflowsADouble",
                     [] { return parseError("{}", {"units_mm=1e999"}); },
                     "--set: 'units_mm=1e999': units_mm: number '1e999' is out of range (it "
                     "overflows a double, |x| > 1.79769e+308)",
                     "", true},
        SceneRefusal{"SetArrayElementThatOverflowsADouble",
                     [] { return parseError("{}", {"camera.eye=[0,-1e400,1]"}); },
                     "camera.eye: number '-1e400' is out of range"},
        // Not a number at all: still a string, reported by the key's type check.
        SceneRefusal{"SetNumberWithATrailingLetter",
                     [] { return parseError("{}", {"units_mm=1e999x"}); },
                     "units_mm: expected a number, got string"},
        // A megabyte-long number: the parser's message is clipped.
        SceneRefusal{"HugeNumber",
                     [] {
                         const std::string m = errorOf([] {
                             parseSceneText("{\"units_mm\": 1" + std::string(1000000, '0') + "}",
                                            "big.json");
                         });
                         EXPECT_EQ(m.rfind("big.json: not valid JSON", 0), 0u) << m.substr(0, 200);
                         return m;
                     },
                     "big.json: not valid JSON: number overflow"},
        SceneRefusal{"SceneFileThatIsADevice",
                     [] { return errorOf([] { loadScene("/dev/zero"); }); },
                     "/dev/zero: is not a regular file (a device, FIFO or socket)", "", true},
        SceneRefusal{"SceneFileTooLarge",
                     [] {
                         const fs::path big =
                             dermis::test::scratchDir("SceneReader.TooLarge") / "big.json";
                         std::ofstream(big) << "{}";
                         fs::resize_file(big, base::kMaxDocumentFileBytes + 1);  // sparse
                         const std::string m = errorOf([&] { loadScene(big); });
                         EXPECT_EQ(m.rfind(big.string() + ": ", 0), 0u) << m;  // the whole path
                         return m;
                     },
                     "big.json: file is too large (268435457 bytes; the limit is 256 MiB)"},
        // An asset name that exists but is no file is named as what it is, not as missing.
        SceneRefusal{"AssetThatIsADevice",
                     [] {
                         return assetError("Device", R"({"objects": [{"mesh": "zero.glb"}]})",
                                           [](const fs::path& d) {
                                               fs::create_symlink("/dev/zero", d / "zero.glb");
                                           });
                     },
                     "objects[0].mesh: '", "zero.glb' is a device, not a regular file"},
        SceneRefusal{"AssetThatIsAFolder",
                     [] {
                         return assetError(
                             "Folder", R"({"materials": {"skin": {"albedo": "folder.png"}}})",
                             [](const fs::path& d) { fs::create_directory(d / "folder.png"); });
                     },
                     "materials.skin.albedo: '", "folder.png' is a directory, not a regular file"},
        SceneRefusal{
            "ProfileChannelWithOnlyZeroWeights",
            [] {
                return parseError(
                    R"({"materials": {"skin": {"profile": {"gaussians": [{"variance_mm2": 0.1, "weights": [1, 0, 1]}]}}}})");
            },
            "head.json: materials.skin.profile.gaussians: every green weight is 0; each channel "
            "is renormalised to sum 1, so it needs a weight > 0 in some term",
            "", true},
        // Through --set, the override is named.
        SceneRefusal{
            "SetProfileChannelWithOnlyZeroWeights",
            [] {
                return parseError(
                    "{}",
                    {R"(materials.skin.profile={"gaussians":[{"variance_mm2":0.1,"weights":[0,1,1]}]})"});
            },
            "every red weight is 0", "(from --set"}),
    [](const auto& param) { return std::string(param.param.name); });

// The refusals' valid neighbours are not refused for the same reason.
TEST(SceneReaderNeighbours, AreNotRefusedForTheSameReason) {
    // 255 levels are fine for the parser (the key is then unknown, which is another error).
    const std::string msg =
        errorOf([&] { parseSceneText("{\"extras\": " + nested(255) + "}", "ok.json"); });
    EXPECT_EQ(msg.find("nested"), std::string::npos) << msg;
    // A zero weight in one term only is fine.
    EXPECT_EQ(parseError(R"({"materials": {"skin": {"profile": {"gaussians": [
                {"variance_mm2": 0.1, "weights": [1, 0, 1]}, {"variance_mm2": 1, "weights": [0, 1, 0]}]}}}})"),
              "(no error)");
}

}  // namespace

// ---- the scene fuzz target's inputs ----------------------------------------------------

TEST(FuzzRegression, SceneInputsParseOrThrowError) {
    const std::vector<fs::path> inputs = dermis::test::hostile::inputsOf("scene");
    ASSERT_FALSE(inputs.empty());
    // Asset names resolve against an empty folder, as in the fuzz target.
    const fs::path dir = fs::temp_directory_path() / "dermis-fuzz-regression-scene";
    fs::create_directories(dir);
    for (const fs::path& input : inputs) {
        SCOPED_TRACE(input.string());
        const std::string text = dermis::test::hostile::readFile(input);
        const std::vector<std::string> overrides = fuzz::sceneOverrides(text);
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
