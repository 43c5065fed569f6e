// dermis compare: how far a test image is from a reference (docs/compare.md): FLIP (LDR for
// PNGs, HDR for EXRs), relMSE, relative L2, MSE/PSNR and SSIM, as text or --json, with an
// optional heat map of the FLIP error and a mask of the pixels that count.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "Commands.h"
#include "OutputFile.h"
#include "dermis/asset/Image.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/metrics/Flip.h"
#include "dermis/metrics/ImageMetrics.h"

namespace dermis::app {

namespace {

struct CompareOptions {
    std::string reference, test, heatmap, mask, noiseFloor;
    bool json = false;
    double pixelsPerDegree = 0.0;  // 0: the papers' monitor (67.02)
};

enum class Kind { Ldr, Hdr };

Kind kindOf(const std::string& path) {
    const std::string ext = base::lowerExtension(path);
    if (ext == ".png") return Kind::Ldr;
    if (ext == ".exr") return Kind::Hdr;
    throw Error("{}: compare reads .png (LDR-FLIP) or .exr (HDR-FLIP) images, not '{}'", path, ext);
}

// A PNG's values as stored, in [0, 1] (3 channels), and decoded to linear.
struct LdrImage {
    ImageF encoded, linear;
};

LdrImage loadLdr(const std::string& path) {
    const Image8 im = io::loadImage8(path, 3);
    LdrImage out{{im.width, im.height, 3, std::vector<float>(im.pixels.size())},
                 asset::fromSrgb8(im)};
    for (size_t i = 0; i < im.pixels.size(); ++i)
        out.encoded.pixels[i] = float(im.pixels[i]) / 255.0f;
    return out;
}

ImageF loadHdr(const std::string& path) {
    ImageF im = io::loadImageF(path);
    if (im.channels < 3)
        throw Error("{}: has {} channel{}; compare needs RGB", path, im.channels,
                    im.channels == 1 ? "" : "s");
    return im;
}

metrics::Mask loadMask(const std::string& path, int width, int height) {
    const Image8 m = io::loadImage8(path, 1);
    if (m.width != width || m.height != height)
        throw Error("{}: the mask is {}x{}, the images {}x{}", path, m.width, m.height, width,
                    height);
    metrics::Mask mask(m.pixels.size());
    size_t in = 0;
    for (size_t i = 0; i < mask.size(); ++i) in += (mask[i] = m.pixels[i] > 127 ? 1 : 0);
    if (in == 0) throw Error("{}: the mask selects no pixel (none is brighter than 127)", path);
    return mask;
}

// The FLIP error as a heat map: black (0) through red and yellow to white (1), piecewise
// linear in the error.
Image8 heatmap(const metrics::FlipMap& m) {
    struct Stop {
        float at, r, g, b;
    };
    static constexpr Stop kStops[] = {{0.0f, 0, 0, 0},
                                      {0.25f, 90, 0, 70},
                                      {0.5f, 200, 20, 30},
                                      {0.75f, 250, 160, 0},
                                      {1.0f, 255, 255, 255}};
    Image8 out{m.width, m.height, 3, std::vector<uint8_t>(m.error.size() * 3)};
    for (size_t i = 0; i < m.error.size(); ++i) {
        const float e = std::clamp(m.error[i], 0.0f, 1.0f);
        size_t k = 0;
        while (k + 2 < std::size(kStops) && e > kStops[k + 1].at) ++k;
        const Stop& a = kStops[k];
        const Stop& b = kStops[k + 1];
        const float t = (e - a.at) / (b.at - a.at);
        out.pixels[i * 3 + 0] = uint8_t(std::lround(a.r + t * (b.r - a.r)));
        out.pixels[i * 3 + 1] = uint8_t(std::lround(a.g + t * (b.g - a.g)));
        out.pixels[i * 3 + 2] = uint8_t(std::lround(a.b + t * (b.b - a.b)));
    }
    return out;
}

double maskedMean(const metrics::FlipMap& m, const metrics::Mask& mask) {
    if (mask.empty()) return m.mean;
    double s = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < m.error.size(); ++i)
        if (mask[i]) {
            s += m.error[i];
            ++n;
        }
    return s / double(n);
}

// Every score of `test` against `reference` (one kind), and the FLIP map.
struct Scores {
    nlohmann::ordered_json json;
    metrics::FlipMap flip;
};

Scores score(const std::string& reference, const std::string& test, Kind kind,
             const std::string& maskPath, const metrics::Viewing& viewing) {
    nlohmann::ordered_json j;
    metrics::FlipMap flip;
    metrics::Mask mask;
    if (kind == Kind::Ldr) {
        const LdrImage r = loadLdr(reference), t = loadLdr(test);
        if (r.linear.width != t.linear.width || r.linear.height != t.linear.height)
            throw Error("{} is {}x{} but {} is {}x{}: compare needs images of one size", reference,
                        r.linear.width, r.linear.height, test, t.linear.width, t.linear.height);
        if (!maskPath.empty()) mask = loadMask(maskPath, r.linear.width, r.linear.height);
        flip = metrics::ldrFlip(r.linear, t.linear, viewing);
        j["flip"] = maskedMean(flip, mask);
        j["rel_mse"] = metrics::relativeMse(r.linear, t.linear, 0.01, mask);
        j["rel_l2"] = metrics::relativeL2(r.linear, t.linear, mask);
        j["mse"] = metrics::meanSquaredError(r.encoded, t.encoded, mask);
        const double psnr = metrics::psnrDb(r.encoded, t.encoded, 1.0, mask);
        j["psnr"] = std::isfinite(psnr) ? nlohmann::ordered_json(psnr) : nullptr;
        j["ssim"] = metrics::ssim(r.encoded, t.encoded, 1.0, mask);
        j["width"] = r.linear.width;
        j["height"] = r.linear.height;
        j["hdr"] = false;
    } else {
        const ImageF r = loadHdr(reference), t = loadHdr(test);
        if (r.width != t.width || r.height != t.height)
            throw Error("{} is {}x{} but {} is {}x{}: compare needs images of one size", reference,
                        r.width, r.height, test, t.width, t.height);
        if (!maskPath.empty()) mask = loadMask(maskPath, r.width, r.height);
        const metrics::HdrFlipMap h = metrics::hdrFlip(r, t, viewing);
        flip = h;
        double peak = 0.0;
        for (size_t i = 0; i < size_t(r.width) * size_t(r.height); ++i)
            for (int c = 0; c < 3; ++c)
                peak = std::max(peak, double(r.pixels[i * size_t(r.channels) + size_t(c)]));
        j["flip"] = maskedMean(flip, mask);
        j["rel_mse"] = metrics::relativeMse(r, t, 0.01, mask);
        j["rel_l2"] = metrics::relativeL2(r, t, mask);
        j["mse"] = metrics::meanSquaredError(r, t, mask);
        const double psnr = metrics::psnrDb(r, t, peak > 0.0 ? peak : 1.0, mask);
        j["psnr"] = std::isfinite(psnr) ? nlohmann::ordered_json(psnr) : nullptr;
        j["ssim"] = metrics::ssim(r, t, peak > 0.0 ? peak : 1.0, mask);
        j["width"] = r.width;
        j["height"] = r.height;
        j["hdr"] = true;
        j["start_exposure"] = h.startExposure;
        j["stop_exposure"] = h.stopExposure;
        j["exposures"] = h.exposures;
    }
    return {std::move(j), std::move(flip)};
}

int runCompare(const CompareOptions& o) {
    const Kind kind = kindOf(o.reference);
    if (kindOf(o.test) != kind)
        throw Error("{} and {}: compare needs two PNGs or two EXRs, not one of each", o.reference,
                    o.test);
    if (!o.heatmap.empty()) {
        if (base::lowerExtension(o.heatmap) != ".png")
            throw Error("--heatmap {}: the heat map is written as .png", o.heatmap);
        checkOutputFolder(o.heatmap, "--heatmap ");
    }
    metrics::Viewing viewing;
    if (o.pixelsPerDegree > 0.0)
        viewing.monitorWidthPixels =
            o.pixelsPerDegree /
            (viewing.monitorDistanceM / viewing.monitorWidthM * std::numbers::pi / 180.0);

    if (!o.noiseFloor.empty() && kindOf(o.noiseFloor) != kind)
        throw Error("--noise-floor {}: the second estimate must be a {} like {}", o.noiseFloor,
                    kind == Kind::Ldr ? "PNG" : "EXR", o.reference);
    Scores scores = score(o.reference, o.test, kind, o.mask, viewing);
    nlohmann::ordered_json& j = scores.json;
    const metrics::FlipMap& flip = scores.flip;
    // The Monte Carlo noise floor: the same scores between the reference and a second,
    // independent estimate of it (dermis reference --second).
    nlohmann::ordered_json floor;
    if (!o.noiseFloor.empty()) {
        const Scores n = score(o.reference, o.noiseFloor, kind, o.mask, viewing);
        for (const char* key : {"flip", "rel_mse", "rel_l2", "mse", "psnr", "ssim"})
            floor[key] = n.json[key];
        j["noise_floor"] = floor;
    }
    j["pixels_per_degree"] = viewing.pixelsPerDegree();
    if (!o.heatmap.empty()) io::writePng(o.heatmap, heatmap(flip));

    if (o.json) {
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        const bool hdr = j["hdr"].get<bool>();
        std::printf("%s vs %s (%dx%d, %s)\n", o.test.c_str(), o.reference.c_str(),
                    j["width"].get<int>(), j["height"].get<int>(), hdr ? "HDR" : "LDR");
        // "  (noise floor X)" after a score when --noise-floor is given.
        auto floorOf = [&](const char* key, const char* format) -> std::string {
            if (floor.is_null()) return {};
            if (floor[key].is_null()) return "  (noise floor: identical)";
            return "  (noise floor " + fmt::format(fmt::runtime(format), floor[key].get<double>()) +
                   ")";
        };
        std::printf("  %s-FLIP   %.6f%s\n", hdr ? "HDR" : "LDR", j["flip"].get<double>(),
                    floorOf("flip", "{:.6f}").c_str());
        std::printf("  relMSE     %.6g%s\n", j["rel_mse"].get<double>(),
                    floorOf("rel_mse", "{:.6g}").c_str());
        std::printf("  rel. L2    %.6g%s\n", j["rel_l2"].get<double>(),
                    floorOf("rel_l2", "{:.6g}").c_str());
        std::printf("  PSNR       %s%s\n",
                    j["psnr"].is_null() ? "inf (identical)"
                                        : fmt::format("{:.2f} dB", j["psnr"].get<double>()).c_str(),
                    floorOf("psnr", "{:.2f} dB").c_str());
        std::printf("  SSIM       %.6f%s\n", j["ssim"].get<double>(),
                    floorOf("ssim", "{:.6f}").c_str());
        if (!o.heatmap.empty()) std::printf("  heat map   %s\n", o.heatmap.c_str());
    }
    return 0;
}

}  // namespace

void registerCompareCommand(CLI::App& root, CommandAction& action) {
    auto opts = std::make_shared<CompareOptions>();
    CLI::App* cmd = root.add_subcommand(
        "compare",
        "How far TEST is from REFERENCE: FLIP (Andersson et al. 2020; HDR-FLIP for EXRs,\n"
        "2021), relMSE, relative L2, PSNR and SSIM (Wang et al. 2004). Two PNGs or two EXRs\n"
        "of one size. Identical images give FLIP 0, relMSE 0, SSIM 1. See docs/compare.md.");
    cmd->add_option("reference", opts->reference, "Reference image (.png or .exr)")->required();
    cmd->add_option("test", opts->test, "Test image, the same size and format")->required();
    cmd->add_flag("--json", opts->json,
                  "Print {flip, rel_mse, rel_l2, mse, psnr (null when identical), ssim, width,\n"
                  "height, hdr, [start_exposure, stop_exposure, exposures], pixels_per_degree,\n"
                  "[noise_floor: {flip, rel_mse, rel_l2, mse, psnr, ssim}]}");
    cmd->add_option("--heatmap", opts->heatmap, "Write the per-pixel FLIP error as OUT.png");
    cmd->add_option("--mask", opts->mask,
                    "Only the pixels brighter than 127 in this PNG (the images' size) count");
    cmd->add_option("--noise-floor", opts->noiseFloor,
                    "A second, independent estimate of REFERENCE (dermis reference --second): the\n"
                    "same scores of REFERENCE against it are the Monte Carlo noise floor, printed\n"
                    "beside each score (a TEST closer than the floor is within the noise)");
    cmd->add_option("--ppd", opts->pixelsPerDegree,
                    "Pixels per degree of visual angle (default 67.02: a 0.7 m wide 3840-pixel\n"
                    "monitor at 0.7 m)")
        ->check(CLI::Range(1.0, 1000.0));
    cmd->callback([&action, opts] { action = [opts] { return runCompare(*opts); }; });
}

}  // namespace dermis::app
