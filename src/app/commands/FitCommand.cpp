// dermis fit: a sum of Gaussians fitted to a physically based diffusion profile (dipole,
// multipole or layered; technique §2.2–§2.3, §2.6), printed as a table and written as a scene
// profile object (`materials.X.profile`) and/or a plot. docs/profiles.md explains it.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "Commands.h"
#include "OutputFile.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/base/JsonDepth.h"
#include "dermis/base/MessageText.h"
#include "dermis/physics/Fit.h"
#include "dermis/physics/MaterialPresets.h"
#include "dermis/tools/FitParams.h"
#include "dermis/tools/FitPlot.h"
#include "dermis/tools/ProfileJson.h"

namespace dermis::app {

namespace {

using json = nlohmann::json;
using namespace dermis::physics;
using tools::FitPlotData;
using tools::ModelParams;
using tools::parseModel;
using tools::profileJson;
using tools::readParamsFile;
using tools::writeFitPlot;

struct FitCliOptions {
    std::string preset, model, params;
    std::string sigmaA, sigmaS;  // "R,G,B" or one value
    double eta = 1.3;
    std::string thickness;  // mm or "inf"
    std::vector<std::string> layers;
    int dipolePairs = kAutoDipolePairs;
    int count = 4;
    double rangeMm = 10.0, stepMm = 0.02;
    bool matchRd = false;
    std::string fitChannels = "rgb";
    int maxIterations = 200;
    std::string jsonOut, plotOut;
    bool listPresets = false, quiet = false;
    // Which options were given (CLI11 counts), to tell an override from a default.
    CLI::Option *etaOption = nullptr, *dipolesOption = nullptr;
};

// ---- parsing helpers -------------------------------------------------------------

double parseNumber(const std::string& text, const std::string& what) {
    double v = 0.0;
    const char* end = text.data() + text.size();
    const char* begin = text.data();
    while (begin < end && *begin == ' ') ++begin;
    if (begin < end && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    if (ec != std::errc() || ptr != end || begin == end)
        throw Error("{}: expected a number, got '{}'", what, text);
    return v;
}

// "R,G,B" or a single value for all three channels.
glm::dvec3 parseRgb(const std::string& text, const std::string& what) {
    std::vector<double> v;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        v.push_back(parseNumber(text.substr(start, comma - start), what));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (v.size() == 1) return glm::dvec3(v[0]);
    if (v.size() != 3)
        throw Error("{}: expected R,G,B (three numbers) or one number, got '{}'", what, text);
    return {v[0], v[1], v[2]};
}

double parseThickness(const std::string& text, const std::string& what) {
    if (text == "inf" || text == "infinite") return kSemiInfinite;
    return parseNumber(text, what);
}

const char* modelName(ProfileModel m) {
    switch (m) {
        case ProfileModel::Dipole:
            return "dipole";
        case ProfileModel::Multipole:
            return "multipole";
        case ProfileModel::Layers:
            return "layers";
    }
    return "?";
}

// --layer SIGMA_A/SIGMA_S_PRIME/ETA/THICKNESS, each colour value R,G,B or one number.
Layer parseLayerOption(const std::string& text, size_t index) {
    const std::string what = fmt::format("--layer #{}", index + 1);
    std::vector<std::string> parts;
    size_t start = 0;
    while (true) {
        const size_t slash = text.find('/', start);
        parts.push_back(text.substr(start, slash - start));
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    if (parts.size() != 4)
        throw Error(
            "{}: expected SIGMA_A/SIGMA_S_PRIME/ETA/THICKNESS_MM (4 fields separated by "
            "'/'), got '{}'",
            what, text);
    Layer l;
    l.medium.sigmaAPerMm = parseRgb(parts[0], what + " sigma_a");
    l.medium.sigmaSPrimePerMm = parseRgb(parts[1], what + " sigma_s_prime");
    l.medium.eta = parseNumber(parts[2], what + " eta");
    l.thicknessMm = parseThickness(parts[3], what + " thickness");
    return l;
}

// ---- resolve the model -----------------------------------------------------------

struct ResolvedModel {
    ProfileModel model = ProfileModel::Dipole;
    ScatteringMedium medium;
    double thicknessMm = kSemiInfinite;
    int dipolePairs = kAutoDipolePairs;
    std::vector<Layer> layers;
    std::string name;    // "preset marble", "params.json", "options"
    std::string source;  // citation of a preset
};

ResolvedModel resolveModel(const FitCliOptions& o) {
    ModelParams p;
    ResolvedModel r;
    if (!o.preset.empty() && !o.params.empty())
        throw Error("fit: give --preset or --params, not both");
    if (!o.preset.empty()) {
        const MaterialPreset* preset = findMaterialPreset(o.preset);
        if (!preset)
            throw Error("fit: unknown preset '{}' (one of: {})", o.preset, materialPresetNames());
        // A dipole preset leaves the model to inference, so that adding --thickness makes
        // it the multipole of a slab of that material.
        if (preset->model != ProfileModel::Dipole) p.model = preset->model;
        if (preset->model == ProfileModel::Layers) {
            p.layers = preset->layers;
        } else {
            p.sigmaA = preset->medium.sigmaAPerMm;
            p.sigmaS = preset->medium.sigmaSPrimePerMm;
            p.eta = preset->medium.eta;
            if (preset->model == ProfileModel::Multipole) p.thicknessMm = preset->thicknessMm;
        }
        r.name = "preset " + preset->name;
        r.source = preset->source;
    } else if (!o.params.empty()) {
        p = readParamsFile(o.params);
        r.name = o.params;
    } else {
        r.name = "command-line parameters";
    }

    // Command-line values override the preset's or the file's.
    if (!o.sigmaA.empty()) p.sigmaA = parseRgb(o.sigmaA, "--sigma-a");
    if (!o.sigmaS.empty()) p.sigmaS = parseRgb(o.sigmaS, "--sigma-s");
    if (o.etaOption && o.etaOption->count() > 0) p.eta = o.eta;
    if (!o.thickness.empty()) p.thicknessMm = parseThickness(o.thickness, "--thickness");
    if (o.dipolesOption && o.dipolesOption->count() > 0) p.dipolePairs = o.dipolePairs;
    if (!o.layers.empty()) {
        if (!p.layers.empty())
            throw Error("fit: --layer cannot be combined with the layers of {}", r.name);
        for (size_t i = 0; i < o.layers.size(); ++i)
            p.layers.push_back(parseLayerOption(o.layers[i], i));
    }

    if (!o.model.empty())
        r.model = parseModel(o.model, "--model");
    else if (p.model)
        r.model = *p.model;
    else if (!p.layers.empty())
        r.model = ProfileModel::Layers;
    else if (p.thicknessMm && *p.thicknessMm != kSemiInfinite)
        r.model = ProfileModel::Multipole;
    else
        r.model = ProfileModel::Dipole;

    if (p.dipolePairs) {
        if (*p.dipolePairs != kAutoDipolePairs &&
            (*p.dipolePairs < 0 || *p.dipolePairs > kMaxDipolePairs))
            throw Error("fit: --dipoles must be -1 (automatic) or in [0, {}], got {}",
                        kMaxDipolePairs, *p.dipolePairs);
        r.dipolePairs = *p.dipolePairs;
    }
    if (r.model == ProfileModel::Layers) {
        if (p.layers.empty())
            throw Error(
                "fit: --model layers needs --layer options, a layered --preset or --params "
                "with \"layers\"");
        if (p.sigmaA || p.sigmaS || p.thicknessMm || (o.etaOption && o.etaOption->count() > 0))
            throw Error(
                "fit: --sigma-a, --sigma-s, --eta and --thickness do not apply to --model "
                "layers; give the coefficients per layer");
        r.layers = p.layers;
        return r;
    }
    if (!p.layers.empty())
        throw Error("fit: layers were given but the model is {}; use --model layers",
                    modelName(r.model));
    const bool fromFile = !o.params.empty();
    if (!p.sigmaA) {
        if (fromFile)
            throw Error("fit: sigma_a is required for model {} (in the file or as --sigma-a)",
                        modelName(r.model));
        throw Error("fit: --sigma-a is required for --model {} (or use --preset or --params)",
                    modelName(r.model));
    }
    if (!p.sigmaS) {
        if (fromFile)
            throw Error("fit: sigma_s_prime is required for model {} (in the file or as --sigma-s)",
                        modelName(r.model));
        throw Error("fit: --sigma-s is required for --model {} (or use --preset or --params)",
                    modelName(r.model));
    }
    r.medium = ScatteringMedium{*p.sigmaA, *p.sigmaS, p.eta.value_or(1.3)};
    if (r.model == ProfileModel::Multipole) {
        if (!p.thicknessMm || *p.thicknessMm == kSemiInfinite)
            throw Error(fromFile
                            ? "fit: model multipole needs a finite thickness_mm (or --thickness)"
                            : "fit: --model multipole needs a finite --thickness (mm)");
        r.thicknessMm = *p.thicknessMm;
    } else if (p.thicknessMm && *p.thicknessMm != kSemiInfinite) {
        throw Error(fromFile
                        ? "fit: thickness_mm (--thickness) applies to model multipole, not dipole"
                        : "fit: --thickness applies to --model multipole, not dipole");
    }
    return r;
}

FitTarget makeTarget(const ResolvedModel& m) {
    switch (m.model) {
        case ProfileModel::Dipole:
            return dipoleTarget(m.medium, "dipole");
        case ProfileModel::Multipole:
            return multipoleTarget(m.medium, m.thicknessMm, m.dipolePairs, "multipole");
        case ProfileModel::Layers: {
            LayeredOptions lo;
            lo.dipolePairs = m.dipolePairs;
            return layeredTarget(std::make_shared<const LayeredProfile>(m.layers, lo, "layers"),
                                 "layers");
        }
    }
    throw Error("fit: unknown model");
}

// ---- output ----------------------------------------------------------------------

std::string rgbText(const glm::dvec3& v) {
    return fmt::format("{:g}, {:g}, {:g}", v.x, v.y, v.z);
}

void checkOutputPath(const std::string& path, const char* option) {
    const std::filesystem::path p = path;
    checkOutputFolder(p, std::string(option) + " ");
    if (std::filesystem::is_directory(p))
        throw Error("{}: {} names a folder, not a file", path, option);
}

void printModel(const ResolvedModel& m) {
    fmt::print("dermis fit: {} profile from {}\n", modelName(m.model), m.name);
    if (!m.source.empty()) fmt::print("  source: {}\n", m.source);
    auto medium = [](const ScatteringMedium& s, const std::string& indent) {
        fmt::print("{}sigma_a  (1/mm)  {}\n", indent, rgbText(s.sigmaAPerMm));
        fmt::print("{}sigma_s' (1/mm)  {}\n", indent, rgbText(s.sigmaSPrimePerMm));
        fmt::print("{}eta             {:g}\n", indent, s.eta);
    };
    if (m.model == ProfileModel::Layers) {
        for (size_t i = 0; i < m.layers.size(); ++i) {
            const double d = m.layers[i].thicknessMm;
            fmt::print(
                "  layer {} ({}):\n", i + 1,
                d == kSemiInfinite ? std::string("semi-infinite") : fmt::format("{:g} mm", d));
            medium(m.layers[i].medium, "    ");
        }
    } else {
        medium(m.medium, "  ");
        if (m.model == ProfileModel::Multipole)
            fmt::print("  thickness (mm)  {:g}\n", m.thicknessMm);
    }
}

void printResult(const FitResult& r, const FitOptions& o, double errorRadiusMm) {
    const char* drive =
        o.fitChannel[0] && o.fitChannel[1] && o.fitChannel[2] ? "R, G and B" : nullptr;
    std::string drivers;
    if (!drive) {
        for (int c = 0; c < 3; ++c)
            if (o.fitChannel[c]) drivers += (drivers.empty() ? "" : "+") + std::string(1, "RGB"[c]);
        drivers += " (other channels: NNLS weights for those variances)";
    }
    fmt::print(
        "fit: {} Gaussians, variances shared by R, G, B and driven by {};\n"
        "     radially weighted least squares on r = 0 .. {:g} mm, step {:g} mm ({} samples){}\n",
        o.count, drive ? drive : drivers.c_str(), r.radiiMm.back(), o.stepMm, r.radiiMm.size(),
        o.matchTotalReflectance ? "; sum of weights = R_d per channel" : "");
    fmt::print("\n term  variance (mm^2)  sigma (mm)       w_R       w_G       w_B\n");
    for (size_t i = 0; i < r.gaussians.terms.size(); ++i) {
        const auto& t = r.gaussians.terms[i];
        fmt::print(" {:>4}  {:>15.6g}  {:>10.5g}  {:>8.5f}  {:>8.5f}  {:>8.5f}\n", i + 1,
                   t.varianceMm2, std::sqrt(t.varianceMm2), t.weightsRgb.x, t.weightsRgb.y,
                   t.weightsRgb.z);
    }
    auto row = [](const std::string& label, const glm::dvec3& v, bool percent) {
        if (percent)
            fmt::print(" {:<40} {:>7.3f} % {:>7.3f} % {:>7.3f} %\n", label, 100 * v.x, 100 * v.y,
                       100 * v.z);
        else
            fmt::print(" {:<40} {:>9.4f} {:>9.4f} {:>9.4f}\n", label, v.x, v.y, v.z);
    };
    fmt::print("\n {:<40} {:>9} {:>9} {:>9}\n", "", "red", "green", "blue");
    row(fmt::format("relative RMS error (r = 0 .. {:.0f} mm)", errorRadiusMm), r.relativeRmsError,
        true);
    row("relative RMS error on the fit samples", r.sampledRmsError, true);
    row("R_d of the model", r.targetTotalReflectance, false);
    row("R_d of the fit (sum of weights)", r.fitTotalReflectance, false);
    fmt::print(" time {:.3f} s ({} starts, {} Levenberg-Marquardt iterations)\n", r.seconds,
               r.starts, r.iterations);
}

int runFit(const FitCliOptions& o) {
    if (o.listPresets) {
        fmt::print("{:<16} {:<10} {}\n", "preset", "model", "description / source");
        for (const auto& p : materialPresets())
            fmt::print("{:<16} {:<10} {}\n{:<27} {}\n", p.name, modelName(p.model), p.description,
                       "", p.source);
        return 0;
    }

    FitOptions fit;
    fit.count = o.count;
    fit.rangeMm = o.rangeMm;
    fit.stepMm = o.stepMm;
    fit.matchTotalReflectance = o.matchRd;
    fit.maxIterations = o.maxIterations;
    if (o.fitChannels.empty() || o.fitChannels.find_first_not_of("rgb") != std::string::npos)
        throw Error("fit: --fit-channel must be rgb or a subset of the letters r, g, b, got '{}'",
                    o.fitChannels);
    for (int c = 0; c < 3; ++c)
        fit.fitChannel[c] = o.fitChannels.find("rgb"[c]) != std::string::npos;
    fit.validate();

    // Check the outputs before the work, so a bad path fails fast and writes nothing.
    if (!o.jsonOut.empty()) checkOutputPath(o.jsonOut, "--json");
    if (!o.plotOut.empty()) {
        const std::string ext = base::lowerExtension(o.plotOut);
        if (ext != ".png" && ext != ".svg")
            throw Error("{}: --plot must end in .png or .svg", o.plotOut);
        checkOutputPath(o.plotOut, "--plot");
    }

    // Every error about what a --params file gave starts with the file's name (the model's
    // own checks say "dipole: sigma_a must be ..." without it).
    const std::string paramsName = o.params.empty() ? std::string() : base::displayPath(o.params);
    auto naming = [&paramsName](auto&& step) {
        try {
            return step();
        } catch (const Error& e) {
            std::string_view msg = e.what();
            if (paramsName.empty() || msg.starts_with(paramsName + ": ")) throw;
            if (msg.starts_with("fit: ")) msg.remove_prefix(5);
            throw Error("{}: {}", paramsName, msg);
        }
    };
    const ResolvedModel model = naming([&] { return resolveModel(o); });
    const FitTarget target = naming([&] { return makeTarget(model); });
    const FitResult result = naming([&] { return fitGaussians(target, fit); });

    // A scene refuses a profile with a channel whose weights are all 0 (it cannot be
    // renormalised to sum 1), so --json refuses to write one.
    if (!o.jsonOut.empty()) {
        for (int c = 0; c < 3; ++c) {
            double sum = 0.0;
            bool finite = true;
            for (const auto& t : result.gaussians.terms) {
                sum += t.weightsRgb[c];
                finite = finite && std::isfinite(t.weightsRgb[c]);
            }
            const char* channel = c == 0 ? "red" : c == 1 ? "green" : "blue";
            if (!finite || !(sum > 0.0))
                throw Error(
                    "{}: the fitted {} weights are {} (the {} profile is 0 on the fit samples); "
                    "a scene cannot use the profile, so --json writes nothing",
                    paramsName.empty() ? std::string("fit") : paramsName, channel,
                    finite ? "all 0" : "not finite", channel);
        }
    }

    if (!o.quiet) {
        printModel(model);
        printResult(result, fit, result.errorRadiusMm);
    }

    if (!o.plotOut.empty()) {
        FitPlotData plot;
        plot.title = fmt::format("{} ({}): {} Gaussians, rel. RMS error {:.2f} / {:.2f} / {:.2f} %",
                                 modelName(model.model), model.name, fit.count,
                                 100 * result.relativeRmsError.x, 100 * result.relativeRmsError.y,
                                 100 * result.relativeRmsError.z);
        plot.radiiMm = result.radiiMm;
        plot.target = result.target;
        for (double r : result.radiiMm) plot.fit.push_back(result.gaussians.evaluate(r));
        writeFitPlot(o.plotOut, plot);
        if (!o.quiet) fmt::print(" wrote plot {}\n", o.plotOut);
    }
    if (!o.jsonOut.empty()) {
        const std::string text = profileJson(result.gaussians).dump(2) + "\n";
        base::writeFileAtomic(
            o.jsonOut, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
        if (!o.quiet)
            fmt::print(" wrote profile {} (use it as materials.NAME.profile in a scene)\n",
                       o.jsonOut);
    }
    std::fflush(stdout);
    return 0;
}

}  // namespace

void registerFitCommand(CLI::App& root, CommandAction& action) {
    auto o = std::make_shared<FitCliOptions>();
    CLI::App* cmd = root.add_subcommand(
        "fit",
        "Fit a sum of Gaussians (shared variances, per-channel weights) to a diffusion profile "
        "from\n"
        "physics: the dipole (technique §2.2), the multipole of a slab (technique §2.3) or a stack "
        "of layers\n"
        "combined by Kubelka-Munk in the frequency domain (technique §2.3). Minimises the "
        "radially\n"
        "weighted squared error (technique §2.6) by variable projection (non-negative least "
        "squares for\n"
        "the weights, Levenberg-Marquardt on log-variances from several geometric ladders). "
        "Prints\n"
        "the terms, the relative RMS error per channel and R_d; --json writes the profile object "
        "for\n"
        "a scene's materials.NAME.profile, --plot the curves. Units: mm, 1/mm, mm^2.\n"
        "See docs/profiles.md.");
    cmd->add_option(
        "--preset", o->preset,
        "Material preset (details: --list-presets):\n" + materialPresetNames() +
            ".\nSets the model and its parameters; --sigma-a, --sigma-s and --eta override\n"
            "those of a dipole preset, --thickness makes it a slab (multipole).");
    cmd->add_option(
        "--model", o->model,
        "dipole | multipole | layers. Default: layers when layers are given, multipole\n"
        "when a finite --thickness is given, else dipole (or the preset's/file's model).");
    cmd->add_option(
        "--params", o->params,
        "JSON file with the model parameters: {\"model\": \"dipole\"|\"multipole\"|\"layers\",\n"
        "\"sigma_a\": [r,g,b], \"sigma_s_prime\": [r,g,b], \"eta\": 1.3, \"thickness_mm\": 2,\n"
        "\"dipole_pairs\": N, \"layers\": [{\"sigma_a\": ..., \"sigma_s_prime\": ...,\n"
        "\"eta\": 1.4, \"thickness_mm\": 0.25 | \"inf\"}, ...]} (colour values may be one\n"
        "number; a layer's eta defaults to 1.4, the last layer's thickness to \"inf\").\n"
        "Command-line values override the file's.");
    cmd->add_option(
        "--sigma-a", o->sigmaA,
        "Absorption coefficient sigma_a in 1/mm, R,G,B or one value (dipole, multipole); > 0");
    cmd->add_option(
        "--sigma-s", o->sigmaS,
        "Reduced scattering coefficient sigma_s' = sigma_s (1 - g) in 1/mm, R,G,B or one\n"
        "value (dipole, multipole); > 0");
    o->etaOption =
        cmd->add_option("--eta", o->eta,
                        "Index of refraction relative to air, in (1, 3] (dipole, multipole)")
            ->default_val(1.3);
    cmd->add_option(
        "--thickness", o->thickness,
        "Slab thickness in mm for --model multipole; must exceed 1/(sigma_a + sigma_s')");
    cmd->add_option(
        "--layer", o->layers,
        "A layer for --model layers, top first, repeatable:\n"
        "SIGMA_A/SIGMA_S_PRIME/ETA/THICKNESS_MM with R,G,B or one value per coefficient,\n"
        "thickness 'inf' for a semi-infinite base (last layer only); e.g.\n"
        "--layer 0.5,0.9,1.9/4.78,6.08,9.21/1.4/0.25 --layer 0.04,0.5,0.9/2.4,3.0,4.6/1.4/inf");
    o->dipolesOption =
        cmd->add_option(
               "--dipoles", o->dipolePairs,
               "Multipole dipole pairs n (2n+1 pairs) per slab, 0..2000; -1: automatic (enough\n"
               "that the dropped images carry < 1e-9 of the flux)")
            ->default_val(kAutoDipolePairs);
    cmd->add_option("--count,-k", o->count,
                    fmt::format("Number of Gaussians K, 1..{}", kMaxGaussians))
        ->default_val(4);
    cmd->add_option("--range", o->rangeMm, "Fit samples r = 0 .. RANGE mm, (0, 200]")
        ->default_val(10.0);
    cmd->add_option("--step", o->stepMm, "Sample spacing in mm (5 to 20001 samples)")
        ->default_val(0.02);
    cmd->add_flag(
        "--match-rd", o->matchRd,
        "Constrain each channel's sum of weights to the model's total diffuse reflectance R_d\n"
        "(the unconstrained fit loses the tail beyond --range; technique §2.6)");
    cmd->add_option("--fit-channel", o->fitChannels,
                    "Channels whose error drives the variances: rgb (joint, each channel's error\n"
                    "relative to its own profile) or a subset such as r (technique §2.6: fit red, "
                    "then NNLS\n"
                    "weights for green and blue)")
        ->default_val("rgb");
    cmd->add_option("--max-iterations", o->maxIterations,
                    "Levenberg-Marquardt iterations per start, 1..100000")
        ->default_val(200);
    cmd->add_option(
        "--json", o->jsonOut,
        "Write the profile object {\"gaussians\": [{\"variance_mm2\": v, \"weights\": [r,g,b]},\n"
        "...]} for materials.NAME.profile in a scene (the renderer renormalises each channel\n"
        "to sum 1, technique §4.3)");
    cmd->add_option(
        "--plot", o->plotOut,
        "Write a plot of r R(r) and log10 R(r), target and fit per channel: FILE.png or\n"
        "FILE.svg");
    cmd->add_flag("--list-presets", o->listPresets,
                  "List the material presets with their sources and exit");
    cmd->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
    cmd->callback([&action, o] { action = [o] { return runFit(*o); }; });
}

}  // namespace dermis::app
