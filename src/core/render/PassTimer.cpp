#include "dermis/render/PassTimer.h"

#include <algorithm>

namespace dermis {

PassTimer::PassTimer(Mode mode) : mMode(mode), mQuery(GL_TIME_ELAPSED, "pass timer") {}

bool PassTimer::ran(PassId pass) const {
    return std::find(mRan.begin(), mRan.end(), pass) != mRan.end();
}

void PassTimer::addSample(std::vector<Sample>& into, PassId pass, double gpuMs, double cpuMs) {
    for (auto& s : into) {
        if (s.pass == pass) {
            s.gpuMs += gpuMs;
            s.cpuMs += cpuMs;
            return;
        }
    }
    into.push_back({pass, gpuMs, cpuMs});
}

void PassTimer::newFrame() {
    mRan.clear();
    if (stalling()) {
        mFrame.clear();
        return;
    }
    mSlot = (mSlot + 1) % kRingFrames;
    // Oldest to newest, every slot whose queries are done; the newest of them becomes
    // frame(). The slot about to be reused (the oldest) is read even if that must wait,
    // which happens only when the GPU is kRingFrames frames behind.
    for (int k = 0; k < kRingFrames; ++k) {
        Slot& s = mSlots[(mSlot + k) % kRingFrames];
        if (s.pending) collect(s, k == 0);
    }
    Slot& slot = mSlots[mSlot];
    slot.used = 0;
    slot.passes.clear();
    slot.cpuMs.clear();
}

void PassTimer::collect(Slot& slot, bool wait) {
    if (slot.used > 0 && !wait) {
        GLint available = 0;
        glGetQueryObjectiv(slot.queries[slot.used - 1].id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (!available) return;
    }
    std::vector<Sample> frame;
    bool anyTime = false;
    for (int i = 0; i < slot.used; ++i) {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(slot.queries[i].id(), GL_QUERY_RESULT, &ns);
        anyTime = anyTime || ns > 0;
        addSample(frame, slot.passes[i], double(ns) * 1e-6, slot.cpuMs[i]);
    }
    slot.pending = false;
    if (slot.used == 0) return;
    if (anyTime) {
        mGpuTimersWork = true;
    } else if (!mGpuTimersWork) {
        mCpuFallback = true;  // the driver's timer queries say 0: time as bench does
    }
    mFrame = std::move(frame);
}

void PassTimer::begin(PassId pass) {
    if (std::find(mRan.begin(), mRan.end(), pass) == mRan.end()) mRan.push_back(pass);
    mCurrent = pass;
    if (stalling()) {
        glFinish();
        mStart = std::chrono::steady_clock::now();
        glBeginQuery(GL_TIME_ELAPSED, mQuery.id());
        return;
    }
    Slot& slot = mSlots[mSlot];
    if (slot.used == int(slot.queries.size()))
        slot.queries.emplace_back(GL_TIME_ELAPSED, "pass timer ring");
    mStart = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, slot.queries[slot.used].id());
}

void PassTimer::end() {
    glEndQuery(GL_TIME_ELAPSED);
    if (!stalling()) {
        Slot& slot = mSlots[mSlot];
        slot.passes.push_back(mCurrent);
        slot.cpuMs.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - mStart)
                .count());
        ++slot.used;
        slot.pending = true;
        return;
    }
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
    addSample(mFrame, mCurrent, gpuMs, cpuMs);
}

}  // namespace dermis
