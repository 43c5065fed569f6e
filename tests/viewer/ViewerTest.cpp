// `dermis view --script` in a real window under Xvfb (label "viewer"; xvfb-run comes from
// scripts/setup). Each test writes a script, runs the viewer on a tiny scene, and checks
// what it wrote: screenshots against `dermis render` of the scene it saved, the pass
// record of camera-only frames, GL errors and live GL objects over many edited frames.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/TestSupport.h"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

struct Result {
    int exitCode = -1;
    std::string err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

fs::path testDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return dermis::test::scratchDir(std::string("viewer_") + info->name());
}

// Runs `dermis ARGS` under a fresh Xvfb display (xvfb-run -a; the tests hold one CTest
// resource lock, so two never race for a display number).
Result runUnderXvfb(const fs::path& dir, const std::string& args) {
    const fs::path errPath = dir / "stderr.txt";
    const std::string cmd = "cd '" + dir.string() +
                            "' && xvfb-run -a -s '-screen 0 1280x1024x24' '" DERMIS_EXECUTABLE
                            "' " +
                            args + " >/dev/null 2>'" + errPath.string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    Result r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = slurp(errPath);
    return r;
}

Result runDermisIn(const fs::path& dir, const std::string& args) {
    const std::string cmd = "cd '" + dir.string() + "' && '" DERMIS_EXECUTABLE "' " + args +
                            " >/dev/null 2>'" + (dir / "stderr-render.txt").string() +
                            "' </dev/null";
    const int status = std::system(cmd.c_str());
    Result r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = slurp(dir / "stderr-render.txt");
    return r;
}

// builtin:plane under an orthographic camera, lit by one shadowed directional light (so
// the shadow pass runs), with the GPU Gems 3 profile: every pass of the frame, no assets.
json planeScene(int irradianceSize) {
    json s = json::parse(R"({
      "units_mm": 1.0,
      "camera": {"projection": "orthographic", "eye": [0,0,100], "target": [0,0,0], "ortho_height": 120},
      "lights": [{"type": "directional", "to_light": [0.3,0.2,1], "intensity": 1.0, "shadow": true}],
      "objects": [{"mesh": "builtin:plane", "transform": {"scale": 100}, "material": "skin"}],
      "materials": {"skin": {"albedo": [0.8,0.5,0.4], "profile": "gpu-gems-3"}},
      "render": {"shadow_size": 128}
    })");
    s["render"]["irradiance_size"] = irradianceSize;
    return s;
}

void writeJson(const fs::path& p, const json& j) {
    std::ofstream(p) << j.dump(2);
}

json readJson(const fs::path& p) {
    return json::parse(slurp(p));
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

const std::vector<std::string> kUvPasses = {"shadow", "irradiance", "blur chain"};

}  // namespace

// The viewer's screenshot and `dermis render` of the scene the viewer saved are the same
// PNG bytes: the same renderer, the same scene (the viewer parses every edit as a file is
// parsed), the same encoder. Also for a UV-space view, which the viewer renders square.
TEST(Viewer, ScreenshotEqualsRenderOfSavedScene) {
    const fs::path dir = testDir();
    writeJson(dir / "scene.json", planeScene(64));
    writeJson(dir / "script.json", json::parse(R"({"steps": [
        {"set": ["materials.skin.mix=0.7", "render.tonemap=aces"]},
        {"orbit": {"frames": 3, "yaw_deg": 8, "pitch_deg": 4}},
        {"move_light": {"light": 0, "frames": 2, "yaw_deg": 10}},
        {"wait": 1},
        {"screenshot": "shot.png"},
        {"save_scene": "saved.json"},
        {"set": "render.view=blur:2"},
        {"wait": 1},
        {"screenshot": "shot-uv.png"},
        {"save_scene": "saved-uv.json"},
        {"quit": true}]})"));
    const Result v =
        runUnderXvfb(dir, "view scene.json --script script.json --width 80 --height 56");
    ASSERT_EQ(v.exitCode, 0) << v.err;
    // Progress (stderr is a file here: plain lines, the first at the first step of frames).
    EXPECT_NE(v.err.find("dermis view: script step 2/11 steps[1] (orbit): frame 1/3\n"),
              std::string::npos)
        << v.err;

    const json saved = readJson(dir / "saved.json");
    EXPECT_EQ(saved["render"]["width"], 80);
    EXPECT_EQ(saved["render"]["height"], 56);
    EXPECT_NE(saved["camera"]["eye"], json::parse("[0,0,100]")) << "the orbit reached the file";
    ASSERT_EQ(runDermisIn(dir, "render saved.json --out render.png -q").exitCode, 0);
    EXPECT_EQ(slurp(dir / "shot.png"), slurp(dir / "render.png"))
        << "viewer screenshot and dermis render of the saved scene differ (" << dir << ")";

    const json savedUv = readJson(dir / "saved-uv.json");
    EXPECT_EQ(savedUv["render"]["width"], 56) << "UV views render square, fitted";
    EXPECT_EQ(savedUv["render"]["view"], "blur:2");
    ASSERT_EQ(runDermisIn(dir, "render saved-uv.json --out render-uv.png -q").exitCode, 0);
    EXPECT_EQ(slurp(dir / "shot-uv.png"), slurp(dir / "render-uv.png")) << dir;
}

// Orbiting is a view-only change: those frames run the culling's visibility pass,
// composite and output only (the timer's record: the levels already hold every tile the
// view reads), and on llvmpipe they take well under a third of a full frame here
// (UV-space targets 256², screen 64²; the speed-up asked for is 3×). The irradiance LOD is
// off: with it, a 64² screen's full frames shade a small level and the ratio was 3.6 to
// 5.3 on a quiet machine and 2.9 on a loaded CI run (what the skip saves then is too small
// to time reliably, not missing).
TEST(Viewer, CameraOnlyFramesSkipUvPassesAndAreFaster) {
    const fs::path dir = testDir();
    json scene = planeScene(256);
    scene["render"]["lod"] = false;
    writeJson(dir / "scene.json", scene);
    writeJson(dir / "script.json", json::parse(R"({"steps": [
        {"gui": false},
        {"wait": 3},
        {"move_light": {"light": 0, "frames": 8, "yaw_deg": 3}},
        {"orbit": {"frames": 8, "yaw_deg": 3}},
        {"stats": "stats.json"}]})"));
    const Result v =
        runUnderXvfb(dir, "view scene.json --script script.json --width 64 --height 64");
    ASSERT_EQ(v.exitCode, 0) << v.err;
    const json stats = readJson(dir / "stats.json");
    std::vector<double> full, cameraOnly;
    for (const auto& f : stats["frames"]) {
        const auto passes = f["passes"].get<std::vector<std::string>>();
        const std::string step = f["step"];
        if (step.find("(orbit)") != std::string::npos) {
            EXPECT_EQ(passes, (std::vector<std::string>{"visibility", "composite", "output"}))
                << "frame " << f["index"] << " of an orbit";
            cameraOnly.push_back(f["render_ms"]);
        } else if (step.find("(move_light)") != std::string::npos) {
            for (const auto& p : kUvPasses)
                EXPECT_NE(std::find(passes.begin(), passes.end(), p), passes.end())
                    << "a light move must re-run " << p << " (frame " << f["index"] << ")";
            full.push_back(f["render_ms"]);
        }
    }
    ASSERT_EQ(full.size(), 8u);
    ASSERT_EQ(cameraOnly.size(), 8u);
    const double ratio = median(full) / median(cameraOnly);
    std::printf("full frame %.2f ms, camera-only %.2f ms: %.1fx\n", median(full),
                median(cameraOnly), ratio);
    EXPECT_GE(ratio, 3.0) << "full " << median(full) << " ms, camera-only " << median(cameraOnly)
                          << " ms";
}

// 500 frames of orbits, light moves, view switches, profile changes and target
// reallocations: no GL error in the debug log, and the live GL objects after the last block
// equal those after the first (both the wrapper registry and a glIs* sweep, which also sees
// ImGui's objects). Every block ends in the same state, so the counts must match exactly.
TEST(Viewer, ManyEditedFramesNoGlErrorsNoObjectGrowth) {
    const fs::path dir = testDir();
    writeJson(dir / "scene.json", planeScene(64));
    json block = json::parse(R"([
        {"orbit": {"frames": 12, "yaw_deg": 4, "pitch_deg": 1}},
        {"move_light": {"light": 0, "frames": 12, "yaw_deg": 5}},
        {"set": ["render.view=blur:1", "materials.skin.mix=0.3"]},
        {"wait": 3},
        {"set": ["render.view=stretch", "render.irradiance_size=32", "materials.skin.profile=gdc-2007"]},
        {"wait": 3},
        {"set": ["render.view=diffuse", "render.shadow_size=64", "materials.skin.specular.model=blinn-phong"]},
        {"orbit": {"frames": 12, "yaw_deg": -4, "pitch_deg": -1}},
        {"move_light": {"light": 0, "frames": 12, "yaw_deg": -5}},
        {"set": ["render.view=final", "render.irradiance_size=64", "render.shadow_size=128",
                 "materials.skin.profile=gpu-gems-3", "materials.skin.mix=0.5",
                 "materials.skin.specular.model=ksk"]},
        {"wait": 2}])");
    json steps = json::array();
    int frames = 0;
    for (int b = 0; b < 9; ++b) {
        for (const auto& s : block) steps.push_back(s);
        frames += 12 * 4 + 3 + 3 + 2;
        if (b == 0) steps.push_back({{"stats", "first.json"}});
    }
    steps.push_back({{"stats", "last.json"}});
    ASSERT_GE(frames, 500);
    writeJson(dir / "script.json", {{"steps", steps}});
    const Result v =
        runUnderXvfb(dir, "view scene.json --script script.json --width 64 --height 64");
    ASSERT_EQ(v.exitCode, 0) << v.err;
    const json first = readJson(dir / "first.json"), last = readJson(dir / "last.json");
    EXPECT_GE(last["frames"].size(), 500u);
    EXPECT_EQ(last["gl_errors"], 0) << last["gl_error_messages"].dump();
    EXPECT_EQ(first["live_gl_objects"], last["live_gl_objects"]);
    EXPECT_EQ(first["gl_object_sweep"], last["gl_object_sweep"]);
    EXPECT_GT(last["gl_object_sweep"]["total"].get<long>(), 0);
}

// A bad file opened (as if dropped) is reported in the GUI and the stats; the scene keeps
// rendering the same image and the viewer exits 0. FIFOs with a scene's, a mesh's and an
// environment's name are refused without reading them (a read would wait for a writer
// forever, until ctest's timeout fails the test).
TEST(Viewer, BadFileIsReportedAndTheSceneKeepsRendering) {
    const fs::path dir = testDir();
    writeJson(dir / "scene.json", planeScene(64));
    std::ofstream(dir / "broken.glb") << "not a mesh";
    std::ofstream(dir / "broken.json") << "{ \"objects\": 3 }";
    for (const char* fifo : {"fifo.json", "fifo.glb", "fifo.exr"}) {
        fs::remove(dir / fifo);
        ASSERT_EQ(mkfifo((dir / fifo).c_str(), 0600), 0) << fifo;
    }
    writeJson(dir / "script.json", json::parse(R"({"steps": [
        {"wait": 1},
        {"screenshot": "before.png"},
        {"open": "broken.glb"},
        {"open": "broken.json"},
        {"open": "notes.txt"},
        {"open": "fifo.json"},
        {"open": "fifo.glb"},
        {"open": "fifo.exr"},
        {"wait": 2},
        {"screenshot": "after.png"},
        {"stats": "stats.json"}]})"));
    const Result v =
        runUnderXvfb(dir, "view scene.json --script script.json --width 48 --height 48");
    ASSERT_EQ(v.exitCode, 0) << v.err;
    const json stats = readJson(dir / "stats.json");
    ASSERT_EQ(stats["gui_errors"].size(), 6u) << stats["gui_errors"].dump();
    EXPECT_NE(stats["gui_errors"][0].get<std::string>().find("broken.glb"), std::string::npos);
    EXPECT_NE(stats["gui_errors"][1].get<std::string>().find("broken.json"), std::string::npos);
    for (int i = 3; i < 6; ++i) {
        const std::string e = stats["gui_errors"][i].get<std::string>();
        EXPECT_NE(e.find("fifo."), std::string::npos) << e;
        EXPECT_NE(e.find("not a regular file"), std::string::npos) << e;
    }
    EXPECT_EQ(slurp(dir / "before.png"), slurp(dir / "after.png"));
}

// At the default window (1280 × 800) every panel's items fit inside it: no label, button
// or path field passes the panel's right edge (the blur:K buttons wrap, the key names
// have their column, the fit path leaves room for its button).
TEST(Viewer, PanelsFitTheirLabelsAtTheDefaultWindow) {
    const fs::path dir = testDir();
    writeJson(dir / "scene.json", planeScene(64));
    writeJson(dir / "script.json", json::parse(R"({"steps": [
        {"set": "render.irradiance_size=128"},
        {"wait": 2},
        {"stats": "stats.json"}]})"));
    const Result v = runUnderXvfb(dir, "view scene.json --script script.json");
    ASSERT_EQ(v.exitCode, 0) << v.err;
    const json overflow = readJson(dir / "stats.json")["panel_overflow_px"];
    for (const char* panel : {"Scene", "Views", "Timings", "Profile", "Files"}) {
        ASSERT_TRUE(overflow.contains(panel)) << overflow.dump();
        // ImGui clips items at half the window padding (4 px) past the work area: a pixel
        // of rounding is not a cut label (before the fix: Scene 68, Views 130, Timings 48,
        // Profile 31 px).
        EXPECT_LE(overflow[panel].get<double>(), 2.0) << panel << ": " << overflow.dump();
    }
}

// Script errors are setup errors: exit 1 and one line naming the file and the step.
TEST(Viewer, BadScriptFailsWithOneLine) {
    const fs::path dir = testDir();
    writeJson(dir / "scene.json", planeScene(64));
    writeJson(dir / "script.json", json::parse(R"({"steps": [{"wait": 1}, {"spin": 3}]})"));
    const Result v = runUnderXvfb(dir, "view scene.json --script script.json");
    EXPECT_EQ(v.exitCode, 1);
    EXPECT_NE(v.err.find("script.json: steps[1]: unknown step 'spin'"), std::string::npos) << v.err;
    writeJson(dir / "script2.json", json::parse(R"({"steps": [{"set": "materials.skin.mix=3"}]})"));
    const Result s =
        runUnderXvfb(dir, "view scene.json --script script2.json --width 32 --height 32");
    EXPECT_EQ(s.exitCode, 1);
    EXPECT_NE(s.err.find("materials.skin.mix"), std::string::npos) << s.err;
    // Once: the message used to be printed by the GUI's error report and again on exit.
    const auto count = [](const std::string& text, const std::string& what) {
        size_t n = 0;
        for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count(s.err, "must be in [0, 1], got 3"), 1u) << s.err;
}

// A script's set render.width/height resizes the window (docs/viewer.md), and the steps
// after it see the new size; a screenshot's name must say PNG.
TEST(Viewer, ScriptSetOfTheRenderSizeResizesTheWindow) {
    const fs::path dir = testDir();
    writeJson(dir / "scene.json", planeScene(64));
    writeJson(dir / "script.json", json::parse(R"({"steps": [
        {"wait": 1}, {"set": ["render.width=72", "render.height=40"]}, {"wait": 1},
        {"screenshot": "resized.png"}]})"));
    const Result v =
        runUnderXvfb(dir, "view scene.json --script script.json --width 48 --height 48");
    ASSERT_EQ(v.exitCode, 0) << v.err;
    // The PNG's IHDR: width and height, big-endian, at bytes 16 and 20.
    const std::string png = slurp(dir / "resized.png");
    ASSERT_GE(png.size(), 24u);
    auto be32 = [&](size_t at) {
        uint32_t value = 0;
        for (size_t i = 0; i < 4; ++i)
            value = (value << 8) | static_cast<unsigned char>(png[at + i]);
        return value;
    };
    EXPECT_EQ(be32(16), 72u);
    EXPECT_EQ(be32(20), 40u);
}

// Interactive, without a script: the viewer runs (panels, input handling, the file
// watch) until `timeout` stops it (exit 124: it neither crashed nor quit), and reloads the
// scene when its file changes on disk.
TEST(Viewer, InteractiveRunReloadsTheSceneWhenItsFileChanges) {
    const fs::path dir = testDir();
    json scene = planeScene(64);
    writeJson(dir / "scene.json", scene);
    scene["lights"][0]["intensity"] = 2.0;
    writeJson(dir / "changed.json", scene);
    // The change comes 8 s in (the viewer is up within a few seconds even on a loaded CI
    // machine); the watch polls twice a second; timeout ends the run at 20 s.
    const std::string cmd =
        "cd '" + dir.string() +
        "' && xvfb-run -a -s '-screen 0 1280x1024x24' sh -c \"timeout 20 '" DERMIS_EXECUTABLE
        "' view scene.json --width 96 --height 96 & pid=\\$!; sleep 8; cp changed.json "
        "scene.json.new && mv scene.json.new scene.json; wait \\$pid\" >/dev/null "
        "2>stderr.txt </dev/null";
    const int status = std::system(cmd.c_str());
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const std::string err = slurp(dir / "stderr.txt");
    EXPECT_EQ(rc, 124) << err;
    EXPECT_NE(err.find("scene.json changed on disk; reloading"), std::string::npos) << err;
    EXPECT_EQ(err.find("GL error"), std::string::npos) << err;
}
