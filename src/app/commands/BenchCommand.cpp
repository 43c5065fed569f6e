// dermis bench: per-pass timings over N frames after a warm-up (README §Commands).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "AppScene.h"
#include "Commands.h"
#include "OutputFile.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/platform/GlContext.h"
#include "dermis/render/Renderer.h"

namespace dermis::app {

namespace {
struct BenchOptions {
    std::string scene;
    int frames = 20;
    int warmup = 2;
    int width = 0, height = 0;
    std::string json;
    std::vector<std::string> overrides;
    bool animation = false;
    bool cameraOnly = false;
    bool methods = false;  // --methods: the whole run once per render.method
};

// --camera-only: the camera turned by this much about its up axis through the target each
// measured frame, so every frame is a view-only change (Renderer::isViewOnlyChange).
constexpr float kCameraOnlyStepDeg = 0.5f;

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One measured run; returns the median frame total (ms).
double benchOnce(const BenchOptions& o) {
    if (o.animation && o.cameraOnly)
        throw Error("bench: --animation and --camera-only exclude each other");
    std::vector<std::string> overrides = o.overrides;
    appendOutputSizeOverrides(o.width, o.height, overrides);
    if (!o.json.empty()) checkOutputFolder(o.json);
    LoadedScene loaded = loadCommandScene(o.scene, overrides);
    auto context = platform::createHeadlessContext();
    gl::ShaderLibrary library;
    std::unique_ptr<Renderer> rendererPtr;
    PassTimer timer;
    const bool tty = isatty(fileno(stderr));
    // Warm-up frames are not measured (the per-layout stretch chain is built when the
    // renderer takes the scene; its time is reported as layout_ms).
    withSceneContext(loaded, [&] {
        if (tty) std::fprintf(stderr, "\rdermis bench: warm-up");
        rendererPtr = std::make_unique<Renderer>(loaded.scene, library);
        for (int i = 0; i < o.warmup; ++i) {
            rendererPtr->invalidate();
            rendererPtr->render(&timer);
        }
    });
    Renderer& renderer = *rendererPtr;
    // --animation: the measured frames sample the scene's animation across one play of its
    // longest clip, so every frame deforms its meshes and recomputes their stretch chains.
    double clipSeconds = 0.0;
    int deforming = 0;
    for (size_t i = 0; i < loaded.scene.objects.size(); ++i) {
        const double s = sceneSecondsPerClip(renderer.deformation(i));
        clipSeconds = std::max(clipSeconds, s);
        deforming += s > 0.0;
    }
    if (o.animation && deforming == 0)
        throw Error(
            "bench --animation: no object of the scene plays an animation (objects[].animation "
            "with a clip and a speed other than 0)");
    std::vector<std::string> order;
    std::map<std::string, std::vector<double>> samples, cpuSamples;
    std::vector<double> totals;
    Scene moved = renderer.scene();
    for (int f = 0; f < o.frames; ++f) {
        if (o.animation) renderer.setTime(clipSeconds * (f + 0.5) / o.frames);
        if (o.cameraOnly) {
            // What the viewer's orbiting costs: the view-independent passes of the last
            // frame are reused, only the composite and output run (Renderer::render).
            CameraDesc& c = moved.camera;
            const glm::mat4 turn =
                glm::rotate(glm::mat4(1.0f), glm::radians(kCameraOnlyStepDeg), c.up);
            c.eye = c.target + glm::vec3(turn * glm::vec4(c.eye - c.target, 0.0f));
            renderer.setScene(moved);
        } else {
            // Every frame a full frame: the renderer would otherwise reuse the
            // view-independent passes of the last one (Renderer::render).
            renderer.invalidate();
        }
        renderer.render(&timer);
        double total = 0.0;
        for (const auto& s : timer.frame()) {
            const std::string name(passName(s.pass));
            // A pass first seen now took 0 ms in the frames before (it was reused).
            if (!samples.count(name)) {
                order.push_back(name);
                samples[name].assign(size_t(f), 0.0);
                cpuSamples[name].assign(size_t(f), 0.0);
            }
            samples[name].push_back(s.ms());
            cpuSamples[name].push_back(s.cpuMs);
            total += s.ms();
        }
        // A pass that did not run this frame (--camera-only reuses the view-independent
        // ones) took 0 ms in it, so that every pass has a sample per frame.
        for (const auto& name : order)
            if (samples[name].size() < size_t(f) + 1) {
                samples[name].push_back(0.0);
                cpuSamples[name].push_back(0.0);
            }
        totals.push_back(total);
        // Progress (a run takes up to a minute on llvmpipe): one updated line on a
        // terminal, else a line at every tenth of the frames.
        if (tty)
            std::fprintf(stderr, "\rdermis bench: frame %d/%d", f + 1, o.frames);
        else if (o.frames >= 10 && (f + 1) % (o.frames / 10) == 0)
            std::fprintf(stderr, "dermis bench: frame %d/%d\n", f + 1, o.frames);
    }
    if (tty) std::fprintf(stderr, "\r\033[K");

    const auto& r = loaded.scene.render;
    const char* clock =
        timer.gpuTimersWork() ? "GPU timer queries" : "CPU time around glFinish (no GPU timers)";
    std::printf("dermis bench: %s\n", loaded.description.c_str());
    std::printf("renderer: %s\n", context->rendererName().c_str());
    const std::string uvSize = r.method == RenderMethod::TextureSpace
                                   ? fmt::format("irradiance {}²", r.irradianceSize)
                                   : std::string("no UV-space targets");
    std::printf("output %dx%d, method %s (%s), shadow %d², %d frames after %d warm-up; %s\n\n",
                r.width, r.height, renderMethodName(r.method), uvSize.c_str(), r.shadowSize,
                o.frames, o.warmup, clock);
    if (o.animation)
        std::printf(
            "animation: %d deforming object%s, %d frames across %.3f s (deform and "
            "stretch recomputed every frame)\n\n",
            deforming, deforming == 1 ? "" : "s", o.frames, clipSeconds);
    std::printf("%-24s %10s %10s %10s %7s %10s\n", "pass", "median ms", "min ms", "max ms", "share",
                "wall ms");
    const double totalMedian = median(totals);
    // The share is of the mean frame (the shares add to 100 %); medians do not add up when
    // a pass runs in some frames only.
    auto mean = [](const std::vector<double>& v) {
        double sum = 0.0;
        for (double x : v) sum += x;
        return v.empty() ? 0.0 : sum / double(v.size());
    };
    const double totalMean = mean(totals);
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& name : order) {
        const auto& v = samples[name];
        const double m = median(v);
        const double wall = median(cpuSamples[name]);
        std::printf("%-24s %10.3f %10.3f %10.3f %6.1f%% %10.3f\n", name.c_str(), m,
                    *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()),
                    totalMean > 0 ? 100.0 * mean(v) / totalMean : 0.0, wall);
        passes.push_back({{"name", name}, {"ms", m}, {"wall_ms", wall}});
    }
    std::printf("%-24s %10.3f\n", "total", totalMedian);
    std::printf("%-24s %10.3f   (once per UV layout, when the scene is set: stretch chains)\n",
                "layout", renderer.layoutMs());
    // Peak resident memory of the whole process (host side; on llvmpipe the textures
    // live here too), and what the UV-space targets take on the GPU.
    struct rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    const double peakMiB = double(usage.ru_maxrss) / 1024.0;
    const double uvMiB = double(renderer.uvTargetBytes()) / double(1 << 20);
    std::printf("peak host memory %.1f MiB; UV-space targets %.1f MiB\n", peakMiB, uvMiB);
    // The first diffusing object's blur chain: how many levels it blurs (levels ≥ 1 that
    // some pass writes) and in how many separable steps (a wide level may take several,
    // physics/BlurSchedule.h), so a chain's time can be read per level.
    int blurLevels = 0, blurSteps = 0;
    for (size_t i = 0; i < loaded.scene.objects.size(); ++i) {
        const UvTargets* uv = renderer.uvTargets(i);
        if (!uv) continue;
        std::set<int> levels;
        for (const auto& pass : uv->plan.passes) levels.insert(pass.level);
        blurLevels = int(levels.size());
        blurSteps = int(uv->plan.passes.size());
        break;
    }
    std::printf("blur chain: %d blurred level%s in %d separable step%s\n", blurLevels,
                blurLevels == 1 ? "" : "s", blurSteps, blurSteps == 1 ? "" : "s");
    if (o.cameraOnly)
        std::printf("camera only: the camera turned %.1f° per frame, nothing invalidated\n",
                    double(kCameraOnlyStepDeg));
    // The first diffusing object's LOD and culling, as the last frame used them.
    int lodSize = 0;
    double shaded = 1.0;
    for (size_t i = 0; i < loaded.scene.objects.size(); ++i) {
        if (!renderer.uvTargets(i)) continue;
        const Renderer::CullStats c = renderer.cullStats(i);
        lodSize = c.lodSizeTexels;
        shaded = c.shadedFraction;
        std::printf("object %zu: irradiance LOD %d², %.1f%% of its covered texels shaded\n", i,
                    c.lodSizeTexels, 100.0 * c.shadedFraction);
        break;
    }
    if (!o.json.empty()) {
        nlohmann::json doc = {{"renderer", context->rendererName()},
                              {"width", r.width},
                              {"height", r.height},
                              {"method", renderMethodName(r.method)},
                              {"irradiance_size", r.irradianceSize},
                              {"frames", o.frames},
                              {"timer", timer.gpuTimersWork() ? "gpu" : "cpu"},
                              {"passes", passes},
                              {"total_ms", totalMedian},
                              {"layout_ms", renderer.layoutMs()},
                              {"peak_rss_mib", peakMiB},
                              {"uv_targets_mib", uvMiB},
                              {"lod_size", lodSize},
                              {"shaded_fraction", shaded},
                              {"shadow_size", r.shadowSize},
                              {"lights", loaded.scene.lights.size()},
                              {"transmission", r.transmission},
                              {"blur_levels", blurLevels},
                              {"blur_steps", blurSteps},
                              {"camera_only", o.cameraOnly}};
        const std::string text = doc.dump(2) + "\n";
        base::writeFileAtomic(
            o.json,
            std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
    }
    return totalMedian;
}

int runBench(const BenchOptions& o) {
    if (!o.methods) {
        benchOnce(o);
        return 0;
    }
    if (!o.json.empty())
        throw Error(
            "bench: --methods and --json exclude each other (write one method's JSON with "
            "--set render.method=NAME)");
    for (const auto& s : o.overrides)
        if (s.starts_with("render.method="))
            throw Error("bench: --methods sets render.method itself; drop --set {}", s);
    // Each method in turn, the same scene and options; then their frame totals side by side.
    std::vector<std::pair<RenderMethod, double>> totals;
    for (RenderMethod m : {RenderMethod::TextureSpace, RenderMethod::PreIntegrated}) {
        BenchOptions one = o;
        one.overrides.push_back(std::string("render.method=") + renderMethodName(m));
        totals.emplace_back(m, benchOnce(one));
        std::printf("\n");
    }
    std::printf("methods (median frame total; ratio to texture-space):\n");
    for (const auto& [m, ms] : totals)
        std::printf("%-24s %10.3f ms %7.2fx\n", renderMethodName(m), ms,
                    totals.front().second > 0.0 ? ms / totals.front().second : 0.0);
    return 0;
}
}  // namespace

void registerBenchCommand(CLI::App& root, CommandAction& action) {
    auto opts = std::make_shared<BenchOptions>();
    CLI::App* cmd = root.add_subcommand(
        "bench",
        "Time every pass: N frames after a warm-up, median/min/max per pass and the frame total.\n"
        "Uses GL timer queries where they work, else CPU time around glFinish (llvmpipe).");
    cmd->add_option("scene", opts->scene, "Scene file (default: the built-in default scene)");
    cmd->add_option("--frames", opts->frames, "Measured frames")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    cmd->add_option("--warmup", opts->warmup, "Unmeasured frames first")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    addOutputSizeOptions(cmd, opts->width, opts->height);
    cmd->add_option(
        "--json", opts->json,
        "Also write {renderer, width, height, method, irradiance_size, frames, timer, passes: "
        "[{name, "
        "ms, wall_ms}], total_ms, layout_ms, peak_rss_mib, uv_targets_mib, shadow_size, "
        "lights, transmission, blur_levels, blur_steps, camera_only, lod_size, shaded_fraction} "
        "to FILE (lod_size, shaded_fraction: the first diffusing object's irradiance LOD and "
        "the share of its covered texels the last frame shaded)");
    cmd->add_flag("--animation", opts->animation,
                  "Measure over the scene's animation: the N frames sample one play of its\n"
                  "longest clip, so each deforms the animated meshes (pass \"deform\") and\n"
                  "recomputes their stretch chains (pass \"stretch\")");
    cmd->add_flag("--camera-only", opts->cameraOnly,
                  "Measure camera-only frames, as when orbiting in the viewer: each measured\n"
                  "frame turns the camera slightly (a view-only setScene, no invalidate), so\n"
                  "the renderer reuses shadow, irradiance and blur chain and runs only\n"
                  "composite and output");
    cmd->add_flag("--methods", opts->methods,
                  "Measure the scene once per render.method (texture-space, pre-integrated;\n"
                  "docs/methods.md), each as above, then print their frame totals side by side");
    addSetOption(cmd, opts->overrides);
    cmd->callback([&action, opts] { action = [opts] { return runBench(*opts); }; });
}

}  // namespace dermis::app
