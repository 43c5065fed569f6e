#pragma once
// Internal to the viewer: replays the steps of `--script` (parsed by ViewerScript.h) in the
// frame loop, as the mouse and the panels would act, one frame or more per step.
#include <cstddef>
#include <string>
#include <vector>

#include "dermis/tools/viewer/ViewerScript.h"

namespace dermis::viewer::detail {

using tools::viewer::ScriptStep;

struct ViewerState;

class ScriptRunner {
public:
    ScriptRunner() = default;
    explicit ScriptRunner(std::vector<ScriptStep> steps);

    // Before the frame renders: runs the steps that take no frame (set, gui, open, vsync)
    // up to the next orbit, move_light or wait, which applies its per-frame move and owns
    // this frame. A bad set, orbit or move_light throws dermis::Error.
    void beforeFrame(ViewerState& state);
    // After the render: counts the frame against the orbit, move_light or wait step.
    void afterRender();
    // Steps that act on the frame just drawn (before the swap, so the window screenshot has
    // the panels). Returns false when the script is over.
    bool postSteps(ViewerState& state);
    // The label of the step this frame belongs to; empty once the script is over.
    std::string currentLabel() const;

private:
    // One progress line on stderr while steps that take frames run (a long orbit takes
    // minutes on llvmpipe): the step, its label and its frame. Rewritten in place on a
    // terminal (4 times a second at most), else a line every 2 s at most.
    void reportProgress();

    std::vector<ScriptStep> mScript;
    size_t mStep = 0;
    int mStepFramesLeft = -1;
    bool mTty = false;
    bool mProgressShown = false;  // a tty line waits to be cleared
    double mLastReport = -1e9;    // glfwGetTime() of the last line
};

}  // namespace dermis::viewer::detail
