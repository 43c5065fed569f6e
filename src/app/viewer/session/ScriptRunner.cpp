// The --script steps applied in the frame loop: before the frame, after the render, and on
// the frame just drawn.
#include "viewer/session/ScriptRunner.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <utility>

#include "dermis/base/Error.h"
#include "dermis/render/Renderer.h"
#include "dermis/scene/SceneLoader.h"
#include "dermis/tools/viewer/OrbitCamera.h"
#include "viewer/session/Diagnostics.h"
#include "viewer/session/Screenshot.h"
#include "viewer/session/ViewerActions.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer::detail {

using tools::viewer::orbit;
using tools::viewer::turnDirection;

ScriptRunner::ScriptRunner(std::vector<ScriptStep> steps)
    : mScript(std::move(steps)), mTty(isatty(fileno(stderr)) != 0) {}

void ScriptRunner::reportProgress() {
    const double now = glfwGetTime();
    if (mStep >= mScript.size()) {
        if (mProgressShown) std::fprintf(stderr, "\r\033[K");
        mProgressShown = false;
        return;
    }
    if (now - mLastReport < (mTty ? 0.25 : 2.0)) return;
    mLastReport = now;
    const ScriptStep& s = mScript[mStep];
    const int done = s.frames - std::max(mStepFramesLeft, 0);
    std::fprintf(stderr, "%sdermis view: script step %zu/%zu %s: frame %d/%d%s", mTty ? "\r" : "",
                 mStep + 1, mScript.size(), s.label.c_str(), std::min(done + 1, s.frames), s.frames,
                 mTty ? "\033[K" : "\n");
    std::fflush(stderr);
    mProgressShown = mTty;
}

std::string ScriptRunner::currentLabel() const {
    return mStep < mScript.size() ? mScript[mStep].label : std::string();
}

void ScriptRunner::beforeFrame(ViewerState& state) {
    while (mStep < mScript.size()) {
        ScriptStep& s = mScript[mStep];
        switch (s.kind) {
            case ScriptStep::Kind::Set:
                for (const auto& a : s.assignments) setKey(state, a);
                ++mStep;
                continue;
            case ScriptStep::Kind::Gui:
                state.showGui = s.flag;
                ++mStep;
                continue;
            case ScriptStep::Kind::Open:
                // A bad file is reported in the GUI (and the stats), as a drop would be.
                openFile(state, s.path);
                ++mStep;
                continue;
            case ScriptStep::Kind::Vsync:
                state.vsync = s.flag;
                glfwSwapInterval(state.vsync ? 1 : 0);
                ++mStep;
                continue;
            case ScriptStep::Kind::Orbit:
            case ScriptStep::Kind::MoveLight:
            case ScriptStep::Kind::Wait: {
                if (mStepFramesLeft < 0) {
                    mStepFramesLeft = s.frames;
                    if (s.frames > 0) reportProgress();
                }
                if (mStepFramesLeft == 0) {
                    mStepFramesLeft = -1;
                    ++mStep;
                    continue;
                }
                if (s.kind == ScriptStep::Kind::Orbit) {
                    Scene scene = state.renderer->scene();
                    orbit(scene.camera, s.yawDeg, s.pitchDeg);
                    state.doc["camera"] = sceneToJson(scene)["camera"];
                    applyDoc(state, s.label, true);
                } else if (s.kind == ScriptStep::Kind::MoveLight) {
                    Scene scene = state.renderer->scene();
                    if (s.light >= int(scene.lights.size()))
                        throw Error("{}: the scene has no light {}", s.label, s.light);
                    LightDesc& l = scene.lights[s.light];
                    if (l.type == LightType::Directional) {
                        l.toLight = turnDirection(scene.camera, l.toLight, s.yawDeg, s.pitchDeg);
                    } else {  // as the right drag: the position about the camera's target
                        const glm::vec3 off = l.position - scene.camera.target;
                        l.position = scene.camera.target +
                                     turnDirection(scene.camera, off, s.yawDeg, s.pitchDeg) *
                                         glm::length(off);
                    }
                    state.doc["lights"] = sceneToJson(scene)["lights"];
                    applyDoc(state, s.label, true);
                }
                return;  // this frame belongs to the step
            }
            default:
                return;  // after-render steps
        }
    }
}

void ScriptRunner::afterRender() {
    if (mStep >= mScript.size()) return;
    const ScriptStep& s = mScript[mStep];
    if ((s.kind == ScriptStep::Kind::Orbit || s.kind == ScriptStep::Kind::MoveLight ||
         s.kind == ScriptStep::Kind::Wait) &&
        mStepFramesLeft > 0 && --mStepFramesLeft == 0) {
        mStepFramesLeft = -1;
        ++mStep;
    }
    if (mStepFramesLeft > 0) reportProgress();
}

// Steps that act on the frame just drawn (before the swap, so the window screenshot has
// the panels). Returns false when the script is over.
bool ScriptRunner::postSteps(ViewerState& state) {
    while (mStep < mScript.size()) {
        const ScriptStep& s = mScript[mStep];
        switch (s.kind) {
            case ScriptStep::Kind::Screenshot:
                screenshot(state, s.path);
                break;
            case ScriptStep::Kind::WindowScreenshot:
                windowScreenshot(state.window->handle(), s.path);
                break;
            case ScriptStep::Kind::SaveScene:
                saveScene(state, s.path);
                break;
            case ScriptStep::Kind::Stats:
                writeStats(s.path, state.stats, state.errorLog, *state.timer, *state.renderer);
                break;
            case ScriptStep::Kind::Quit:
                if (s.flag) return false;
                break;
            default:
                return true;
        }
        ++mStep;
    }
    reportProgress();  // clears a terminal's line
    return false;
}

}  // namespace dermis::viewer::detail
