#pragma once
// Per-pass timing for `dermis bench` and the viewer. GL timer queries where the driver
// implements them; where they return 0 (llvmpipe), CPU time around glFinish, which
// serialises the pipeline but measures the same work (README §Commands). A query result
// above that CPU time (impossible; llvmpipe returns such values for passes that read back)
// is replaced by the CPU time.
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "core/gl/Query.h"

namespace dermis {

class PassTimer {
public:
    PassTimer();
    void begin(const std::string& pass);
    void end();
    // Times of the passes recorded since the last newFrame(), in first-seen order;
    // a pass run several times in a frame (one per object) is summed.
    struct Sample {
        std::string pass;
        double gpuMs = 0.0;
        double cpuMs = 0.0;
        double ms() const { return gpuMs > 0.0 ? gpuMs : cpuMs; }
    };
    void newFrame() { mFrame.clear(); }
    const std::vector<Sample>& frame() const { return mFrame; }
    bool gpuTimersWork() const { return mGpuTimersWork; }

private:
    gl::Query mQuery;
    std::string mCurrent;
    std::chrono::steady_clock::time_point mStart;
    std::vector<Sample> mFrame;
    bool mGpuTimersWork = false;
};

// RAII begin/end around one pass; a null timer times nothing.
class ScopedPassTime {
public:
    ScopedPassTime(PassTimer* timer, const std::string& pass) : mTimer(timer) {
        if (mTimer) mTimer->begin(pass);
    }
    ~ScopedPassTime() {
        if (mTimer) mTimer->end();
    }
    ScopedPassTime(const ScopedPassTime&) = delete;
    ScopedPassTime& operator=(const ScopedPassTime&) = delete;

private:
    PassTimer* mTimer;
};

}  // namespace dermis
