#pragma once
// Internal to the viewer: what `--script` stats files report (docs/viewer.md §Scripts): the
// record of each frame, the GL debug-output error counter and the stats file itself.
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dermis/gl/DebugSink.h"

namespace dermis {
class PassTimer;
class Renderer;
}  // namespace dermis

namespace dermis::viewer::detail {

struct FrameRecord {
    int index = 0;
    std::vector<std::string> passes;  // what ran (PassTimer::ran)
    double renderMs = 0.0;            // Renderer::render, with glFinish in scripts
    double frameMs = 0.0;             // start of the previous frame to the start of this one
    long liveObjects = 0;             // gl::liveObjectCount after the frame
    std::string step;                 // the script step this frame belongs to
};

// The frames so far: the records the stats file lists, and the last 240 frame and render
// times the Timings panel plots.
struct FrameStats {
    std::vector<float> frameMsHistory, renderMsHistory;
    std::vector<FrameRecord> frames;
    int frameIndex = 0;
    // Per panel: the most its widest item passed its right edge, in pixels (0: nothing
    // cut at the edge).
    std::map<std::string, float> panelOverflowPx;
};

// Routes the current context's GL debug messages to the error counter (one counter for the
// process: errors are counted and printed on stderr) while the returned sink lives.
std::unique_ptr<gl::DebugSink> installGlDebugCallback();
// GL debug messages of type error (or high severity) counted so far.
int glErrorCount();

// Appends the frame just drawn: its record (interactively only the last 4096 are kept) and
// its times to the plots' histories.
void recordFrame(FrameStats& stats, const PassTimer& timer, double renderMs, double frameMs,
                 const std::string& step, bool scripted);

// The stats file: the frames, GL errors, live GL objects (the wrapper registry and a sweep of
// the driver's names), the errors the GUI reported and the render size.
void writeStats(const std::filesystem::path& file, const FrameStats& frameStats,
                const std::deque<std::string>& guiErrors, const PassTimer& timer,
                const Renderer& renderer);

}  // namespace dermis::viewer::detail
