// Seams (render.seams, SeamDilatePass and the blur chain's chart mask): no dip at a UV
// seam with "mask" and "dilate", a dip with "none", and no dark line along chart borders
// that cross the texel grid diagonally.

#include <cmath>
#include <fstream>
#include <numbers>

#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using SeamDilate = GpuTest;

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

TEST_F(SeamDilate, SeamsDoNotDarkenWithMaskOrDilation) {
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

// ---- 2. seams diagonal to the texel grid ------------------------------------------

namespace {

// The plane x ∈ [−50, 50] (scene units), split at x = 0 into two islands. Each half is
// mapped to a square of 0.32 × 0.32 in UV rotated by `degrees` about its own centre, so
// every chart border crosses the texel grid diagonally.
std::filesystem::path writeRotatedIslands(const std::filesystem::path& dir, double degrees) {
    auto p = dir / "rotated_islands.obj";
    std::ofstream out(p);
    out << "v -50 -50 0\nv 0 -50 0\nv 0 50 0\nv -50 50 0\n";
    out << "v 0 -50 0\nv 50 -50 0\nv 50 50 0\nv 0 50 0\n";
    const double a = degrees * std::numbers::pi / 180.0, h = 0.16;
    const double corners[4][2] = {{-h, -2 * h}, {h, -2 * h}, {h, 2 * h}, {-h, 2 * h}};
    // Each half is 50 × 100 units: its UV rectangle is 0.16 × 0.32 wide (same scale).
    for (double cu : {0.27, 0.73})
        for (const auto& c : corners) {
            const double u = cu + (c[0] * std::cos(a) - c[1] * std::sin(a));
            const double v = 0.5 + (c[0] * std::sin(a) + c[1] * std::cos(a));
            out << "vt " << u << " " << v << "\n";
        }
    out << "vn 0 0 1\n";
    out << "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    out << "f 5/5/1 6/6/1 7/7/1\nf 5/5/1 7/7/1 8/8/1\n";
    return p;
}

struct SeamCase {
    const char* name;
    int pixels;
    double degrees;
};

}  // namespace

class DiagonalSeam : public GpuTest, public ::testing::WithParamInterface<SeamCase> {};

// Under uniform light a flat plane is flat after any diffusion: every pixel must hold the
// plateau. The default seam mode may not darken the chart borders (the seam at x = 0 and
// the plane's outline) by more than 0.5 %.
TEST_P(DiagonalSeam, DefaultModeShowsNoLine) {
    const SeamCase& c = GetParam();
    const auto dir = test::scratchDir(std::string("DiagonalSeam_") + c.name);
    auto doc = test::flatPlaneScene(c.pixels, 256);
    doc["objects"][0] = {{"mesh", writeRotatedIslands(dir, c.degrees).string()},
                         {"material", "skin"}};
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    doc["units_mm"] = 0.5;
    doc["render"].erase("seams");  // the default
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const ImageF img = r.readRadiance();
    const float plateau = img.pixels[(size_t(img.height / 2) * img.width + img.width / 4) * 4];
    float lo = plateau;
    int where = 0;
    for (int y = 1; y < img.height - 1; ++y)
        for (int x = 1; x < img.width - 1; ++x) {
            const float v = img.pixels[(size_t(y) * img.width + x) * 4];
            if (v < lo) {
                lo = v;
                where = y * img.width + x;
            }
        }
    const double dip = 1.0 - lo / plateau;
    if (std::getenv("DERMIS_DEBUG_SEAM")) {
        Image8 map{img.width, img.height, 3,
                   std::vector<uint8_t>(size_t(img.width) * img.height * 3)};
        for (size_t i = 0; i < size_t(img.width) * img.height; ++i) {
            const double d = 1.0 - img.pixels[i * 4] / plateau;
            map.pixels[i * 3] = static_cast<uint8_t>(std::clamp(d * 255.0 / 0.02, 0.0, 255.0));
            map.pixels[i * 3 + 1] = static_cast<uint8_t>(std::clamp(-d * 255.0 / 0.02, 0.0, 255.0));
        }
        io::writePng(dir / "dip.png", map);
        std::printf("[ debug    ] %s\n", (dir / "dip.png").c_str());
    }
    std::printf("[ measure  ] %s: dip %.4f at pixel (%d, %d)\n", c.name, dip, where % img.width,
                where / img.width);
    EXPECT_LE(dip, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Seams, DiagonalSeam,
                         ::testing::Values(SeamCase{"rotated_30deg_128px", 128, 30.0},
                                           SeamCase{"rotated_30deg_512px", 512, 30.0},
                                           SeamCase{"rotated_45deg_128px", 128, 45.0},
                                           SeamCase{"rotated_45deg_512px", 512, 45.0}),
                         [](const auto& param) { return std::string(param.param.name); });
