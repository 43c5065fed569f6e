// The scene fuzz target's inputs as unit tests (docs/architecture.md §Tests, "Fuzzing"):
// every seed in tests/fuzz/corpus/scene/ and every input the fuzzer once crashed on, kept
// in tests/fuzz/regressions/scene/, must parse or end in a dermis::Error. As in
// tests/fuzz/FuzzScene.cpp, leading "//set key=value" lines are also --set overrides.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/scene/SceneLoader.h"

using namespace dermis;
namespace fs = std::filesystem;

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
