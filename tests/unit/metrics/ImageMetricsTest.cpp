// relMSE, relative L2, MSE/PSNR and SSIM (metrics/ImageMetrics.h) against values worked out
// by hand for images made here.
#include <gtest/gtest.h>

#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/metrics/ImageMetrics.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::metrics;

namespace {

ImageF constant(int w, int h, float v) {
    return {w, h, 3, std::vector<float>(size_t(w) * size_t(h) * 3, v)};
}

ImageF ramp(int w, int h) {
    ImageF im = constant(w, h, 0);
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i)
        for (int c = 0; c < 3; ++c) im.pixels[i * 3 + size_t(c)] = float(i % size_t(w)) / float(w);
    return im;
}

}  // namespace

TEST(ImageMetrics, IdenticalImages) {
    const ImageF a = ramp(24, 16);
    EXPECT_EQ(relativeMse(a, a), 0.0);
    EXPECT_EQ(relativeL2(a, a), 0.0);
    EXPECT_EQ(meanSquaredError(a, a), 0.0);
    EXPECT_TRUE(std::isinf(psnrDb(a, a)));
    EXPECT_DOUBLE_EQ(ssim(a, a), 1.0);
}

TEST(ImageMetrics, ValuesByHand) {
    const ImageF r = constant(16, 16, 0.5f), t = constant(16, 16, 0.6f);
    // (0.1)² / (0.25 + 0.01)
    EXPECT_NEAR(relativeMse(r, t), 0.01 / 0.26, 1e-7);
    EXPECT_NEAR(relativeL2(r, t), 0.1 / 0.5, 1e-6);
    EXPECT_NEAR(meanSquaredError(r, t), 0.01, 1e-8);
    EXPECT_NEAR(psnrDb(r, t), 20.0, 1e-5);
    EXPECT_NEAR(psnrDb(r, t, 2.0), 20.0 + 20.0 * std::log10(2.0), 1e-5);
    // Constant images: SSIM is the luminance term alone, (2·μx·μy + C1) / (μx² + μy² + C1).
    const double c1 = 1e-4;
    EXPECT_NEAR(ssim(r, t), (2 * 0.5 * 0.6 + c1) / (0.25 + 0.36 + c1), 1e-6);
}

TEST(ImageMetrics, SsimFallsWithNoiseAndIsSymmetric) {
    const ImageF a = ramp(32, 32);
    ImageF b = a, c = a;
    for (size_t i = 0; i < b.pixels.size(); ++i) {
        const float n = ((i * 2654435761u) % 1000) / 1000.0f - 0.5f;
        b.pixels[i] += 0.02f * n;
        c.pixels[i] += 0.2f * n;
    }
    EXPECT_GT(ssim(a, b), ssim(a, c));
    EXPECT_LT(ssim(a, b), 1.0);
    EXPECT_NEAR(ssim(a, c), ssim(c, a), 1e-12);
}

TEST(ImageMetrics, TheMaskSelectsThePixelsThatCount) {
    const ImageF r = constant(16, 16, 0.5f);
    ImageF t = r;
    for (size_t i = 0; i < 8; ++i) t.pixels[i * 3] = 1.0f;  // the first 8 pixels differ
    Mask outside(256, 1), inside(256, 0);
    for (size_t i = 0; i < 8; ++i) outside[i] = 0;
    inside[3] = 1;
    EXPECT_EQ(meanSquaredError(r, t, outside), 0.0);
    EXPECT_NEAR(meanSquaredError(r, t, inside), 0.25 / 3.0, 1e-8);
}

TEST(ImageMetrics, RefusesWhatItCannotMeasure) {
    const auto message = [](auto&& f) { return test::thrownMessage(f); };
    EXPECT_EQ(message([] { relativeMse(constant(4, 4, 0), constant(5, 4, 0)); }),
              "relMSE: the images differ in size (4x4 and 5x4)");
    EXPECT_EQ(message([] { ssim(constant(8, 8, 0), constant(8, 8, 0)); }),
              "SSIM: the images are 8x8, smaller than its 11x11 window");
    EXPECT_EQ(message([] { meanSquaredError(constant(4, 4, 0), constant(4, 4, 0), Mask(16, 0)); }),
              "MSE: the mask leaves no pixel");
    EXPECT_EQ(message([] { relativeL2(constant(4, 4, 0), constant(4, 4, 0), Mask(3, 1)); }),
              "relative L2: the mask has 3 pixels, the images 16");
}
