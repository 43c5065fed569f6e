// dermis gallery: every comparison of technique §9 that dermis can render, as panels that differ
// from one baseline in one knob, with difference images, measured figures, a static page
// (index.html), a contact sheet (sheet.png) and gallery.json (docs/gallery.md).
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "AppScene.h"
#include "Commands.h"
#include "OutputFile.h"
#include "ReferenceScene.h"
#include "dermis/asset/Image.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/metrics/Flip.h"
#include "dermis/physics/Fit.h"
#include "dermis/physics/GaussianSum.h"
#include "dermis/physics/MaterialPresets.h"
#include "dermis/platform/GlContext.h"
#include "dermis/render/Renderer.h"
#include "dermis/tools/FitPlot.h"
#include "dermis/tools/Gallery.h"
#include "dermis/tools/ProfileJson.h"

namespace dermis::app {

namespace {

namespace fs = std::filesystem;
using namespace tools::gallery;
using tools::FitPlotData;
using tools::fitPlotImage;
using tools::profileJson;

struct GalleryOptions {
    std::string out = "gallery";
    int size = 512;
    std::string only;
    bool onlyGiven = false;
    std::string scene;
    std::vector<std::string> overrides;
    bool quiet = false;
};

// Single-quotes an argument for a POSIX shell when it needs it.
std::string shellQuote(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789._-/=:,+") == std::string::npos)
        return s;
    std::string r = "'";
    for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return r + "'";
}

// The path as the recorded commands name it: relative to the current folder when it lies
// below it, else absolute.
std::string recordedPath(const fs::path& path) {
    std::error_code ec;
    const fs::path abs = fs::absolute(path, ec).lexically_normal();
    const fs::path rel = abs.lexically_relative(fs::current_path(ec));
    if (!rel.empty() && *rel.begin() != "..") return rel.string();
    return abs.string();
}

// One line of progress on stderr: a bar on a terminal, plain lines otherwise.
class Progress {
public:
    Progress(int total, bool quiet) : mTotal(total), mQuiet(quiet), mTty(isatty(2) != 0) {}
    void step(const std::string& what) {
        ++mDone;
        if (mQuiet) return;
        if (mTty) {
            constexpr int kWidth = 30;
            const int filled = mTotal ? mDone * kWidth / mTotal : kWidth;
            std::fprintf(
                stderr, "\r[%s%s] %d/%d %-40.40s", std::string(size_t(filled), '#').c_str(),
                std::string(size_t(kWidth - filled), '.').c_str(), mDone, mTotal, what.c_str());
            if (mDone == mTotal) std::fputc('\n', stderr);
        } else {
            std::fprintf(stderr, "dermis gallery: %d/%d %s\n", mDone, mTotal, what.c_str());
        }
        std::fflush(stderr);
    }

private:
    int mTotal, mDone = 0;
    bool mQuiet, mTty;
};

std::string profileText(const physics::FitResult& fit) {
    return profileJson(fit.gaussians).dump();
}

physics::FitResult fitTable(int count) {
    physics::FitOptions options;
    options.count = count;
    return physics::fitGaussians(
        physics::gaussianSumTarget(physics::gpuGems3SkinProfile(), "GPU Gems 3 table"), options);
}

// Row 5: exactly what `dermis fit --preset marble-notebook --count K --fit-channel g --plot`
// computes and draws.
struct FitPanel {
    physics::FitResult result;
    Image8 image;
    std::string command;
};
FitPanel marbleFit(int count, const std::string& file) {
    const physics::MaterialPreset* preset = physics::findMaterialPreset("marble-notebook");
    if (!preset) throw Error("gallery: the marble-notebook preset is missing");
    physics::FitOptions options;
    options.count = count;
    options.fitChannel[0] = options.fitChannel[2] = false;
    FitPanel p;
    p.result = physics::fitGaussians(physics::dipoleTarget(preset->medium), options);
    FitPlotData plot;
    plot.title = fmt::format(
        "dipole (preset marble-notebook): {} Gaussians, rel. RMS error {:.2f} / {:.2f} / {:.2f} %",
        count, 100 * p.result.relativeRmsError.x, 100 * p.result.relativeRmsError.y,
        100 * p.result.relativeRmsError.z);
    plot.radiiMm = p.result.radiiMm;
    plot.target = p.result.target;
    for (double r : p.result.radiiMm) plot.fit.push_back(p.result.gaussians.evaluate(r));
    p.image = fitPlotImage(plot);
    p.command = fmt::format(
        "dermis fit --preset marble-notebook --count {} --fit-channel g --plot {}", count, file);
    return p;
}

std::string percent(double v) {
    return fmt::format("{:.2f} %", v);
}

int runGallery(const GalleryOptions& o, const std::string& invocation) {
    const auto start = std::chrono::steady_clock::now();
    const fs::path outDir = o.out;
    // Every output check before the work (minutes of rendering): the longest name the
    // gallery writes inside the folder must fit, the folder must be creatable and writable.
    checkOutputPathLength(outDir / "row-18-difference.png", "--out ");
    if (fs::exists(outDir) && !fs::is_directory(outDir))
        throw Error("{}: --out names a file, not a folder", o.out);
    {
        const fs::path parent = fs::absolute(outDir).lexically_normal().parent_path();
        if (!fs::is_directory(parent))
            throw Error("{}: --out folder's parent '{}' does not exist", o.out, parent.string());
    }
    const bool createdOut = !fs::exists(outDir);
    {
        std::error_code ec;
        fs::create_directories(outDir, ec);
        if (ec) throw Error("{}: cannot create the --out folder: {}", o.out, ec.message());
        checkOutputFolder(outDir / "gallery.json", "--out ");
    }
    // A run that fails after this leaves no empty folder of its own making behind.
    struct RemoveIfEmpty {
        fs::path dir;
        bool armed;
        ~RemoveIfEmpty() {
            std::error_code ec;
            if (armed && fs::is_empty(dir, ec)) fs::remove(dir, ec);
        }
    } removeIfEmpty{outDir, createdOut};

    // The scenes: the given one for every row, or the checkout's head and back-lit head.
    fs::path sceneFile, backlitFile;
    if (!o.scene.empty()) {
        sceneFile = backlitFile = o.scene;
    } else {
        const fs::path scenes = fs::path(DERMIS_SOURCE_DIR) / "scenes";
        sceneFile = scenes / "head.json";
        backlitFile = scenes / "head-backlit.json";
        for (const fs::path& f : {sceneFile, backlitFile})
            if (!fs::is_regular_file(f))
                throw Error(
                    "{}: the gallery's default scene is not beside this build's sources; "
                    "pass --scene",
                    f.string());
    }
    const std::string sceneText = recordedPath(sceneFile);
    const std::string backlitText = recordedPath(backlitFile);

    // What the rows depend on: the material, the camera, the painted maps, the fits.
    LoadedScene base = loadCommandScene(sceneFile.string(), o.overrides);
    if (base.scene.objects.empty())
        throw Error("{}: the scene has no objects to compare", base.sourceName);
    RowContext context;
    context.material = base.scene.objects[0].material;
    if (context.material.find_first_of(".[") != std::string::npos)
        throw Error("{}: material '{}' cannot be addressed by --set (its name has '.' or '[')",
                    base.sourceName, context.material);
    context.backlitScene = backlitText;
    context.perspective = base.scene.camera.projection == Projection::Perspective;
    context.fovYDeg = base.scene.camera.fovYDeg;
    {
        const MaterialDesc& m = base.scene.materials.at(context.material);
        context.hasPaintedSpecular = !m.specularMap.empty() || !m.roughnessMap.empty();
        double mean = 1.0;
        if (!m.specularMap.empty()) {
            const Image8 map = io::loadImage8(m.specularMap, 1);
            double sum = 0.0;
            for (uint8_t v : map.pixels) sum += v / 255.0;
            mean = map.pixels.empty() ? 1.0 : sum / double(map.pixels.size());
        }
        context.constantRhoS = m.specular.rhoS * mean;
    }
    const physics::FitResult one = fitTable(1), three = fitTable(3);
    const physics::FitResult dipole = [] {
        const physics::MaterialPreset* skin1 = physics::findMaterialPreset("skin1");
        if (!skin1) throw Error("gallery: the skin1 preset is missing");
        physics::FitOptions options;
        options.count = 6;
        return physics::fitGaussians(physics::dipoleTarget(skin1->medium), options);
    }();
    context.oneGaussianProfile = profileText(one);
    context.threeGaussianProfile = profileText(three);
    context.dipoleProfile = profileText(dipole);

    const std::vector<Row> allRows = rows(context);
    std::vector<int> selected;
    // --only '' is an empty list, not "all rows".
    if (o.onlyGiven) selected = parseRowList(o.only, "--only " + o.only);
    auto wanted = [&](int n) {
        return selected.empty() || std::find(selected.begin(), selected.end(), n) != selected.end();
    };
    std::vector<const Row*> renderRows, pending;
    int panelCount = 0;
    for (const Row& r : allRows) {
        if (!wanted(r.number)) continue;
        if (!r.pending.empty()) {
            pending.push_back(&r);
        } else {
            renderRows.push_back(&r);
            panelCount += int(r.panels.size());
        }
    }

    const std::vector<std::string> baseline = baselineKnobs(context.material, o.size);
    std::string baselineText, userText;
    for (const auto& s : baseline) baselineText += "--set " + shellQuote(s) + "\n";
    for (const auto& s : o.overrides) userText += "--set " + shellQuote(s) + "\n";

    auto glContext = platform::createHeadlessContext();
    gl::ShaderLibrary library;
    std::unique_ptr<Renderer> renderer;
    Progress progress(panelCount, o.quiet);

    std::vector<RowResult> results;
    // Renders of each configuration (scene + assignments), to check that equal
    // configurations give equal bytes however the renderer got there.
    struct RenderedPanel {
        std::string configuration;  // scene + every assignment, one per line
        size_t panel, row;          // into results
    };
    std::vector<RenderedPanel> configurations;
    std::string baselineKey;
    results.reserve(renderRows.size());
    for (const Row* row : renderRows) {
        RowResult result;
        result.row = row;
        std::vector<FitPanel> fits;
        for (const Panel& p : row->panels) {
            const std::string file =
                fmt::format("row{:02d}-{}.png", row->number, char(std::tolower(p.letter[0])));
            PanelResult panel;
            panel.file = file;
            if (p.fitCount > 0) {
                FitPanel fit = marbleFit(p.fitCount, file);
                panel.image = fit.image;
                panel.command = fit.command;
                fits.push_back(std::move(fit));
            } else {
                std::vector<std::string> sets = baseline;
                sets.insert(sets.end(), o.overrides.begin(), o.overrides.end());
                sets.insert(sets.end(), p.knob.begin(), p.knob.end());
                const std::string scenePath = p.scene.empty()          ? sceneFile.string()
                                              : p.scene == backlitText ? backlitFile.string()
                                                                       : p.scene;
                const std::string sceneShown = p.scene.empty() ? sceneText : p.scene;
                const LoadedScene loaded = loadCommandSceneQuietly(scenePath, sets);
                if (p.referenceSpp > 0) {
                    // The same configuration path traced (docs/reference.md); the page's
                    // command writes the EXR, the panel is it through the output pass.
                    panel.command = fmt::format("dermis reference {} --spp {} --out {}.exr",
                                                shellQuote(sceneShown), p.referenceSpp,
                                                file.substr(0, file.size() - 4));
                    for (const auto& s : sets) panel.command += " --set " + shellQuote(s);
                    withSceneContext(loaded, [&] {
                        const ReferenceWorld world = buildReferenceWorld(loaded.scene, 0.0);
                        reference::ReferenceOptions options;
                        options.samplesPerPixel = p.referenceSpp;
                        options.environment = world.environment;
                        const ImageF radiance =
                            *reference::renderReference(loaded.scene, world.objects, options);
                        panel.image = displayImage(radiance, loaded.scene.render);
                    });
                    result.panels.push_back(std::move(panel));
                    progress.step(fmt::format("row {} {}", row->number, p.letter));
                    continue;
                }
                panel.command = "dermis render " + shellQuote(sceneShown) + " --out " + file;
                for (const auto& s : sets) panel.command += " --set " + shellQuote(s);
                withSceneContext(loaded, [&] {
                    if (!renderer)
                        renderer = std::make_unique<Renderer>(loaded.scene, library);
                    else
                        renderer->setScene(loaded.scene);
                    renderer->render();
                    panel.image = renderer->readOutput8();
                });
                std::string key = sceneShown;
                for (const auto& s : sets) key += "\n" + s;
                if (p.knob.empty() && p.scene.empty()) baselineKey = key;
                configurations.push_back({key, result.panels.size(), results.size()});
            }
            result.panels.push_back(std::move(panel));
            progress.step(fmt::format("row {} {}", row->number, p.letter));
        }

        // The figures of the row.
        const Image8& a = result.panels[0].image;
        const Image8& b = result.panels[1].image;
        // The row's own figure first, then the difference every row has.
        std::vector<FigureValue> generic;
        auto add = [&](std::string name, std::string value) {
            result.figures.push_back({std::move(name), std::move(value)});
        };
        if (row->figure == Figure::FitError) {
            for (size_t i = 0; i < fits.size(); ++i)
                add(fmt::format("{}: {}-term fit, rel. RMS error (green)", row->panels[i].letter,
                                row->panels[i].fitCount),
                    percent(100.0 * fits[i].result.relativeRmsError.y));
        } else {
            const Difference d = difference(a, b);
            result.differenceScale = d.scale;
            result.differenceImage = differenceImage(a, b, d.scale);
            result.differenceFile = fmt::format("row{:02d}-diff.png", row->number);
            generic = {{"mean |A - B| (8-bit levels)", fmt::format("{:.3f}", d.meanAbs)},
                       {"pixels changed by more than 2 levels", percent(d.changedPercent)},
                       {"largest difference (levels)", fmt::format("{:.0f}", d.maxAbs)}};
            switch (row->figure) {
                case Figure::Detail:
                    for (size_t i = 0; i < result.panels.size(); ++i)
                        add(row->panels[i].letter + ": detail, mean |Laplacian of luma|",
                            fmt::format("{:.3f}", detail(result.panels[i].image)));
                    break;
                case Figure::Luminance:
                    for (size_t i = 0; i < result.panels.size(); ++i)
                        add(row->panels[i].letter + ": mean luma (8-bit levels)",
                            fmt::format("{:.2f}", meanLuma(result.panels[i].image)));
                    break;
                case Figure::Silhouette: {
                    const int band = std::max(2, o.size / 64);
                    const Silhouette s = silhouette(a, b, band);
                    add(fmt::format("mean |luma A - B| within {} px of the silhouette", band),
                        fmt::format("{:.3f}", s.bandMeanAbs));
                    add("mean |luma A - B| inside", fmt::format("{:.3f}", s.interiorMeanAbs));
                    break;
                }
                case Figure::Transmitted: {
                    const Transmitted t = transmitted(a, b);
                    add("pixels brighter in B (transmission)", percent(t.percent));
                    add("mean B - A there, R / G / B (levels)",
                        fmt::format("{:.1f} / {:.1f} / {:.1f}", t.red, t.green, t.blue));
                    break;
                }
                case Figure::Flip: {
                    // LDR-FLIP of the displayed panels, as `dermis compare` on the PNGs.
                    add("LDR-FLIP of A against B (0: identical)",
                        fmt::format(
                            "{:.4f}",
                            metrics::ldrFlip(asset::fromSrgb8(b), asset::fromSrgb8(a)).mean));
                    if (result.panels.size() > 2)
                        add("LDR-FLIP of C against B",
                            fmt::format("{:.4f}",
                                        metrics::ldrFlip(asset::fromSrgb8(b),
                                                         asset::fromSrgb8(result.panels[2].image))
                                            .mean));
                    break;
                }
                case Figure::Seams:
                    add("A: object darker than B by > 4 levels", percent(darkerPercent(a, b)));
                    if (result.panels.size() > 2)
                        add("C: object darker than B by > 4 levels",
                            percent(darkerPercent(result.panels[2].image, b)));
                    break;
                default:
                    break;
            }
            // Coefficients of the fitted profiles, so the page says what A was.
            if (row->number == 4)
                add("A's fit vs the table, rel. RMS error R / G / B",
                    fmt::format("{:.1f} / {:.1f} / {:.1f} %", 100 * one.relativeRmsError.x,
                                100 * one.relativeRmsError.y, 100 * one.relativeRmsError.z));
            if (row->number == 13)
                add("A's 3-term fit vs the table, rel. RMS error R / G / B",
                    fmt::format("{:.1f} / {:.1f} / {:.1f} %", 100 * three.relativeRmsError.x,
                                100 * three.relativeRmsError.y, 100 * three.relativeRmsError.z));
            if (row->number == 6)
                add("A's 6-term fit vs the skin1 dipole, rel. RMS error R / G / B",
                    fmt::format("{:.1f} / {:.1f} / {:.1f} %", 100 * dipole.relativeRmsError.x,
                                100 * dipole.relativeRmsError.y, 100 * dipole.relativeRmsError.z));
            result.figures.insert(result.figures.end(), generic.begin(), generic.end());
        }
        results.push_back(std::move(result));
    }

    // Equal configurations rendered on different paths must agree (setScene from any
    // previous panel vs any other).
    std::map<std::string, std::vector<const Image8*>> byConfiguration;
    for (const RenderedPanel& c : configurations)
        byConfiguration[c.configuration].push_back(&results[c.row].panels[c.panel].image);
    bool identical = true;
    for (const auto& [key, images] : byConfiguration)
        for (const Image8* img : images)
            if (img->pixels != images.front()->pixels) identical = false;
    const int baselineRenders = baselineKey.empty() ? 0 : int(byConfiguration[baselineKey].size());

    PageInfo info;
    info.title = "dermis gallery";
    info.scene = sceneText;
    info.renderer = glContext->rendererName();
    info.baseline = baselineText;
    info.userSets = userText;
    info.sizePx = o.size;
    info.baselineRenders = baselineRenders;
    info.baselineIdentical = identical;
    info.command = invocation;

    // Everything rendered: now write (each file atomically) into the folder made above.
    nlohmann::ordered_json record;
    record["scene"] = sceneText;
    record["size"] = o.size;
    record["renderer"] = info.renderer;
    record["baseline"] = baseline;
    record["set"] = o.overrides;
    record["baseline_renders"] = baselineRenders;
    record["equal_configurations_identical"] = identical;
    record["rows"] = nlohmann::ordered_json::array();
    auto writeText = [&](const std::string& name, const std::string& text) {
        base::writeFileAtomic(
            outDir / name, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
    };
    for (const RowResult& r : results) {
        nlohmann::ordered_json row;
        row["number"] = r.row->number;
        row["title"] = r.row->title;
        row["panels"] = nlohmann::ordered_json::array();
        for (size_t i = 0; i < r.panels.size(); ++i) {
            io::writePng(outDir / r.panels[i].file, r.panels[i].image);
            row["panels"].push_back({{"letter", r.row->panels[i].letter},
                                     {"label", r.row->panels[i].label},
                                     {"file", r.panels[i].file},
                                     {"command", r.panels[i].command},
                                     {"knob", r.row->panels[i].knob}});
        }
        if (!r.differenceFile.empty()) {
            io::writePng(outDir / r.differenceFile, r.differenceImage);
            row["difference"] = {{"file", r.differenceFile}, {"scale", r.differenceScale}};
        }
        row["figures"] = nlohmann::ordered_json::object();
        for (const FigureValue& f : r.figures) row["figures"][f.name] = f.value;
        record["rows"].push_back(row);
    }
    record["pending"] = nlohmann::ordered_json::array();
    for (const Row* p : pending)
        record["pending"].push_back(
            {{"number", p->number}, {"title", p->title}, {"why", p->pending}});
    io::writePng(outDir / "sheet.png", contactSheet(results, pending, 128));
    writeText("gallery.json", record.dump(2) + "\n");
    writeText("index.html", indexHtml(info, results, pending));

    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!identical)
        std::fprintf(stderr,
                     "dermis gallery: warning: equal configurations rendered different bytes "
                     "(a renderer state bug); see gallery.json\n");
    if (!o.quiet)
        std::fprintf(stderr,
                     "dermis gallery: wrote %s/index.html: %zu rows (%d panels), %zu pending, in "
                     "%.1f s on %s\n",
                     o.out.c_str(), results.size(), panelCount, pending.size(), seconds,
                     info.renderer.c_str());
    return 0;
}

}  // namespace

void registerGalleryCommand(CLI::App& root, CommandAction& action) {
    auto opts = std::make_shared<GalleryOptions>();
    CLI::App* cmd = root.add_subcommand(
        "gallery",
        "Render the talk's and the chapter's comparisons (technique section 9): per row, panels A, "
        "B\n"
        "(and C) that differ from one baseline in one knob, the scaled difference |A - B| and a\n"
        "measured figure, as DIR/index.html (offline page), DIR/sheet.png (contact sheet) and\n"
        "DIR/gallery.json. Each panel's exact `dermis render` command is recorded on the page.\n"
        "The same command writes the same bytes. See docs/gallery.md.");
    cmd->add_option("--out,-o", opts->out, "Output folder (created; its parent must exist)")
        ->default_val("gallery");
    cmd->add_option("--size", opts->size, "Panel side in pixels")
        ->default_val(512)
        ->check(CLI::Range(16, 4096));
    cmd->add_option("--only", opts->only, "Rows to render, e.g. 3,7,12-14 (default: all)");
    cmd->add_option("--scene", opts->scene,
                    "Scene for every row (default: scenes/head.json, and scenes/head-backlit.json "
                    "for row 14)");
    addSetOption(cmd, opts->overrides);
    cmd->add_flag("--quiet,-q", opts->quiet, "No progress bar and no summary");
    cmd->callback([&action, opts, cmd] {
        opts->onlyGiven = cmd->get_option("--only")->count() > 0;
        std::string invocation = "dermis gallery --out " + shellQuote(opts->out) + " --size " +
                                 std::to_string(opts->size);
        if (opts->onlyGiven) invocation += " --only " + shellQuote(opts->only);
        if (!opts->scene.empty()) invocation += " --scene " + shellQuote(opts->scene);
        for (const auto& s : opts->overrides) invocation += " --set " + shellQuote(s);
        action = [opts, invocation] { return runGallery(*opts, invocation); };
    });
}

}  // namespace dermis::app
