// The viewer's diagnostics: GL debug-output errors counted for the stats (one counter for
// the process), the frame records and the stats file a script writes.
#include "viewer/session/Diagnostics.h"

#include <epoxy/gl.h>

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <span>

#include "dermis/base/FileIo.h"
#include "dermis/gl/Object.h"
#include "dermis/render/PassTimer.h"
#include "dermis/render/Renderer.h"

namespace dermis::viewer::detail {

using json = nlohmann::json;

namespace {

// GL debug messages of type error, counted for the stats (the "no GL errors" test) and
// printed as the platform's callback does.
struct GlErrorLog {
    int errors = 0;
    std::vector<std::string> first;  // the first few, for the stats file
};
GlErrorLog gGlErrors;

void countGlError(const gl::DebugMessage& m) {
    if (m.type != GL_DEBUG_TYPE_ERROR && m.severity != GL_DEBUG_SEVERITY_HIGH) return;
    ++gGlErrors.errors;
    const std::string text(m.text);
    if (gGlErrors.first.size() < 8) gGlErrors.first.push_back(text);
    std::fprintf(stderr, "dermis: GL error: %s\n", text.c_str());
}

// Names 1..kSweepNames that the driver says are live objects of each kind: a check on the
// wrapper registry (gl::liveObjectCount) that also sees objects made outside it (ImGui's
// backend). Names are small integers handed out from 1 on Mesa.
constexpr GLuint kSweepNames = 16384;
json sweepGlObjects() {
    json out = json::object();
    long total = 0;
    auto count = [&](const char* kind, GLboolean (*is)(GLuint)) {
        long n = 0;
        for (GLuint i = 1; i <= kSweepNames; ++i) n += is(i) ? 1 : 0;
        out[kind] = n;
        total += n;
    };
    count("textures", [](GLuint i) { return glIsTexture(i); });
    count("buffers", [](GLuint i) { return glIsBuffer(i); });
    count("framebuffers", [](GLuint i) { return glIsFramebuffer(i); });
    count("vertex_arrays", [](GLuint i) { return glIsVertexArray(i); });
    count("programs", [](GLuint i) { return glIsProgram(i); });
    count("shaders", [](GLuint i) { return glIsShader(i); });
    count("queries", [](GLuint i) { return glIsQuery(i); });
    count("samplers", [](GLuint i) { return glIsSampler(i); });
    out["total"] = total;
    return out;
}

}  // namespace

std::unique_ptr<gl::DebugSink> installGlDebugCallback() {
    return std::make_unique<gl::DebugSink>(countGlError);
}

int glErrorCount() {
    return gGlErrors.errors;
}

void recordFrame(FrameStats& stats, const PassTimer& timer, double renderMs, double frameMs,
                 const std::string& step, bool scripted) {
    FrameRecord rec;
    rec.index = stats.frameIndex++;
    for (const PassId pass : timer.ran()) rec.passes.emplace_back(passName(pass));
    rec.renderMs = renderMs;
    rec.frameMs = rec.index == 0 ? 0.0 : frameMs;
    rec.liveObjects = gl::liveObjectCount();
    rec.step = step;
    stats.frames.push_back(rec);
    stats.frameMsHistory.push_back(float(rec.frameMs));
    stats.renderMsHistory.push_back(float(renderMs));
    if (stats.frameMsHistory.size() > 240) {
        stats.frameMsHistory.erase(stats.frameMsHistory.begin());
        stats.renderMsHistory.erase(stats.renderMsHistory.begin());
    }
    if (!scripted && stats.frames.size() > 4096) stats.frames.erase(stats.frames.begin());
}

void writeStats(const std::filesystem::path& file, const FrameStats& frameStats,
                const std::deque<std::string>& guiErrors, const PassTimer& timer,
                const Renderer& renderer) {
    json frames = json::array();
    for (const auto& f : frameStats.frames)
        frames.push_back({{"index", f.index},
                          {"passes", f.passes},
                          {"render_ms", f.renderMs},
                          {"frame_ms", f.frameMs},
                          {"live_gl_objects", f.liveObjects},
                          {"step", f.step}});
    json errors = json::array();
    for (const auto& e : guiErrors) errors.push_back(e);
    const json stats = {{"frames", frames},
                        {"gl_errors", gGlErrors.errors},
                        {"gl_error_messages", gGlErrors.first},
                        {"live_gl_objects", gl::liveObjectCount()},
                        {"gl_object_sweep", sweepGlObjects()},
                        {"gpu_timers_work", timer.gpuTimersWork()},
                        {"gui_errors", errors},
                        {"panel_overflow_px", frameStats.panelOverflowPx},
                        {"render_width", renderer.scene().render.width},
                        {"render_height", renderer.scene().render.height}};
    const std::string text = stats.dump(1) + "\n";
    base::writeFileAtomic(file,
                          std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace dermis::viewer::detail
