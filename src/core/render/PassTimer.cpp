#include "core/render/PassTimer.h"

namespace dermis {

PassTimer::PassTimer() : mQuery(GL_TIME_ELAPSED, "pass timer") {}

void PassTimer::begin(const std::string& pass) {
    glFinish();
    mCurrent = pass;
    mStart = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, mQuery.id());
}

void PassTimer::end() {
    glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    const double cpuMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - mStart)
            .count();
    GLuint64 ns = 0;
    glGetQueryObjectui64v(mQuery.id(), GL_QUERY_RESULT, &ns);
    double gpuMs = double(ns) * 1e-6;
    if (gpuMs > 0.0) mGpuTimersWork = true;
    // The wall-clock time between two glFinish calls bounds the GPU time from above; llvmpipe
    // reports far more for passes that read back (the stretch pass) and 0 for compute work:
    // then the wall-clock time stands in.
    if (gpuMs > cpuMs) gpuMs = cpuMs;
    for (auto& s : mFrame) {
        if (s.pass == mCurrent) {
            s.gpuMs += gpuMs;
            s.cpuMs += cpuMs;
            return;
        }
    }
    mFrame.push_back({mCurrent, gpuMs, cpuMs});
}

}  // namespace dermis
