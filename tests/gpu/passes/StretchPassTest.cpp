// The stretch chain (StretchPass): stretch correction on a mesh whose UVs stretch by a
// known, varying factor keeps the blur's world width constant, and a step the schedule
// splits never samples the texture it draws into.

#include <cmath>
#include <fstream>

#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using StretchChain = GpuTest;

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
    const auto level = uv->levels.irradiance.back().readFloat(4);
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

TEST_F(StretchChain, StretchCorrectionKeepsWorldWidthConstant) {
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

// ---- 4. no feedback loop in the stretch chain ---------------------------------------

// One wide Gaussian (σ = 4 mm on a 0.4 mm/texel plane) makes BlurSchedule split level 1
// into several passes, each refining the level in place; with the coverage mask the
// stretch chain does the same. No pass may sample the texture its framebuffer writes
// (gl::Framebuffer checks every draw's inputs in debug and test builds), and the chain's
// result matches the stretch the plane has: 1/0.390625 texels per mm everywhere.
TEST_F(StretchChain, SplitStretchStepReadsNoTextureItWrites) {
    auto doc = test::flatPlaneScene(16, 256);
    doc["materials"]["skin"]["profile"] = {
        {"gaussians", {{{"variance_mm2", 16.0}, {"weights", {1, 1, 1}}}}}};
    doc["materials"]["skin"]["mix"] = 1.0;
    Renderer r(parseScene(doc, {}), library());
    const UvTargets* uv = r.uvTargets(0);
    ASSERT_NE(uv, nullptr);
    int passesOfLevel1 = 0;
    for (const auto& p : uv->plan.passes) passesOfLevel1 += p.level == 1;
    ASSERT_GE(passesOfLevel1, 2) << "the schedule no longer splits this step; widen the Gaussian";
    EXPECT_NO_THROW(r.render());
    const auto s = uv->layout.stretch.back().readFloat(2);
    const double expected = 256.0 / 100.0;
    EXPECT_NEAR(s[(128 * 256 + 128) * 2], expected, expected * 2e-3);
    EXPECT_NEAR(s[(128 * 256 + 128) * 2 + 1], expected, expected * 2e-3);
}
