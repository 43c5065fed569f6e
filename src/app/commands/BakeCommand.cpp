// dermis bake: precomputed maps from a mesh. `dermis bake ao` writes the ambient-occlusion
// map the scene key materials.*.ao_map reads (docs/ao-bake.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "AppScene.h"
#include "Commands.h"
#include "OutputFile.h"
#include "Progress.h"
#include "dermis/bake/AoBaker.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/io/mesh/MeshLoader.h"
#include "dermis/scene/SceneAssets.h"
#include "dermis/scene/SceneLoader.h"

namespace dermis::app {

namespace {
struct BakeAoOptions {
    std::string mesh;
    std::string out;
    bake::AoBakeOptions bake;
    // Read as text: CLI11 converts "-1" to an unsigned 2^64 − 1 without a word.
    std::string seed = "1";
    bool flipV = false;
    bool quiet = false;
};

int runBakeAo(const BakeAoOptions& o) {
    const uint64_t seed = parseSeed(o.seed);
    const std::filesystem::path out = o.out;
    if (base::lowerExtension(out) != ".png")
        throw Error("{}: output must end in .png (8-bit linear grey)", o.out);
    checkOutputFolder(out);

    // loadMesh throws "<file>: mesh has no TEXCOORD_0 / vt; ..." for a mesh without UVs,
    // which main prints as one line; the bake needs UVs for the same reason the renderer does.
    const auto start = std::chrono::steady_clock::now();
    // A relative name not found from the working folder is searched along DERMIS_ASSET_PATH,
    // as scene files' assets are.
    Mesh mesh = io::loadMesh(resolveAsset(o.mesh, std::filesystem::current_path(), "mesh"));
    if (o.flipV) flipTextureV(mesh);  // as the scene key objects[].flip_v does

    ProgressReporter reporter("baking AO", o.quiet);
    bake::AoBakeOptions options = o.bake;
    options.seed = seed;
    options.progress = [&reporter](double fraction) { reporter.update(fraction); };
    bake::AoBakeResult result;
    try {
        result = bake::computeAmbientOcclusion(mesh, options);
    } catch (...) {
        reporter.abandon();
        throw;
    }
    io::writePng(out, bake::toAo8(result.visibility));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet)
        std::fprintf(
            stderr,
            "dermis: wrote %s (%dx%d, %d rays per texel, %lld texels covered, %lld dilated, "
            "max distance %.4g, bias %.3g scene units) in %.2f s\n",
            o.out.c_str(), o.bake.sizeTexels, o.bake.sizeTexels, o.bake.raysPerTexel,
            static_cast<long long>(result.coveredTexels),
            static_cast<long long>(result.dilatedTexels), result.maxDistance, result.bias, seconds);
    return 0;
}
}  // namespace

void registerBakeCommand(CLI::App& root, CommandAction& action) {
    CLI::App* bakeCmd = root.add_subcommand("bake", "Precompute maps from a mesh (see 'bake ao')");
    bakeCmd->require_subcommand(1);

    auto opts = std::make_shared<BakeAoOptions>();
    CLI::App* ao = bakeCmd->add_subcommand(
        "ao",
        "Bake ambient occlusion into the mesh's UV space: per texel, the cosine-weighted\n"
        "fraction of the hemisphere from which a ray escapes the mesh (1 = open, 0 = enclosed),\n"
        "as an 8-bit linear grey PNG for materials.*.ao_map. The mesh needs UVs and normals.\n"
        "Embree rays; see docs/ao-bake.md.");
    ao->add_option("mesh", opts->mesh,
                   "Mesh file (.glb, .gltf or .obj) with TEXCOORD_0 / vt; a relative name is also\n"
                   "searched along DERMIS_ASSET_PATH")
        ->required();
    ao->add_option("--out,-o", opts->out, "Output map: FILE.png")->required();
    ao->add_option("--size", opts->bake.sizeTexels, "Map width and height in texels")
        ->check(CLI::Range(1, bake::kMaxAoSizeTexels))
        ->capture_default_str();
    ao->add_option("--rays", opts->bake.raysPerTexel, "Rays per texel (noise σ ≤ 0.5/sqrt(rays))")
        ->check(CLI::Range(1, bake::kMaxAoRaysPerTexel))
        ->capture_default_str();
    ao->add_option("--max-distance", opts->bake.maxDistance,
                   "Hits farther than this do not occlude, scene units; 0 = half the bounding-box\n"
                   "diagonal")
        ->check(finiteNumber())
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    ao->add_option(
          "--bias", opts->bake.bias,
          "Ray origin offset along the normal, scene units; 0 = 1e-4 x bounding-box diagonal")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    ao->add_option("--dilate", opts->bake.dilateTexels, "Texels filled past chart borders")
        ->check(CLI::Range(0, bake::kMaxAoDilateTexels))
        ->capture_default_str();
    ao->add_option("--seed", opts->seed,
                   "Random seed, an integer from 0 to 2^64 - 1 (same seed, same map)")
        ->capture_default_str();
    ao->add_option("--threads", opts->bake.threads,
                   "Worker threads; 0 = all cores (same map either way)")
        ->check(CLI::Range(0, 1024))
        ->capture_default_str();
    ao->add_flag(
        "--flip-v", opts->flipV,
        "The mesh's UVs have v = 0 at the image bottom (scene key objects[].flip_v); flip v");
    ao->add_flag("--quiet,-q", opts->quiet, "Print nothing on success (no progress either)");
    ao->callback([&action, opts] { action = [opts] { return runBakeAo(*opts); }; });
}

}  // namespace dermis::app
