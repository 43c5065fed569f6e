// GL hygiene over whole frames: a full render raises no GL error or high/medium debug
// message for any shipped scene and view, and a renderer that re-renders and re-sets
// scenes keeps a constant number of live GL objects and constant host memory.

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "dermis/base/Error.h"
#include "dermis/gl/DebugSink.h"
#include "dermis/gl/Object.h"
#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using GlHygiene = GpuTest;

namespace {

// KHR_debug messages of high or medium severity (errors, undefined behaviour, serious
// performance problems), collected while a DebugCounter lives.
class DebugCounter {
public:
    // gl::DebugSink (the one KHR_debug callback) with every message enabled; this listener
    // keeps those of high or medium severity.
    DebugCounter()
        : mSink([this](const gl::DebugMessage& m) {
              if (m.severity != GL_DEBUG_SEVERITY_HIGH && m.severity != GL_DEBUG_SEVERITY_MEDIUM)
                  return;
              mMessages.push_back(fmt::format("type 0x{:x}: {}", m.type, m.text));
          }) {
        glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    }
    DebugCounter(const DebugCounter&) = delete;
    DebugCounter& operator=(const DebugCounter&) = delete;
    const std::vector<std::string>& messages() const { return mMessages; }
    void clear() { mMessages.clear(); }

private:
    std::vector<std::string> mMessages;
    gl::DebugSink mSink;  // after mMessages: destroyed first, while the listener's target lives
};

// Every scene file in scenes/ (not the profile fits beside them).
std::vector<std::filesystem::path> shippedScenes() {
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(
             std::filesystem::path(DERMIS_SOURCE_DIR) / "scenes"))
        if (e.path().extension() == ".json") {
            std::ifstream in(e.path());
            const auto doc = nlohmann::json::parse(in, nullptr, false, true);
            if (doc.is_object() && doc.contains("objects")) out.push_back(e.path());
        }
    std::sort(out.begin(), out.end());
    return out;
}

long residentKiB() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

}  // namespace

TEST_F(GlHygiene, DebugCounterSeesErrors) {
    // The counter itself can fail: an invalid enum is reported as a high-severity error.
    DebugCounter counter;
    glEnable(GL_INVALID_ENUM);
    EXPECT_GE(counter.messages().size(), 1u);
    glGetError();
}

TEST_F(GlHygiene, EveryShippedSceneAndViewRendersWithoutGlErrors) {
    const std::vector<std::string> small = {"render.width=48", "render.height=48",
                                            "render.irradiance_size=128", "render.shadow_size=256"};
    std::set<std::string> rendered, skipped;
    DebugCounter counter;
    for (const auto& file : shippedScenes()) {
        Scene scene;
        try {
            scene = loadScene(file, small);
        } catch (const Error& e) {
            // Only missing demo assets may stop a shipped scene from loading.
            ASSERT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
            skipped.insert(file.filename().string());
            continue;
        }
        Renderer r(scene, library());
        std::vector<std::string> views = {"final", "diffuse", "specular", "r", "g", "b"};
        const bool shadowed = std::any_of(scene.lights.begin(), scene.lights.end(),
                                          [](const LightDesc& l) { return l.shadow; });
        if (scene.render.transmission && shadowed)
            views.insert(views.end(), {"transmission", "thickness"});
        if (const UvTargets* uv = r.uvTargets(0)) {
            views.insert(views.end(), {"irradiance", "stretch"});
            for (int k = 1; k < uv->plan.levelCount(); ++k)
                views.push_back("blur:" + std::to_string(k));
        }
        // Each view of texture space, then the views pre-integrated has (none of UV space,
        // no transmission).
        std::vector<std::pair<RenderMethod, std::string>> runs;
        for (const auto& view : views) runs.emplace_back(RenderMethod::TextureSpace, view);
        for (const char* view : {"final", "diffuse", "specular"})
            runs.emplace_back(RenderMethod::PreIntegrated, view);
        for (const auto& [method, view] : runs) {
            Scene s = scene;
            s.render.method = method;
            s.render.view = view;
            const std::string what =
                fmt::format("{} {} {}", file.filename().string(), renderMethodName(method), view);
            r.setScene(s);
            r.render();
            (void)r.readOutput8();
            EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << what;
            for (const auto& m : counter.messages()) ADD_FAILURE() << what << ": " << m;
            counter.clear();
            rendered.insert(what);
        }
    }
    std::printf("[ measure  ] %zu scene/view renders without GL errors; skipped (no assets): %zu\n",
                rendered.size(), skipped.size());
    EXPECT_FALSE(rendered.empty());
}

TEST_F(GlHygiene, RepeatedRenderAndSetSceneLeakNothing) {
    auto doc = test::flatPlaneScene(16, 32);
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    doc["lights"][0]["shadow"] = true;
    const Scene base = parseScene(doc, {});
    Renderer r(base, library());
    // Each edit takes another path through setScene: per frame, screen targets, UV
    // targets and stretch chains, a full re-upload.
    auto edited = [&](int i) {
        nlohmann::json d = doc;
        d["lights"][0]["intensity"] = 1.0 + 0.01 * i;
        if (i % 5 == 1) d["render"]["width"] = 24;
        if (i % 5 == 2) d["render"]["irradiance_size"] = 64;
        if (i % 5 == 3) d["materials"]["skin"]["profile"] = "gdc-2007";
        if (i % 5 == 4) d["materials"]["skin"]["albedo"] = {0.3, 0.5, 0.7};
        if (i % 10 == 5) d["render"]["method"] = "pre-integrated";
        return parseScene(d, {});
    };
    long objectsAfterWarmup = 0, kibAfterWarmup = 0;
    for (int i = 0; i < 200; ++i) {
        r.setScene(edited(i));
        r.render();
        if (i == 19) {
            objectsAfterWarmup = gl::liveObjectCount();
            kibAfterWarmup = residentKiB();
        }
        if (i >= 20 && i % 5 == 4) {
            ASSERT_EQ(gl::liveObjectCount(), objectsAfterWarmup) << "iteration " << i;
        }
    }
    const long growthKiB = residentKiB() - kibAfterWarmup;
    std::printf(
        "[ measure  ] 200 setScene + render: %ld live GL objects throughout, host memory %+ld KiB "
        "after "
        "the warm-up\n",
        objectsAfterWarmup, growthKiB);
    EXPECT_GT(objectsAfterWarmup, 0);
    EXPECT_LT(growthKiB, 16 * 1024)
        << "host memory grew by " << growthKiB << " KiB over 180 iterations";
}
