#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dermis/asset/Image.h"
#include "dermis/physics/Srgb.h"

using namespace dermis;

TEST(Srgb, KnownValues) {
    // 1.055 * 0.5^(1/2.4) - 0.055 = 0.735356983...
    EXPECT_NEAR(physics::linearToSrgb(0.5f), 0.7353569f, 1e-6f);
    EXPECT_NEAR(physics::srgbToLinear(0.7353569f), 0.5f, 1e-6f);
    EXPECT_FLOAT_EQ(physics::linearToSrgb(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(physics::linearToSrgb(1.0f), 1.0f);
    EXPECT_FLOAT_EQ(physics::srgbToLinear(1.0f), 1.0f);
    // sRGB 0.5 is linear 0.2140411 (((0.5 + 0.055) / 1.055)^2.4).
    EXPECT_NEAR(physics::srgbToLinear(0.5f), 0.2140411f, 1e-6f);
    // The linear segment: slope 12.92.
    EXPECT_FLOAT_EQ(physics::linearToSrgb(0.001f), 0.01292f);
    EXPECT_FLOAT_EQ(physics::srgbToLinear(0.01292f), 0.001f);
}

TEST(Srgb, KneeIsContinuous) {
    // IEC 61966-2-1 puts the knee at linear 0.0031308 = sRGB 0.04045; both segments
    // meet there to within the standard's rounding of the constants.
    EXPECT_NEAR(physics::linearToSrgb(0.0031308f), 0.04045f, 2e-6f);
    EXPECT_NEAR(physics::srgbToLinear(0.04045f), 0.0031308f, 2e-7f);
    const float below = std::nextafter(0.0031308f, 0.0f);
    const float above = std::nextafter(0.0031308f, 1.0f);
    EXPECT_NEAR(physics::linearToSrgb(below), physics::linearToSrgb(above), 1e-5f);
    // Just above the knee the power segment is used (it is slightly above 12.92 l there).
    EXPECT_NEAR(physics::linearToSrgb(0.0031309f),
                1.055f * std::pow(0.0031309f, 1.0f / 2.4f) - 0.055f, 1e-7f);
}

TEST(Srgb, RoundTripsAndIsMonotonic) {
    float previous = -1.0f;
    for (int i = 0; i <= 1000; ++i) {
        const float l = float(i) / 1000.0f;
        const float e = physics::linearToSrgb(l);
        EXPECT_GT(e, previous) << "l = " << l;
        previous = e;
        EXPECT_NEAR(physics::srgbToLinear(e), l, 2e-6f) << "l = " << l;
    }
}

TEST(Srgb, EightBitCodes) {
    EXPECT_EQ(physics::encodeSrgb8(0.5f), 188);  // 0.7353569 * 255 = 187.52 → 188
    EXPECT_EQ(physics::encodeSrgb8(0.0f), 0);
    EXPECT_EQ(physics::encodeSrgb8(1.0f), 255);
    EXPECT_EQ(physics::encodeSrgb8(-3.0f), 0);
    EXPECT_EQ(physics::encodeSrgb8(7.0f), 255);
    EXPECT_EQ(physics::encodeSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(physics::encodeSrgb8(std::numeric_limits<float>::infinity()), 255);
    // Every code decodes and re-encodes to itself.
    for (int c = 0; c < 256; ++c)
        EXPECT_EQ(physics::encodeSrgb8(physics::decodeSrgb8(uint8_t(c))), c) << c;
    EXPECT_FLOAT_EQ(physics::decodeSrgb8(255), 1.0f);
    EXPECT_FLOAT_EQ(physics::decodeSrgb8(0), 0.0f);
}

TEST(Srgb, ToSrgb8KeepsAlphaLinear) {
    ImageF linear{1, 1, 4, {0.5f, 0.0f, 1.0f, 0.5f}};
    const Image8 encoded = asset::toSrgb8(linear);
    ASSERT_EQ(encoded.pixels.size(), 4u);
    EXPECT_EQ(encoded.pixels[0], 188);
    EXPECT_EQ(encoded.pixels[1], 0);
    EXPECT_EQ(encoded.pixels[2], 255);
    EXPECT_EQ(encoded.pixels[3], 128);  // alpha 0.5 → 127.5 → 128, not sRGB-encoded
    ImageF greyAlpha{1, 1, 2, {0.5f, 0.25f}};
    EXPECT_EQ(asset::toSrgb8(greyAlpha).pixels[1], 64);
}
