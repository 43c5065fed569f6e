// Stretch correction and seams (issue 3 §8), on meshes written as OBJ files.
#include <cmath>
#include <fstream>

#include "GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;

namespace {

// A flat strip whose world x = L·u²: the parametrisation stretches along U by
// dx/du = 2Lu, a factor 4 between u = 0.2 and u = 0.8. V is uniform. OBJ v is flipped
// by the loader; the strip is symmetric in v so that doesn't matter.
std::filesystem::path writeQuadraticStrip(const std::filesystem::path& dir, double lengthUnits,
                                          double heightUnits) {
    const int nu = 128, nv = 4;
    auto p = dir / "strip.obj";
    std::ofstream out(p);
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            const double u = double(i) / nu, v = double(j) / nv;
            out << "v " << lengthUnits * u * u << " " << heightUnits * v << " 0\n";
            out << "vt " << u << " " << v << "\n";
        }
    out << "vn 0 0 1\n";
    auto idx = [&](int i, int j) { return j * (nu + 1) + i + 1; };
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            int a = idx(i, j), b = idx(i + 1, j), c = idx(i + 1, j + 1), d = idx(i, j + 1);
            out << "f " << a << "/" << a << "/1 " << b << "/" << b << "/1 " << c << "/" << c
                << "/1\n";
            out << "f " << a << "/" << a << "/1 " << c << "/" << c << "/1 " << d << "/" << d
                << "/1\n";
        }
    return p;
}

// Albedo: thin vertical lines (one texel wide) at the given u.
std::filesystem::path writeLines(const std::filesystem::path& dir, int size,
                                 const std::vector<double>& us) {
    Image8 img{size, size, 3, std::vector<uint8_t>(size_t(size) * size * 3, 0)};
    for (double u : us) {
        const int x = int(u * size);
        for (int y = 0; y < size; ++y)
            for (int c = 0; c < 3; ++c) img.pixels[(size_t(y) * size + x) * 3 + c] = 255;
    }
    auto p = dir / "lines.png";
    io::writePng(p, img);
    return p;
}

struct Spread {
    std::vector<double> sigmaWorldMm;  // per line
};

Spread measureSpread(gl::ShaderLibrary& lib, bool stretchCorrection, const std::string& dirName) {
    const int size = 256;
    const double lengthMm = 200.0, heightMm = 40.0;
    const std::vector<double> us = {0.3, 0.5, 0.7, 0.9};
    const auto dir = test::scratchDir(dirName);
    auto doc = test::flatPlaneScene(8, size);
    doc["objects"][0] = {{"mesh", writeQuadraticStrip(dir, lengthMm, heightMm).string()},
                         {"material", "skin"}};
    doc["materials"]["skin"]["albedo"] = writeLines(dir, size, us).string();
    doc["materials"]["skin"]["mix"] = 1.0;
    // One Gaussian, σ = 2 mm: wide against the texel (0.3–2.6 mm along U here).
    doc["materials"]["skin"]["profile"] = {
        {"gaussians", {{{"variance_mm2", 4.0}, {"weights", {1, 1, 1}}}}}};
    doc["render"]["stretch_correction"] = stretchCorrection;
    Renderer r(parseScene(doc, {}), lib);
    r.render();
    const UvTargets* uv = r.uvTargets(0);
    const auto level = uv->irradiance.back().readFloat(4);
    const int row = size / 2;
    Spread s;
    for (double u0 : us) {
        // Second moment in world millimetres around the line, over ±(window) texels.
        const int x0 = int(u0 * size);
        double sum = 0.0, mean = 0.0, m2 = 0.0;
        std::vector<std::pair<double, double>> samples;
        for (int x = std::max(0, x0 - 24); x < std::min(size, x0 + 25); ++x) {
            const double u = (x + 0.5) / size;
            const double xMm = lengthMm * u * u;
            const double w = level[(size_t(row) * size + x) * 4];
            samples.push_back({xMm, w});
            sum += w;
            mean += w * xMm;
        }
        mean /= sum;
        if (std::getenv("DERMIS_DEBUG_STRETCH")) {
            for (auto [xm, w] : samples) std::printf("%.1f:%.3f ", xm, w);
            std::printf("\n");
        }
        for (auto [xMm, w] : samples) m2 += w * (xMm - mean) * (xMm - mean);
        s.sigmaWorldMm.push_back(std::sqrt(m2 / sum));
    }
    return s;
}

double relativeSpread(const std::vector<double>& v) {
    auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return (*hi - *lo) / (0.5 * (*hi + *lo));
}

}  // namespace

TEST_F(GpuTest, StretchCorrectionKeepsWorldWidthConstant) {
    const Spread on = measureSpread(library(), true, "StretchOn");
    const Spread off = measureSpread(library(), false, "StretchOff");
    std::printf("[ measure  ] world σ (mm) at u = 0.3 0.5 0.7 0.9: corrected");
    for (double s : on.sigmaWorldMm) std::printf(" %.3f", s);
    std::printf("; uniform");
    for (double s : off.sigmaWorldMm) std::printf(" %.3f", s);
    std::printf("\n[ measure  ] spread (max−min)/mean: corrected %.3f, uniform %.3f\n",
                relativeSpread(on.sigmaWorldMm), relativeSpread(off.sigmaWorldMm));
    for (double s : on.sigmaWorldMm) EXPECT_NEAR(s, 2.0, 0.2);  // ±10 % of σ = 2 mm
    EXPECT_LE(relativeSpread(on.sigmaWorldMm), 0.10);
    EXPECT_GE(relativeSpread(off.sigmaWorldMm), 0.5);  // the uniform blur is visibly wrong
}

namespace {
// Two UV islands meeting at a seam: the plane x ∈ [−50, 50] is split at x = 0; the left
// half maps to u ∈ [0.05, 0.45], the right half to u ∈ [0.55, 0.95] (v ∈ [0.1, 0.9]).
std::filesystem::path writeTwoIslands(const std::filesystem::path& dir) {
    auto p = dir / "islands.obj";
    std::ofstream out(p);
    out << "v -50 -50 0\nv 0 -50 0\nv 0 50 0\nv -50 50 0\n";
    out << "v 0 -50 0\nv 50 -50 0\nv 50 50 0\nv 0 50 0\n";
    out << "vt 0.05 0.1\nvt 0.45 0.1\nvt 0.45 0.9\nvt 0.05 0.9\n";
    out << "vt 0.55 0.1\nvt 0.95 0.1\nvt 0.95 0.9\nvt 0.55 0.9\n";
    out << "vn 0 0 1\n";
    out << "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    out << "f 5/5/1 6/6/1 7/7/1\nf 5/5/1 7/7/1 8/8/1\n";
    return p;
}

// Min over the row through the middle of the rendered plane, relative to its centre-of-island
// value.
double seamDip(gl::ShaderLibrary& lib, const char* seams) {
    const auto dir = test::scratchDir(std::string("Seam_") + seams);
    auto doc = test::flatPlaneScene(128, 256);
    doc["objects"][0] = {{"mesh", writeTwoIslands(dir).string()}, {"material", "skin"}};
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    doc["units_mm"] = 0.5;  // 50 mm plane: the widest term reaches several texels past the seam
    doc["render"]["seams"] = seams;
    Renderer r(parseScene(doc, {}), lib);
    r.render();
    const ImageF img = r.readRadiance();
    const int y = img.height / 2;
    const float plateau = img.pixels[(size_t(y) * img.width + img.width / 4) * 4];
    float lo = plateau;
    for (int x = 2; x < img.width - 2; ++x)
        lo = std::min(lo, img.pixels[(size_t(y) * img.width + x) * 4]);
    return 1.0 - lo / plateau;
}
}  // namespace

TEST_F(GpuTest, SeamsDoNotDarkenWithMaskOrDilation) {
    const double mask = seamDip(library(), "mask");
    const double dilate = seamDip(library(), "dilate");
    const double none = seamDip(library(), "none");
    std::printf(
        "[ measure  ] dip at the seam (1 − min/plateau): mask %.4f, dilate %.4f, none %.4f\n", mask,
        dilate, none);
    EXPECT_LE(mask, 0.01);
    EXPECT_LE(dilate, 0.01);
    EXPECT_GE(none, 0.05);  // black texels beyond the chart border do darken it
}
