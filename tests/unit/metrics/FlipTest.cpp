// FLIP (metrics/Flip.h) on images made here: what the papers' definition fixes exactly
// (0 for identical images, the error map's range, the colour term's redistribution), and
// how it orders differences a viewer would order. The mean's agreement with NVIDIA's
// reference implementation on renders of the head is measured outside the tests (the
// reference is not a Debian package): docs/compare.md.
#include <gtest/gtest.h>

#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/metrics/Flip.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::metrics;

namespace {

ImageF constant(int w, int h, float r, float g, float b) {
    ImageF im{w, h, 3, std::vector<float>(size_t(w) * size_t(h) * 3)};
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
        im.pixels[i * 3 + 0] = r;
        im.pixels[i * 3 + 1] = g;
        im.pixels[i * 3 + 2] = b;
    }
    return im;
}

// A vertical edge between two greys at x = w/2.
ImageF edge(int w, int h, float left, float right) {
    ImageF im = constant(w, h, left, left, left);
    for (int y = 0; y < h; ++y)
        for (int x = w / 2; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                im.pixels[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(c)] = right;
    return im;
}

}  // namespace

TEST(Flip, IdenticalImagesGiveZero) {
    const ImageF a = edge(48, 32, 0.2f, 0.7f);
    const FlipMap m = ldrFlip(a, a);
    EXPECT_EQ(m.mean, 0.0);
    for (float e : m.error) EXPECT_EQ(e, 0.0f);
    const HdrFlipMap h = hdrFlip(a, a);
    EXPECT_EQ(h.mean, 0.0);
}

TEST(Flip, BlackAgainstWhiteIsNearlyTheLargestError) {
    const FlipMap m = ldrFlip(constant(32, 32, 0, 0, 0), constant(32, 32, 1, 1, 1));
    for (float e : m.error) {
        EXPECT_GT(e, 0.9f);
        EXPECT_LE(e, 1.0f);
    }
    // Green against blue is the colour term's largest distance: 1 by construction.
    const FlipMap gb = ldrFlip(constant(32, 32, 0, 1, 0), constant(32, 32, 0, 0, 1));
    EXPECT_NEAR(gb.mean, 1.0, 1e-5);
}

TEST(Flip, GrowsWithTheDifference) {
    const ImageF ref = constant(32, 32, 0.5f, 0.4f, 0.3f);
    double last = 0.0;
    for (float d : {0.01f, 0.03f, 0.1f, 0.3f}) {
        const double e = ldrFlip(ref, constant(32, 32, 0.5f + d, 0.4f, 0.3f)).mean;
        EXPECT_GT(e, last) << d;
        last = e;
    }
}

TEST(Flip, AMovedEdgeIsSeenAtTheEdgeAlone) {
    // An edge one pixel off is seen at the edge (the feature term), not elsewhere.
    const ImageF ref = edge(64, 16, 0.1f, 0.8f);
    ImageF moved = edge(64, 16, 0.1f, 0.8f);
    for (int y = 0; y < 16; ++y)
        for (int c = 0; c < 3; ++c) moved.pixels[(size_t(y) * 64 + 31) * 3 + size_t(c)] = 0.8f;
    const FlipMap m = ldrFlip(ref, moved);
    EXPECT_GT(m.error[8 * 64 + 31], 0.3f);
    EXPECT_LT(m.error[8 * 64 + 5], 1e-3f);
    EXPECT_LT(m.error[8 * 64 + 60], 1e-3f);
}

TEST(Flip, ViewingDistanceChangesWhatIsSeen) {
    // Fine detail: a one-pixel checkerboard against its mean grey. Seen from far away
    // (few pixels per degree) the two blur together.
    ImageF checks = constant(32, 32, 0, 0, 0);
    for (size_t i = 0; i < 32 * 32; ++i)
        if (((i % 32) + (i / 32)) % 2)
            for (int c = 0; c < 3; ++c) checks.pixels[i * 3 + size_t(c)] = 1.0f;
    const ImageF grey = constant(32, 32, 0.5f, 0.5f, 0.5f);
    Viewing near, far;
    near.monitorDistanceM = 0.3;
    far.monitorDistanceM = 3.0;
    EXPECT_GT(ldrFlip(checks, grey, near).mean, ldrFlip(checks, grey, far).mean);
    EXPECT_NEAR(Viewing{}.pixelsPerDegree(), 67.0206, 1e-3);
}

TEST(Flip, HdrFlipFindsDifferencesInTheHighlights) {
    // 16 stops of range: a difference in the bright pixels LDR-FLIP at one exposure clips.
    ImageF ref = constant(32, 32, 0.05f, 0.05f, 0.05f);
    for (size_t i = 0; i < 64; ++i)
        for (int c = 0; c < 3; ++c) ref.pixels[i * 3 + size_t(c)] = 400.0f;
    ImageF test = ref;
    for (size_t i = 0; i < 64; ++i) test.pixels[i * 3] = 200.0f;
    const HdrFlipMap h = hdrFlip(ref, test);
    EXPECT_GE(h.exposures, 2);
    EXPECT_LT(h.startExposure, h.stopExposure);
    EXPECT_GT(h.error[10], 0.1f);
    EXPECT_EQ(h.error[32 * 20 + 10], 0.0f);
}

TEST(Flip, RefusesMismatchedOrInvalidImages) {
    const auto message = [](auto&& f) { return test::thrownMessage(f); };
    EXPECT_EQ(message([] { ldrFlip(constant(4, 4, 0, 0, 0), constant(4, 5, 0, 0, 0)); }),
              "ldr flip: the images differ in size (4x4 and 4x5)");
    ImageF bad = constant(4, 4, 0, 0, 0);
    bad.pixels[5] = -1.0f;
    EXPECT_EQ(message([&] { hdrFlip(constant(4, 4, 0, 0, 0), bad); }),
              "hdr flip: the test image has -1 at pixel (1, 0); HDR-FLIP needs finite, "
              "non-negative radiance");
}
