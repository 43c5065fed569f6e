// dermis reference: the scene `dermis render` draws, path traced on the CPU in the same units
// (linear radiance EXR), the ground truth `dermis compare` measures renders against
// (docs/reference.md).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "AppScene.h"
#include "Commands.h"
#include "OutputFile.h"
#include "Progress.h"
#include "ReferenceScene.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/physics/Sampling.h"

namespace dermis::app {

namespace {
struct ReferenceCommandOptions {
    std::string scene;
    std::string out;
    std::string second;
    std::string mode = "profile";
    std::string mediumAlbedo = "normalised";
    int spp = 64;
    std::string seed = "1";
    int threads = 0;
    int width = 0, height = 0;
    std::string view;
    double time = 0.0;
    std::vector<std::string> overrides;
    bool quiet = false;
};

// What --mode volume walks for a material that names no medium.
constexpr const char* kDefaultMedium = "skin1";

// The second estimate's seed: a stream no --seed value of the first estimate shares.
constexpr uint64_t kSecondEstimateSalt = 0x5ECD'E571'A7E0'0002ULL;

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) {
    gInterrupted = true;
}

// Ctrl-C (SIGINT) and SIGTERM stop the render after the tiles in flight while this lives.
class InterruptGuard {
public:
    InterruptGuard() {
        gInterrupted = false;
        mPreviousInt = std::signal(SIGINT, onInterrupt);
        mPreviousTerm = std::signal(SIGTERM, onInterrupt);
    }
    ~InterruptGuard() {
        std::signal(SIGINT, mPreviousInt);
        std::signal(SIGTERM, mPreviousTerm);
    }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

private:
    void (*mPreviousInt)(int) = SIG_DFL;
    void (*mPreviousTerm)(int) = SIG_DFL;
};

// Volume mode: a material that scatters (a profile other than none) but names no medium
// walks Jensen et al. 2001's skin1, so every shipped scene with closed meshes renders. The
// notices for the user, one line each, are returned to print once the walk has started (a
// scene refused before that gets its one-line error alone).
std::string useDefaultMedia(Scene& scene) {
    std::string notices;
    std::set<std::string> used;
    for (const ObjectDesc& object : scene.objects) used.insert(object.material);
    for (auto& [name, material] : scene.materials) {
        if (material.medium || material.profile.kind == ProfileKind::None || !used.count(name))
            continue;
        material.medium = MediumDesc{.preset = std::string(kDefaultMedium)};
        notices += fmt::format(
            "dermis: reference: materials.{0} has no medium; walking {1} (set "
            "materials.{0}.medium to choose)\n",
            name, kDefaultMedium);
    }
    return notices;
}

int runReference(const ReferenceCommandOptions& o) {
    // From the start, so a Ctrl-C while the scene loads also ends in "nothing written".
    InterruptGuard guard;
    if (o.mode != "profile" && o.mode != "volume")
        throw Error("--mode: expected profile or volume, got '{}'", o.mode);
    if (o.mediumAlbedo != "normalised" && o.mediumAlbedo != "absolute")
        throw Error("--medium-albedo: expected normalised or absolute, got '{}'", o.mediumAlbedo);
    const uint64_t seed = parseSeed(o.seed);
    for (const std::string& path : {o.out, o.second}) {
        if (path.empty()) continue;
        if (base::lowerExtension(path) != ".exr")
            throw Error("{}: output must end in .exr (linear radiance, as dermis render writes it)",
                        path);
        checkOutputFolder(path);
    }
    if (!o.second.empty() && std::filesystem::absolute(o.second).lexically_normal() ==
                                 std::filesystem::absolute(o.out).lexically_normal())
        throw Error("--second: {} is also --out; the two estimates need two files", o.second);

    std::vector<std::string> overrides = o.overrides;
    appendOutputSizeOverrides(o.width, o.height, overrides);
    if (!o.view.empty()) overrides.push_back("render.view=\"" + o.view + "\"");
    LoadedScene loaded = loadCommandScene(o.scene, overrides);
    using Component = reference::ReferenceOptions::Component;
    static const std::map<std::string, Component> kComponents{{"final", Component::Final},
                                                              {"diffuse", Component::Diffuse},
                                                              {"specular", Component::Specular},
                                                              {"r", Component::R},
                                                              {"g", Component::G},
                                                              {"b", Component::B}};
    const auto component = kComponents.find(loaded.scene.render.view);
    if (component == kComponents.end())
        throw Error(
            "{}: render.view is '{}'; the reference renders final, diffuse, specular, r, g or "
            "b (the other views are the renderer's own textures)",
            loaded.sourceName, loaded.scene.render.view);

    std::string notices = o.mode == "volume" ? useDefaultMedia(loaded.scene) : std::string();

    const auto start = std::chrono::steady_clock::now();
    const int threads =
        o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<ImageF> images;
    withSceneContext(loaded, [&] {
        const Scene& scene = loaded.scene;
        const ReferenceWorld world = buildReferenceWorld(scene, o.time);
        reference::ReferenceOptions options;
        options.samplesPerPixel = o.spp;
        options.threads = threads;
        options.environment = world.environment;
        options.component = component->second;
        options.cancel = &gInterrupted;
        options.mode = o.mode == "volume" ? reference::ReferenceOptions::Mode::Volume
                                          : reference::ReferenceOptions::Mode::Profile;
        options.mediumAlbedo = o.mediumAlbedo == "absolute"
                                   ? reference::ReferenceOptions::MediumAlbedo::Absolute
                                   : reference::ReferenceOptions::MediumAlbedo::Normalised;
        const int estimates = o.second.empty() ? 1 : 2;
        for (int e = 0; e < estimates; ++e) {
            ProgressReporter reporter(estimates == 1
                                          ? std::string("reference")
                                          : fmt::format("reference, estimate {} of 2", e + 1),
                                      o.quiet);
            options.seed = e == 0 ? seed : physics::mixSeed(seed ^ kSecondEstimateSalt);
            options.progress = [&](int done, int total) {
                if (!notices.empty() && !o.quiet) std::fputs(notices.c_str(), stderr);
                notices.clear();
                reporter.update(double(done) / total);
            };
            std::optional<ImageF> image;
            try {
                image = reference::renderReference(scene, world.objects, options);
            } catch (...) {
                reporter.abandon();
                throw;
            }
            if (!image) {
                reporter.abandon();
                return;
            }
            images.push_back(std::move(*image));
        }
    });
    if (images.size() < (o.second.empty() ? 1u : 2u)) {
        std::fprintf(stderr, "dermis: reference: interrupted; nothing written\n");
        return 130;
    }
    io::writeExr(o.out, images[0]);
    if (!o.second.empty()) {
        try {
            io::writeExr(o.second, images[1]);
        } catch (...) {
            std::error_code ec;
            std::filesystem::remove(o.out, ec);
            throw;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet)
        std::fprintf(stderr,
                     "dermis: wrote %s%s%s (%dx%d, %d spp, seed %s, mode %s) in %.2f s on %d "
                     "thread%s\n",
                     o.out.c_str(), o.second.empty() ? "" : " and ", o.second.c_str(),
                     loaded.scene.render.width, loaded.scene.render.height, o.spp, o.seed.c_str(),
                     o.mode.c_str(), seconds, threads, threads == 1 ? "" : "s");
    return 0;
}
}  // namespace

void registerReferenceCommand(CLI::App& root, CommandAction& action) {
    auto opts = std::make_shared<ReferenceCommandOptions>();
    CLI::App* cmd = root.add_subcommand(
        "reference",
        "Path trace a scene on the CPU: the ground truth of what dermis render approximates,\n"
        "in the same units (linear radiance EXR, as render --out x.exr), for dermis compare.\n"
        "Profile mode: subsurface light by the material's own diffusion profile as a separable\n"
        "BSSRDF (probe rays, so light through thin parts too). Volume mode: a random walk\n"
        "through the material's medium inside its closed mesh (radiative transfer, no\n"
        "profile). Ray-cast shadows, the environment importance-sampled. Same seed and spp,\n"
        "same image, whatever --threads.\n"
        "Ctrl-C stops it and writes nothing. See docs/reference.md.");
    cmd->add_option("scene", opts->scene,
                    "Scene file (JSON, docs/scene-format.md); without it, the scene dermis render "
                    "draws by default");
    cmd->add_option("--out,-o", opts->out, "Output image: FILE.exr")->required();
    cmd->add_option("--second", opts->second,
                    "Also write a second, independent estimate (another random stream, same spp)\n"
                    "to FILE.exr: dermis compare OUT SECOND is the Monte Carlo noise floor");
    cmd->add_option("--mode", opts->mode,
                    "profile: subsurface transport by the material's diffusion profile; volume:\n"
                    "a random walk through materials.NAME.medium (skin1 where none is set)\n"
                    "inside the object's closed mesh; an open mesh is refused")
        ->capture_default_str();
    cmd->add_option("--medium-albedo", opts->mediumAlbedo,
                    "Volume mode: normalised (the albedo is the colour a flat, evenly lit\n"
                    "surface shows, as in render; the medium only spreads the light) or\n"
                    "absolute (the medium's own reflectance, the albedo a pigment over it)")
        ->capture_default_str();
    cmd->add_option("--spp", opts->spp, "Samples per pixel (noise falls as 1/sqrt(spp))")
        ->check(CLI::Range(1, 1 << 20))
        ->capture_default_str();
    cmd->add_option("--seed", opts->seed,
                    "Random seed, an integer from 0 to 2^64 - 1 (same seed, same image)")
        ->capture_default_str();
    cmd->add_option("--threads", opts->threads,
                    "Worker threads; 0 = all cores (same image either way)")
        ->check(CLI::Range(0, 1024))
        ->capture_default_str();
    addOutputSizeOptions(cmd, opts->width, opts->height);
    cmd->add_option(
        "--view", opts->view,
        "What to show (overrides render.view): final, diffuse or specular (either part\n"
        "alone, as dermis render --view), or r, g, b (one channel of the final image as\n"
        "grey)");
    cmd->add_option("--time", opts->time,
                    "Scene time in seconds: animated objects are posed at\n"
                    "objects[].animation.time + speed * T, as dermis render --time T")
        ->check(finiteNumber())
        ->capture_default_str();
    addSetOption(cmd, opts->overrides);
    cmd->add_flag("--quiet,-q", opts->quiet, "Print nothing on success (no progress either)");
    cmd->callback([&action, opts] { action = [opts] { return runReference(*opts); }; });
}

}  // namespace dermis::app
