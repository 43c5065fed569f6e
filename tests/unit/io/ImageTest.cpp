#include <gtest/gtest.h>
// The test writes JPEGs with stb_image_write (libstb, which dermis_io links) to have a
// truncated JPEG to feed the loader (dermis itself has no JPEG writer), and compares the
// Radiance decoder with stb_image's on a complete file.
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "dermis/base/Error.h"
#include "dermis/io/image/ImageFile.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::io;
namespace fs = std::filesystem;

using dermis::test::base64;
using dermis::test::thrownMessage;
using dermis::test::writeText;

namespace {

Image8 randomImage8(int width, int height, int channels, unsigned seed) {
    std::mt19937 rng(seed);
    Image8 image{width, height, channels, {}};
    image.pixels.resize(image.expectedSize());
    for (auto& p : image.pixels) p = uint8_t(rng() & 0xff);
    return image;
}

ImageF rampImageF(int width, int height, int channels) {
    ImageF image{width, height, channels, {}};
    image.pixels.resize(image.expectedSize());
    for (size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = float(i) * 0.37f - 3.0f + (i % 7 == 0 ? 1000.0f : 0.0f);
    return image;
}

std::vector<uint8_t> slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& p, const std::vector<uint8_t>& bytes, size_t count) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(count));
}

size_t countEntries(const fs::path& dir) {
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
}

}  // namespace

TEST(Image, PngRoundTripAllChannelCounts) {
    const fs::path dir = dermis::test::scratchDir("ImagePngRoundTrip");
    for (int channels = 1; channels <= 4; ++channels) {
        const Image8 original = randomImage8(13, 7, channels, unsigned(channels));
        const fs::path file = dir / ("c" + std::to_string(channels) + ".png");
        writePng(file, original);
        const Image8 loaded = loadImage8(file);
        EXPECT_EQ(loaded.width, 13);
        EXPECT_EQ(loaded.height, 7);
        EXPECT_EQ(loaded.channels, channels);
        EXPECT_EQ(loaded.pixels, original.pixels) << channels << " channels";
    }
    EXPECT_EQ(countEntries(dir), 4u) << "no temporary files are left behind";
}

TEST(Image, RowZeroIsTheTopRow) {
    // A 1x2 image: top row white, bottom black. Written and read back, row 0 stays
    // white, and stb reads the file top row first, as PNG stores it.
    const fs::path file = dermis::test::scratchDir("ImageRowOrder") / "top.png";
    writePng(file, Image8{1, 2, 1, {255, 0}});
    const Image8 loaded = loadImage8(file);
    ASSERT_EQ(loaded.pixels.size(), 2u);
    EXPECT_EQ(loaded.pixels[0], 255);
    EXPECT_EQ(loaded.pixels[1], 0);
}

TEST(Image, DesiredChannelsConvert) {
    const fs::path file = dermis::test::scratchDir("ImageDesiredChannels") / "grey.png";
    writePng(file, Image8{2, 1, 1, {10, 200}});
    const Image8 rgba = loadImage8(file, 4);
    EXPECT_EQ(rgba.channels, 4);
    EXPECT_EQ(rgba.pixels, (std::vector<uint8_t>{10, 10, 10, 255, 200, 200, 200, 255}));
    EXPECT_NE(thrownMessage([&] { loadImage8(file, 5); }), "");
}

TEST(Image, ExrFloatRoundTripIsExact) {
    const fs::path dir = dermis::test::scratchDir("ImageExrRoundTrip");
    for (int channels : {1, 2, 3, 4}) {
        const ImageF original = rampImageF(9, 5, channels);
        const fs::path file = dir / ("c" + std::to_string(channels) + ".exr");
        writeExr(file, original);
        const ImageF loaded = loadImageF(file);
        EXPECT_EQ(loaded.width, 9);
        EXPECT_EQ(loaded.height, 5);
        EXPECT_EQ(loaded.channels, channels);
        EXPECT_EQ(loaded.pixels, original.pixels) << channels << " channels";
    }
}

TEST(Image, ExrHalfRoundTripWithinHalfPrecision) {
    const fs::path file = dermis::test::scratchDir("ImageExrHalf") / "half.exr";
    const ImageF original = rampImageF(8, 8, 3);
    writeExr(file, original, ExrPixelType::Half);
    const ImageF loaded = loadImageF(file);
    ASSERT_EQ(loaded.pixels.size(), original.pixels.size());
    for (size_t i = 0; i < original.pixels.size(); ++i)  // half: 11-bit significand
        EXPECT_NEAR(loaded.pixels[i], original.pixels[i],
                    std::abs(original.pixels[i]) * 1e-3f + 1e-4f);
}

TEST(Image, WriteImageDispatchesOnExtension) {
    const fs::path dir = dermis::test::scratchDir("ImageWriteImage");
    const ImageF linear{1, 1, 3, {0.5f, 0.0f, 1.0f}};
    writeImage(dir / "x.PNG", linear);  // float → sRGB PNG
    EXPECT_EQ(loadImage8(dir / "x.PNG").pixels, (std::vector<uint8_t>{188, 0, 255}));
    writeImage(dir / "x.exr", linear);
    EXPECT_EQ(loadImageF(dir / "x.exr").pixels, linear.pixels);
    EXPECT_NE(thrownMessage([&] { writeImage(dir / "x.tif", linear); }).find("x.tif"),
              std::string::npos);
    EXPECT_NE(thrownMessage([&] { writeImage(dir / "y.exr", Image8{1, 1, 1, {0}}); }), "");
}

TEST(Image, FailedWriteLeavesNoFile) {
    const fs::path dir = dermis::test::scratchDir("ImageAtomicWrite");
    const Image8 image = randomImage8(4, 4, 3, 1);

    // Into a folder that does not exist: an Error naming the path, nothing created.
    const fs::path missing = dir / "no-such-folder" / "out.png";
    const std::string message = thrownMessage([&] { writePng(missing, image); });
    EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(missing));
    EXPECT_FALSE(fs::exists(dir / "no-such-folder"));
    EXPECT_NE(
        thrownMessage([&] { writeExr(dir / "no-such-folder" / "x.exr", rampImageF(2, 2, 3)); }),
        "");

    // Over an existing file with an invalid image: the old file is left as it was.
    const fs::path existing = dir / "keep.png";
    writePng(existing, image);
    const std::vector<uint8_t> before = slurp(existing);
    Image8 bad = image;
    bad.pixels.pop_back();  // size no longer matches width * height * channels
    EXPECT_NE(thrownMessage([&] { writePng(existing, bad); }).find("keep.png"), std::string::npos);
    EXPECT_NE(thrownMessage([&] { writePng(existing, Image8{0, 0, 3, {}}); }), "");
    EXPECT_EQ(slurp(existing), before);

    // The destination is a folder: the rename fails, the temporary is removed.
    fs::create_directories(dir / "a-folder.png");
    EXPECT_NE(thrownMessage([&] { writePng(dir / "a-folder.png", image); }), "");
    EXPECT_EQ(countEntries(dir), 2u) << "only keep.png and a-folder.png";
}

TEST(Image, MissingEmptyAndGarbageFilesThrow) {
    const fs::path dir = dermis::test::scratchDir("ImageBadFiles");
    std::string m = thrownMessage([&] { loadImage8(dir / "face.png"); });
    EXPECT_NE(m.find("face.png: file not found"), std::string::npos) << m;
    m = thrownMessage([&] { loadImageF(dir / "env.hdr"); });
    EXPECT_NE(m.find("env.hdr: file not found"), std::string::npos) << m;

    writeBytes(dir / "empty.png", {}, 0);
    m = thrownMessage([&] { loadImage8(dir / "empty.png"); });
    EXPECT_NE(m.find("empty.png"), std::string::npos) << m;
    EXPECT_NE(m.find("empty"), std::string::npos) << m;

    writeBytes(dir / "garbage.png", std::vector<uint8_t>(300, 0x5a), 300);
    m = thrownMessage([&] { loadImage8(dir / "garbage.png"); });
    EXPECT_NE(m.find("garbage.png: cannot decode image"), std::string::npos) << m;
    EXPECT_NE(thrownMessage([&] { loadImageF(dir / "garbage.png"); }), "");
    EXPECT_NE(thrownMessage([&] { loadImage8(dir); }), "") << "a folder is not an image";
    // An 8-bit loader handed an HDR file says where to go.
    std::string hdr = "#?RADIANCE\n\n-Y 1 +X 1\n";
    writeBytes(dir / "x.hdr", std::vector<uint8_t>(hdr.begin(), hdr.end()), hdr.size());
    EXPECT_NE(thrownMessage([&] { loadImage8(dir / "x.hdr"); }).find("loadImageF"),
              std::string::npos);
}

TEST(Image, TruncatedPngThrows) {
    const fs::path dir = dermis::test::scratchDir("ImageTruncatedPng");
    writePng(dir / "full.png", randomImage8(64, 64, 3, 7));
    const std::vector<uint8_t> bytes = slurp(dir / "full.png");
    // Everything short of the last IEND CRC (stb does not read that): header only, inside
    // IHDR, inside IDAT, without IEND.
    for (size_t length : {size_t(8), size_t(20), size_t(40), bytes.size() / 2, bytes.size() - 12,
                          bytes.size() - 13}) {
        writeBytes(dir / "cut.png", bytes, length);
        const std::string m = thrownMessage([&] { loadImage8(dir / "cut.png"); });
        EXPECT_NE(m.find("cut.png: cannot decode image (truncated or corrupt"), std::string::npos)
            << length << " of " << bytes.size() << " bytes: '" << m << "'";
        EXPECT_EQ(m.find('\n'), std::string::npos) << "one line";
    }
}

TEST(Image, TruncatedJpegThrows) {
    // stb_image alone decodes a truncated JPEG "successfully" (it pads with zeros); the
    // loader must notice that the data ended early.
    const fs::path dir = dermis::test::scratchDir("ImageTruncatedJpeg");
    const Image8 image = randomImage8(64, 48, 3, 3);
    std::vector<uint8_t> bytes;
    auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
    };
    ASSERT_TRUE(stbi_write_jpg_to_func(append, &bytes, 64, 48, 3, image.pixels.data(), 90));
    writeBytes(dir / "full.jpg", bytes, bytes.size());
    EXPECT_EQ(loadImage8(dir / "full.jpg").width, 64) << "the complete file loads";
    for (size_t length : {size_t(100), bytes.size() / 2, bytes.size() - 2}) {
        writeBytes(dir / "cut.jpg", bytes, length);
        const std::string m = thrownMessage([&] { loadImage8(dir / "cut.jpg"); });
        EXPECT_NE(m.find("cut.jpg: cannot decode image (truncated or corrupt"), std::string::npos)
            << length << " of " << bytes.size() << " bytes: '" << m << "'";
    }
}

TEST(Image, RadianceHdrLoadsAndTruncatedThrows) {
    // A 2x2 flat (not run-length encoded) RGBE file: mantissa m with exponent 129 is
    // m * 2^(129 - 136) = m / 128.
    const fs::path dir = dermis::test::scratchDir("ImageHdr");
    std::string text = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 2\n";
    std::vector<uint8_t> bytes(text.begin(), text.end());
    for (uint8_t m : {64, 128, 32, 255}) bytes.insert(bytes.end(), {m, m, m, 129});
    writeBytes(dir / "tiny.hdr", bytes, bytes.size());
    const ImageF image = loadImageF(dir / "tiny.hdr");
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    ASSERT_EQ(image.channels, 3);
    EXPECT_FLOAT_EQ(image.pixels[0], 0.5f);
    EXPECT_FLOAT_EQ(image.pixels[3], 1.0f);
    EXPECT_FLOAT_EQ(image.pixels[6], 0.25f);
    EXPECT_FLOAT_EQ(image.pixels[9], 255.0f / 128.0f);

    writeBytes(dir / "cut.hdr", bytes, bytes.size() - 5);
    const std::string m = thrownMessage([&] { loadImageF(dir / "cut.hdr"); });
    EXPECT_NE(m.find("cut.hdr: cannot decode HDR image (truncated or corrupt"), std::string::npos)
        << m;
}

TEST(Image, RunLengthHdrLoadsAndTruncatedThrowsWithoutHanging) {
    // 8x2, new-style RLE: per row 2,2,0,8, then per channel a run (128 + n, value) and
    // literals (n, values...). Debian's stb_image loops forever on such a file cut short.
    const fs::path dir = dermis::test::scratchDir("ImageHdrRle");
    std::string text = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1.0\n\n-Y 2 +X 8\n";
    std::vector<uint8_t> bytes(text.begin(), text.end());
    for (int row = 0; row < 2; ++row) {
        bytes.insert(bytes.end(), {2, 2, 0, 8});
        bytes.insert(bytes.end(), {128 + 8, uint8_t(64 * (row + 1))});   // R: run of 8
        bytes.insert(bytes.end(), {8, 0, 16, 32, 48, 64, 80, 96, 112});  // G: 8 literals
        bytes.insert(bytes.end(), {128 + 4, 10, 4, 1, 2, 3, 4});         // B: run 4, 4 literals
        bytes.insert(bytes.end(), {128 + 8, 129});                       // E: all 129
    }
    writeBytes(dir / "rle.hdr", bytes, bytes.size());
    const ImageF image = loadImageF(dir / "rle.hdr");
    ASSERT_EQ(image.width, 8);
    ASSERT_EQ(image.height, 2);
    EXPECT_FLOAT_EQ(image.pixels[0], 0.5f);                 // (0, 0) R = 64 / 128
    EXPECT_FLOAT_EQ(image.pixels[3 * 8], 1.0f);             // (0, 1) R = 128 / 128
    EXPECT_FLOAT_EQ(image.pixels[3 * 3 + 1], 48.0f / 128);  // (3, 0) G
    EXPECT_FLOAT_EQ(image.pixels[3 * 5 + 2], 2.0f / 128);   // (5, 0) B, second literal
    // The decoder agrees with stb_image on the complete file.
    int w = 0, h = 0, c = 0;
    float* reference = stbi_loadf_from_memory(bytes.data(), int(bytes.size()), &w, &h, &c, 3);
    ASSERT_NE(reference, nullptr);
    EXPECT_EQ(std::vector<float>(reference, reference + 8 * 2 * 3), image.pixels);
    stbi_image_free(reference);

    for (size_t cut : {size_t(1), size_t(2), size_t(7), size_t(20), size_t(30)}) {
        writeBytes(dir / "cut.hdr", bytes, bytes.size() - cut);
        const std::string m = thrownMessage([&] { loadImageF(dir / "cut.hdr"); });
        EXPECT_NE(m.find("cut.hdr: cannot decode HDR image (truncated or corrupt"),
                  std::string::npos)
            << cut << ": " << m;
    }
    bytes[text.size() + 4] = 128 + 9;  // a run longer than the row
    writeBytes(dir / "bad.hdr", bytes, bytes.size());
    EXPECT_NE(thrownMessage([&] { loadImageF(dir / "bad.hdr"); }).find("bad run-length"),
              std::string::npos);
}

TEST(Image, TruncatedExrThrows) {
    const fs::path dir = dermis::test::scratchDir("ImageTruncatedExr");
    writeExr(dir / "full.exr", rampImageF(32, 32, 4));
    const std::vector<uint8_t> bytes = slurp(dir / "full.exr");
    for (size_t length : {size_t(4), size_t(30), bytes.size() / 2, bytes.size() - 1}) {
        writeBytes(dir / "cut.exr", bytes, length);
        const std::string m = thrownMessage([&] { loadImageF(dir / "cut.exr"); });
        EXPECT_NE(m.find("cut.exr: cannot decode EXR image"), std::string::npos)
            << length << " of " << bytes.size() << " bytes: '" << m << "'";
    }
}

TEST(Image, NonFiniteFloatImagesThrowOnLoad) {
    const fs::path dir = dermis::test::scratchDir("ImageNonFinite");
    ImageF image = rampImageF(4, 3, 3);
    EXPECT_FALSE(asset::findNonFinite(image).has_value());
    image.pixels[3 * (2 * 4 + 1) + 2] = std::numeric_limits<float>::quiet_NaN();  // (1, 2) blue
    EXPECT_EQ(asset::findNonFinite(image), std::optional<size_t>(3 * (2 * 4 + 1) + 2));
    writeExr(dir / "nan.exr", image);  // writing non-finite data is allowed
    std::string m = thrownMessage([&] { loadImageF(dir / "nan.exr"); });
    EXPECT_NE(m.find("nan.exr: image has a NaN or Inf value at pixel (1, 2)"), std::string::npos)
        << m;
    image.pixels[3 * (2 * 4 + 1) + 2] = 0.0f;
    image.pixels[0] = std::numeric_limits<float>::infinity();
    writeExr(dir / "inf.exr", image);
    EXPECT_NE(thrownMessage([&] { loadImageF(dir / "inf.exr"); }).find("Inf"), std::string::npos);
}

TEST(Image, LoadsDemoAssets) {
    const auto assets = dermis::test::findAssetDir("lee-perry-smith/Map-COL.jpg");
    if (!assets) GTEST_SKIP() << "demo assets not found (set DERMIS_ASSET_PATH)";
    const auto start = std::chrono::steady_clock::now();
    const Image8 colour = loadImage8(*assets / "lee-perry-smith/Map-COL.jpg");
    EXPECT_EQ(colour.width, 1024);
    EXPECT_EQ(colour.height, 1024);
    EXPECT_EQ(colour.channels, 3);
    // Progressive JPEG: its many scans must not look like a truncated file.
    const Image8 disp =
        loadImage8(*assets / "lee-perry-smith/Infinite-Level_02_Disp_NoSmoothUV-4096.jpg");
    EXPECT_EQ(disp.width, 4096);
    EXPECT_EQ(disp.channels, 1);
    if (fs::exists(*assets / "ogre/diffuse.png")) {
        EXPECT_EQ(loadImage8(*assets / "ogre/diffuse.png").width, 1024);
    }
    if (fs::exists(*assets / "hdri/studio_small_03_1k.hdr")) {
        const fs::path file = *assets / "hdri/studio_small_03_1k.hdr";
        const ImageF env = loadImageF(file);
        const std::vector<uint8_t> bytes = slurp(file);
        int w = 0, h = 0, c = 0;
        float* reference = stbi_loadf_from_memory(bytes.data(), int(bytes.size()), &w, &h, &c, 3);
        ASSERT_NE(reference, nullptr);
        EXPECT_TRUE(std::equal(env.pixels.begin(), env.pixels.end(), reference))
            << "the Radiance decoder matches stb_image on a complete file";
        stbi_image_free(reference);
        EXPECT_EQ(env.width, 1024);
        EXPECT_EQ(env.height, 512);
        float peak = 0.0f;
        for (float v : env.pixels) peak = std::max(peak, v);
        EXPECT_GT(peak, 100.0f) << "an HDR environment has values far above 1";
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("[ timing ] demo images loaded in %.1f ms\n", ms);
}
