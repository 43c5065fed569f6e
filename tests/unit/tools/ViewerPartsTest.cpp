// The viewer's parts that need no window: camera moves (what the mouse and the script's
// orbit do) and script parsing.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "dermis/base/Error.h"
#include "dermis/tools/viewer/OrbitCamera.h"
#include "dermis/tools/viewer/ViewerScript.h"

namespace dermis::tools::viewer {
namespace {

TEST(OrbitCamera, OrbitKeepsTargetAndDistance) {
    CameraDesc c;
    c.eye = {0, 0, 10};
    orbit(c, 90.0f, 0.0f);
    EXPECT_NEAR(glm::length(c.eye - c.target), 10.0f, 1e-4f);
    EXPECT_NEAR(std::abs(c.eye.x), 10.0f, 1e-4f) << "a quarter turn about up";
    EXPECT_EQ(c.target, glm::vec3(0.0f));
}

TEST(OrbitCamera, PitchStopsShortOfTheUpAxis) {
    CameraDesc c;
    c.eye = {0, 0, 10};
    for (int i = 0; i < 20; ++i) orbit(c, 0.0f, 30.0f);
    const glm::vec3 dir = glm::normalize(c.eye - c.target);
    EXPECT_LT(std::abs(glm::dot(dir, c.up)), std::cos(glm::radians(0.9f)));
    EXPECT_GT(std::abs(glm::dot(dir, c.up)), std::cos(glm::radians(1.1f)));
}

TEST(OrbitCamera, ZoomAndPan) {
    CameraDesc c;
    c.eye = {0, 0, 10};
    zoom(c, 1.0f);
    EXPECT_NEAR(glm::length(c.eye), 10.0f * std::exp(-0.1f), 1e-4f);
    CameraDesc o;
    o.projection = Projection::Orthographic;
    o.orthoHeight = 100.0f;
    pan(o, 50.0f, 0.0f, 100);  // half the viewport: half the visible height
    EXPECT_NEAR(o.target.x, -50.0f, 1e-3f);
    EXPECT_NEAR(o.eye.x, -50.0f, 1e-3f);
    zoom(o, -1.0f);
    EXPECT_NEAR(o.orthoHeight, 100.0f * std::exp(0.1f), 1e-3f);
}

TEST(OrbitCamera, TurnDirectionStaysUnit) {
    CameraDesc c;
    const glm::vec3 d = turnDirection(c, {0, 0, 1}, 30.0f, 10.0f);
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
    EXPECT_GT(d.x, 0.0f);
}

TEST(ViewerScript, ParsesEveryStep) {
    const auto steps = parseScript(R"({"steps": [
        {"set": "render.view=diffuse"}, {"set": ["a=1", "b=2"]},
        {"orbit": {"frames": 3, "yaw_deg": 2}}, {"move_light": {"light": 1, "pitch_deg": -4}},
        {"wait": 5}, {"screenshot": "a.png"}, {"window_screenshot": "w.png"},
        {"save_scene": "s.json"}, {"stats": "t.json"}, {"open": "m.glb"}, {"gui": false},
        {"vsync": true}, {"quit": true}]})",
                                   "s.json");
    ASSERT_EQ(steps.size(), 13u);
    EXPECT_EQ(steps[1].assignments, (std::vector<std::string>{"a=1", "b=2"}));
    EXPECT_EQ(steps[2].frames, 3);
    EXPECT_FLOAT_EQ(steps[2].yawDeg, 2.0f);
    EXPECT_EQ(steps[3].light, 1);
    EXPECT_EQ(steps[3].frames, 1);
    EXPECT_EQ(steps[4].frames, 5);
    EXPECT_EQ(steps[9].kind, ScriptStep::Kind::Open);
    EXPECT_FALSE(steps[10].flag);
    EXPECT_EQ(steps[2].label, "steps[2] (orbit)");
}

TEST(ViewerScript, RefusesWithTheStepNamed) {
    auto message = [](const std::string& text) {
        try {
            parseScript(text, "s.json");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(R"({"steps": [{"wait": 1}, {"spin": 2}]})"),
              "s.json: steps[1]: unknown step 'spin'");
    EXPECT_EQ(message(R"({"steps": [{"wait": -1}]})"),
              "s.json: steps[0]: frames must be an integer in [0, 1000000]");
    EXPECT_EQ(message(R"({"steps": [{"orbit": {"yaw_deg": 400}}]})"),
              "s.json: steps[0]: yaw_deg must be a number in [-360, 360]");
    EXPECT_EQ(message(R"({"steps": [{"screenshot": 3}]})"),
              "s.json: steps[0]: expected a file name");
    // A .jpg name used to get PNG bytes.
    EXPECT_EQ(message(R"({"steps": [{"wait": 1}, {"screenshot": "shot.jpg"}]})"),
              "s.json: steps[1]: 'shot.jpg': screenshots are written as PNG; name the file .png");
    EXPECT_EQ(message(R"({"steps": [{"window_screenshot": "w"}]})"),
              "s.json: steps[0]: 'w': screenshots are written as PNG; name the file .png");
    EXPECT_EQ(message(R"({"steps": [{"screenshot": "A.PNG"}]})"), "no error");
    EXPECT_EQ(message(R"([1])"), "s.json: expected an object {\"steps\": [...]}");
    EXPECT_NE(message("{"), "no error");
    // A number no double holds is bad JSON of this file, not an internal error.
    EXPECT_EQ(message(R"({"steps": [{"wait": 1e999}]})").rfind("s.json: not valid JSON", 0), 0u)
        << message(R"({"steps": [{"wait": 1e999}]})");
    // 2^32 used to wrap to light 0.
    EXPECT_EQ(message(R"({"steps": [{"move_light": {"light": 4294967296, "yaw_deg": 10}}]})"),
              "s.json: steps[0]: light must be a light's index (an integer in [0, 1024))");
}

TEST(ViewerScript, ReadsOnlyRegularFilesOfDocumentSize) {
    // /dev/zero used to be read without end, a FIFO to block the viewer; a folder was
    // reported as invalid JSON.
    auto message = [](const std::filesystem::path& p) {
        try {
            loadScript(p);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("/dev/zero").find("not a regular file"), std::string::npos)
        << message("/dev/zero");
    const auto dir =
        std::filesystem::temp_directory_path() / ("dermis-script-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    ASSERT_EQ(::mkfifo((dir / "fifo.json").c_str(), 0600), 0);
    EXPECT_NE(message(dir / "fifo.json").find("not a regular file"), std::string::npos)
        << message(dir / "fifo.json");
    EXPECT_NE(message(dir).find("is a folder"), std::string::npos) << message(dir);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dermis::tools::viewer
