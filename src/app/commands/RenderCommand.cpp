// dermis render: scene file → PNG (sRGB) or EXR (linear radiance before exposure and
// tone mapping), headless (README §Commands).
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "AppScene.h"
#include "Commands.h"
#include "OutputFile.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/platform/GlContext.h"
#include "dermis/render/Renderer.h"
#include "dermis/scene/View.h"

namespace dermis::app {

namespace {
struct RenderOptions {
    std::string scene;
    std::string out;
    int width = 0, height = 0;
    std::string view;
    std::vector<std::string> overrides;
    bool quiet = false;
    double time = 0.0;
    int frames = 1;
    double fps = 24.0;
};

// The output name of frame `index` of a sequence: `pattern` holds one %d or %0Nd.
std::string frameName(const std::string& pattern, int index) {
    std::string out;
    int conversions = 0;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            out += pattern[i];
            continue;
        }
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        size_t j = i + 1;
        int width = 0;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])) &&
               width < 100)
            width = width * 10 + (pattern[j++] - '0');
        if (j >= pattern.size() || pattern[j] != 'd' || width > 12)
            throw Error("--out: {}: only %d or %0Nd (N <= 12) may follow a % in a sequence name",
                        pattern);
        out += fmt::format("{:0{}d}", index, width);
        ++conversions;
        i = j;
    }
    if (conversions != 1)
        throw Error(
            "--out: {}: with --frames > 1 the name needs exactly one frame number, e.g. "
            "frame_%04d.png",
            pattern);
    return out;
}

int runRender(const RenderOptions& o) {
    const std::filesystem::path out = o.out;
    const std::string ext = base::lowerExtension(out);
    if (ext != ".png" && ext != ".exr")
        throw Error("{}: output must end in .png (sRGB) or .exr (linear radiance)", o.out);
    if (!std::isfinite(o.time)) throw Error("--time: expected a finite number of seconds");
    const bool sequence = o.frames > 1;
    // frameName checks the pattern before anything renders.
    checkOutputFolder(sequence ? std::filesystem::path(frameName(o.out, 0)) : out);
    if (sequence) checkOutputPathLength(frameName(o.out, o.frames - 1));

    std::vector<std::string> overrides = o.overrides;
    appendOutputSizeOverrides(o.width, o.height, overrides);
    if (!o.view.empty()) overrides.push_back("render.view=\"" + o.view + "\"");
    LoadedScene loaded = loadCommandScene(o.scene, overrides);

    const auto start = std::chrono::steady_clock::now();
    auto context = platform::createHeadlessContext();
    gl::ShaderLibrary library;
    const bool tty = isatty(fileno(stderr));
    // A sequence that fails part-way removes the frames it wrote: nothing half-written.
    std::vector<std::filesystem::path> written;
    auto removeWritten = [&] {
        std::error_code ec;
        for (const auto& f : written) std::filesystem::remove(f, ec);
    };
    try {
        withSceneContext(loaded, [&] {
            Renderer renderer(loaded.scene, library);
            for (int f = 0; f < o.frames; ++f) {
                // Frame f shows scene time T + f / fps (objects[].animation).
                renderer.setTime(o.time + double(f) / o.fps);
                renderer.render();
                const std::filesystem::path file = sequence ? frameName(o.out, f) : o.out;
                if (ext == ".png")
                    io::writePng(file, renderer.readOutput8());
                else
                    io::writeExr(file, renderer.readRadiance());
                if (sequence) written.push_back(file);
                if (sequence && !o.quiet) {
                    if (tty)
                        std::fprintf(stderr, "\rdermis: frame %d/%d (t = %.3f s) %s", f + 1,
                                     o.frames, renderer.time(), file.string().c_str());
                    else
                        std::fprintf(stderr, "dermis: frame %d/%d (t = %.3f s) %s\n", f + 1,
                                     o.frames, renderer.time(), file.string().c_str());
                }
            }
            if (sequence && tty && !o.quiet) std::fprintf(stderr, "\r\033[K");
        });
    } catch (const Error& e) {
        if (written.empty()) throw;
        if (tty && !o.quiet) std::fprintf(stderr, "\r\033[K");
        removeWritten();
        throw Error("{} (the {} frames written before it were removed)", e.what(), written.size());
    } catch (...) {
        removeWritten();
        throw;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet && sequence)
        std::fprintf(
            stderr,
            "dermis: wrote %d frames %s (%dx%d, t = %g to %g s at %g fps) in %.2f s on %s\n",
            o.frames, o.out.c_str(), loaded.scene.render.width, loaded.scene.render.height, o.time,
            o.time + (o.frames - 1) / o.fps, o.fps, seconds, context->rendererName().c_str());
    else if (!o.quiet)
        std::fprintf(stderr, "dermis: wrote %s (%dx%d, view %s) in %.2f s on %s\n", o.out.c_str(),
                     loaded.scene.render.width, loaded.scene.render.height,
                     loaded.scene.render.view.c_str(), seconds, context->rendererName().c_str());
    return 0;
}
}  // namespace

void registerRenderCommand(CLI::App& root, CommandAction& action) {
    auto opts = std::make_shared<RenderOptions>();
    CLI::App* cmd = root.add_subcommand("render",
                                        "Render a scene headless to a PNG (sRGB-encoded) or an EXR "
                                        "(linear radiance before exposure and\n"
                                        "tone mapping). Without SCENE, renders the head when its "
                                        "assets are found on DERMIS_ASSET_PATH,\n"
                                        "else a built-in procedural scene, and says which.");
    cmd->add_option("scene", opts->scene, "Scene file (JSON, docs/scene-format.md)");
    cmd->add_option("--out,-o", opts->out, "Output image: FILE.png or FILE.exr")->required();
    addOutputSizeOptions(cmd, opts->width, opts->height);
    cmd->add_option(
        "--view", opts->view,
        "What to show (overrides render.view): " + viewGrammar() +
            ".\nr, g, b: one channel of the final image as grey; transmission: the light through\n"
            "thin parts alone; thickness: its thickness as exp(-0.5 t_mm) (white: thin);\n"
            "irradiance (level 0), blur:K (irradiance level K) and stretch (texels per mm, U red,\n"
            "V green): UV-space textures of the first object");
    addSetOption(cmd, opts->overrides);
    cmd->add_option("--time", opts->time,
                    "Scene time in seconds: animated objects play their clip at\n"
                    "objects[].animation.time + speed * T")
        ->check(finiteNumber())
        ->capture_default_str();
    cmd->add_option("--frames", opts->frames,
                    "Render an image sequence of N frames, frame f at time T + f / fps; --out\n"
                    "then names the files with one %d or %0Nd (e.g. frame_%04d.png)")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    cmd->add_option("--fps", opts->fps, "Frames per second of the sequence")
        ->check(finiteNumber())
        ->check(CLI::Range(1e-3, 1e4))
        ->capture_default_str();
    cmd->add_flag("--quiet,-q", opts->quiet, "Print nothing on success");
    cmd->callback([&action, opts] { action = [opts] { return runRender(*opts); }; });
}

}  // namespace dermis::app
