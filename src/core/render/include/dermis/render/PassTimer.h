#pragma once
// Per-pass timing for `dermis bench` and the viewer. Two modes:
//  - Stall (bench): each pass between glFinish calls, with a GL timer query; where the
//    driver's queries return 0 (llvmpipe), CPU time around glFinish, which serialises the
//    pipeline but measures the same work (README §Commands). A query result above that CPU
//    time (impossible; llvmpipe returns such values for passes that read back) is replaced
//    by the CPU time. frame() is the current frame.
//  - Ring (viewer): no glFinish; each frame's queries go into one of kRingFrames slots and
//    are read back kRingFrames - 1 frames later, when GL_QUERY_RESULT_AVAILABLE says they
//    are done, so reading never waits on the GPU. frame() is then the newest frame whose
//    results came back. When the first frame read back has only zero times (timer queries
//    not implemented), the timer falls back to the stall mode's CPU times, as bench does;
//    that fallback does wait for each pass (there is no other way to time one).
// In both modes ran() lists the passes recorded since the last newFrame(), at once.
#include <array>
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "dermis/gl/Debug.h"
#include "dermis/gl/Query.h"
#include "dermis/render/PassId.h"

namespace dermis {

class PassTimer {
public:
    enum class Mode { Stall, Ring };
    static constexpr int kRingFrames = 4;

    explicit PassTimer(Mode mode = Mode::Stall);
    void begin(PassId pass);
    void end();
    // Times of the passes of one frame, in first-seen order; a pass run several times in a
    // frame (one per object) is summed.
    struct Sample {
        PassId pass = PassId::Output;
        double gpuMs = 0.0;
        double cpuMs = 0.0;
        double ms() const { return gpuMs > 0.0 ? gpuMs : cpuMs; }
    };
    void newFrame();
    const std::vector<Sample>& frame() const { return mFrame; }
    // The passes begun since the last newFrame(), in order, each once.
    const std::vector<PassId>& ran() const { return mRan; }
    bool ran(PassId pass) const;
    bool gpuTimersWork() const { return mGpuTimersWork; }
    // Ring mode only: the timer has fallen back to CPU times around glFinish.
    bool stalling() const { return mMode == Mode::Stall || mCpuFallback; }

private:
    struct Slot {
        std::vector<gl::Query> queries;
        std::vector<PassId> passes;  // one per query used this frame
        std::vector<double> cpuMs;   // CPU time of the submission (no wait)
        int used = 0;
        bool pending = false;
    };
    void collect(Slot& slot, bool wait);
    void addSample(std::vector<Sample>& into, PassId pass, double gpuMs, double cpuMs);

    Mode mMode;
    bool mCpuFallback = false;
    gl::Query mQuery;
    PassId mCurrent = PassId::Output;
    std::chrono::steady_clock::time_point mStart;
    std::vector<Sample> mFrame;
    std::vector<PassId> mRan;
    bool mGpuTimersWork = false;
    std::array<Slot, kRingFrames> mSlots;
    int mSlot = 0;
};

// One pass of the frame, for its lifetime: a debug group named after it (what a GL debugger
// such as RenderDoc shows; the passes open finer groups inside) and, with a timer, its
// timing. A null timer times nothing.
class PassScope {
public:
    PassScope(PassTimer* timer, PassId pass) : mGroup(passName(pass)), mTimer(timer) {
        if (mTimer) mTimer->begin(pass);
    }
    ~PassScope() {
        if (mTimer) mTimer->end();
    }
    PassScope(const PassScope&) = delete;
    PassScope& operator=(const PassScope&) = delete;

private:
    gl::DebugGroup mGroup;
    PassTimer* mTimer;
};

}  // namespace dermis
