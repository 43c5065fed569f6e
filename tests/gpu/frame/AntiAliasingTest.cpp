// Anti-aliasing (render.msaa) on llvmpipe: each pixel of a rotated square's edge against the
// exact fraction of the pixel the square covers, with the default (on) and with msaa = 1
// (one sample at the pixel centre: each edge pixel is all or nothing). The resolve is in
// linear radiance, so the image's total radiance is the square's area in either case. The
// displayed (8-bit) image averages what each sample displays, so a square far brighter
// than white still shows each edge pixel's covered fraction instead of a white band.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using AntiAliasing = GpuTest;

namespace {

struct Point {
    double x, y;
};

// Area of the convex polygon `poly` inside the axis-aligned box [x0, x1] × [y0, y1]
// (Sutherland–Hodgman clipping, then the shoelace formula).
double clippedArea(std::vector<Point> poly, double x0, double x1, double y0, double y1) {
    auto clip = [&poly](auto inside, auto cross) {
        std::vector<Point> out;
        for (size_t i = 0; i < poly.size(); ++i) {
            const Point a = poly[i], b = poly[(i + 1) % poly.size()];
            const bool ina = inside(a), inb = inside(b);
            if (ina) out.push_back(a);
            if (ina != inb) out.push_back(cross(a, b));
        }
        poly = std::move(out);
    };
    auto atX = [](double x) {
        return [x](Point a, Point b) {
            return Point{x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)};
        };
    };
    auto atY = [](double y) {
        return [y](Point a, Point b) {
            return Point{a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y};
        };
    };
    clip([x0](Point p) { return p.x >= x0; }, atX(x0));
    clip([x1](Point p) { return p.x <= x1; }, atX(x1));
    clip([y0](Point p) { return p.y >= y0; }, atY(y0));
    clip([y1](Point p) { return p.y <= y1; }, atY(y1));
    double twice = 0.0;
    for (size_t i = 0; i < poly.size(); ++i) {
        const Point a = poly[i], b = poly[(i + 1) % poly.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return 0.5 * std::abs(twice);
}

struct EdgeResult {
    double rmsError = 0.0;     // RMS of (pixel / interior − covered fraction) over edge pixels
    double worstError = 0.0;   // the largest such difference
    double totalOverArea = 0;  // Σ pixel / interior, over the square's area in pixels
    int edgePixels = 0;
};

// Which image squareEdge measures: the linear radiance (the EXR's), or the displayed 8-bit
// image with gamma off and no tone curve, exposed so the square's interior is
// `overWhite` times white.
struct Readout {
    bool displayed = false;
    double overWhite = 1.0;
};

// A white square (side 40 scene units, rotated 20° about the view axis) lit head-on,
// seen by an orthographic camera 100 units high on a `size`² image; msaa < 0: the default.
EdgeResult squareEdge(gl::ShaderLibrary& lib, int size, int msaa, Readout readout = {}) {
    constexpr double kSide = 40.0, kAngleDeg = 20.0, kViewUnits = 100.0;
    auto doc = test::flatPlaneScene(size, 32);
    doc["objects"][0]["transform"] = {{"scale", kSide}, {"rotate_deg", {0.0, 0.0, kAngleDeg}}};
    doc["materials"]["skin"]["albedo"] = {1.0, 1.0, 1.0};
    if (msaa > 0)
        doc["render"]["msaa"] = msaa;
    else
        doc["render"].erase("msaa");                 // the scene default
    std::vector<double> pixel(size_t(size) * size);  // red, per pixel, rows top first
    double interior = 0.0;
    {
        Renderer r(parseScene(doc, {}), lib);
        r.render();
        const ImageF img = r.readRadiance();
        for (size_t i = 0; i < pixel.size(); ++i) pixel[i] = img.pixels[i * 4];
        interior = pixel[size_t(size / 2) * size + size / 2];
    }
    if (readout.displayed) {
        doc["render"]["gamma"] = false;
        doc["render"]["tonemap"] = "none";
        doc["render"]["exposure"] = std::log2(readout.overWhite / interior);
        Renderer r(parseScene(doc, {}), lib);
        r.render();
        const Image8 img = r.readOutput8();
        for (size_t i = 0; i < pixel.size(); ++i) pixel[i] = img.pixels[i * 4] / 255.0;
        interior = pixel[size_t(size / 2) * size + size / 2];  // white when overWhite > 1
    }

    const double a = kAngleDeg * std::numbers::pi / 180.0, h = kSide / 2.0;
    std::vector<Point> square;
    for (const auto& [u, v] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}})
        square.push_back({u * std::cos(a) - v * std::sin(a), u * std::sin(a) + v * std::cos(a)});
    const double px = kViewUnits / size;  // scene units per pixel
    EdgeResult out;
    double sumSq = 0.0, total = 0.0;
    for (int y = 0; y < size; ++y) {  // rows top first
        for (int x = 0; x < size; ++x) {
            const double x0 = -kViewUnits / 2 + x * px, y1 = kViewUnits / 2 - y * px;
            const double covered = clippedArea(square, x0, x0 + px, y1 - px, y1) / (px * px);
            const double value = pixel[size_t(y) * size + x] / interior;
            total += value;
            if (covered <= 0.01 || covered >= 0.99) continue;
            const double e = value - covered;
            sumSq += e * e;
            out.worstError = std::max(out.worstError, std::abs(e));
            ++out.edgePixels;
        }
    }
    out.rmsError = std::sqrt(sumSq / std::max(out.edgePixels, 1));
    out.totalOverArea = total / (kSide * kSide / (px * px));
    return out;
}

}  // namespace

TEST_F(AntiAliasing, OnByDefaultEdgePixelsHoldTheirCoveredFraction) {
    const EdgeResult on = squareEdge(library(), 48, -1);
    const EdgeResult off = squareEdge(library(), 48, 1);
    std::printf(
        "[ measure  ] rotated-square edge, %d pixels: RMS error vs exact coverage %.3f "
        "(default msaa), %.3f (msaa 1); worst %.3f / %.3f; total/area %.4f / %.4f\n",
        on.edgePixels, on.rmsError, off.rmsError, on.worstError, off.worstError, on.totalOverArea,
        off.totalOverArea);
    ASSERT_GT(on.edgePixels, 60);
    // One sample: each edge pixel is 0 or 1, an error uniform in [0, 0.5] (RMS ≈ 0.29).
    EXPECT_GT(off.rmsError, 0.2);
    // Four samples: each pixel's value moves in quarters of its coverage (RMS ≈ 0.1).
    EXPECT_LT(on.rmsError, 0.14);
    EXPECT_LT(on.rmsError, 0.5 * off.rmsError);
    EXPECT_LT(on.worstError, 0.4);
    // The samples are averaged in linear radiance: the image holds the square's area.
    EXPECT_NEAR(on.totalOverArea, 1.0, 0.01);
    EXPECT_NEAR(off.totalOverArea, 1.0, 0.02);
}

// A highlight narrower than a pixel (technique §5.5) is the same case: a sample far
// brighter than white. Averaging the radiance first paints the whole pixel white (the
// silhouette fireflies); averaging what each sample displays gives it its share.
TEST_F(AntiAliasing, AnEdgeFarBrighterThanWhiteShowsItsCoveredFraction) {
    const EdgeResult plain = squareEdge(library(), 48, -1, {.displayed = true, .overWhite = 0.9});
    const EdgeResult bright = squareEdge(library(), 48, -1, {.displayed = true, .overWhite = 30});
    std::printf(
        "[ measure  ] displayed rotated-square edge, %d pixels: RMS error vs exact coverage "
        "%.3f (interior 0.9 of white), %.3f (interior 30 × white); worst %.3f / %.3f\n",
        plain.edgePixels, plain.rmsError, bright.rmsError, plain.worstError, bright.worstError);
    ASSERT_GT(bright.edgePixels, 60);
    // Averaged radiance would show min(1, 30 × coverage): nearly every edge pixel white,
    // an RMS error near 0.45. Per-sample display keeps the four-sample error.
    EXPECT_LT(plain.rmsError, 0.14);
    EXPECT_LT(bright.rmsError, 0.14);
    EXPECT_LT(bright.worstError, 0.4);
}

TEST_F(AntiAliasing, MoreSamplesThanTheDriverGivesIsAnErrorNamingTheKey) {
    GLint most = 0;
    glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &most);
    if (most >= 16) GTEST_SKIP() << "this driver gives 16 samples, the key's maximum";
    auto doc = test::flatPlaneScene(16, 32);
    doc["render"]["msaa"] = 16;
    try {
        Renderer r(parseScene(doc, {}), library());
        FAIL() << "16 samples on a driver that gives " << most;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("render.msaa"), std::string::npos) << e.what();
    }
}
