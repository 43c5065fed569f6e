// dermis render: scene file → PNG (sRGB) or EXR (linear radiance before exposure and
// tone mapping), headless (README §Commands).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/AppScene.h"
#include "app/Commands.h"
#include "app/OutputFile.h"
#include "core/io/Image.h"
#include "core/physics/Error.h"
#include "core/render/Renderer.h"
#include "core/scene/View.h"
#include "platform/GlContext.h"

namespace dermis::app {

namespace {
struct RenderOptions {
    std::string scene;
    std::string out;
    int width = 0, height = 0;
    std::string view;
    std::vector<std::string> overrides;
    bool quiet = false;
};

int runRender(const RenderOptions& o) {
    const std::filesystem::path out = o.out;
    const std::string ext = lowerExtension(out);
    if (ext != ".png" && ext != ".exr")
        throw Error("{}: output must end in .png (sRGB) or .exr (linear radiance)", o.out);
    checkOutputFolder(out);

    std::vector<std::string> overrides = o.overrides;
    if (o.width > 0) overrides.push_back("render.width=" + std::to_string(o.width));
    if (o.height > 0) overrides.push_back("render.height=" + std::to_string(o.height));
    if (!o.view.empty()) overrides.push_back("render.view=\"" + o.view + "\"");
    LoadedScene loaded = loadCommandScene(o.scene, overrides);

    const auto start = std::chrono::steady_clock::now();
    auto context = platform::createHeadlessContext();
    gl::ShaderLibrary library;
    withSceneContext(loaded, [&] {
        Renderer renderer(loaded.scene, library);
        renderer.render();
        if (ext == ".png")
            io::writePng(out, renderer.readOutput8());
        else
            io::writeExr(out, renderer.readRadiance());
    });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet)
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
    cmd->add_option("--width", opts->width, "Output width in pixels (overrides render.width)")
        ->check(CLI::Range(1, 16384));
    cmd->add_option("--height", opts->height, "Output height in pixels (overrides render.height)")
        ->check(CLI::Range(1, 16384));
    cmd->add_option(
        "--view", opts->view,
        "What to show (overrides render.view): " + viewGrammar() +
            ".\nr, g, b: one channel of the final image as grey; transmission: the light through\n"
            "thin parts alone; thickness: its thickness as exp(-0.5 t_mm) (white: thin);\n"
            "irradiance (level 0), blur:K (irradiance level K) and stretch (texels per mm, U red,\n"
            "V green): UV-space textures of the first object");
    addSetOption(cmd, opts->overrides);
    cmd->add_flag("--quiet,-q", opts->quiet, "Print nothing on success");
    cmd->callback([&action, opts] { action = [opts] { return runRender(*opts); }; });
}

}  // namespace dermis::app
