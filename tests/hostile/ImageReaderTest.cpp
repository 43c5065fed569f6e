// Hostile images (io::loadImage8: PNG, JPEG, BMP, TGA; io::loadImageF: Radiance HDR,
// OpenEXR): the image8 and imagef fuzz targets' inputs each load or end in a dermis::Error,
// and each input a fuzzer found (tests/fuzz/regressions/<target>/) is refused with its
// message, before the decoder allocates what the header claims.
#include <gtest/gtest.h>

#include <string>

#include "dermis/base/Error.h"
#include "dermis/io/image/ImageFile.h"
#include "fuzz/FuzzSupport.h"
#include "hostile/HostileSupport.h"

using namespace dermis;
namespace fs = std::filesystem;

using dermis::test::hostile::expectLoadsOrError;
using dermis::test::hostile::kFuzzDir;

TEST(FuzzRegression, Image8InputsLoadOrThrowError) {
    // Named as the fuzz target names them: input.tga unless a PNG, JPEG or BMP signature.
    const auto name = [](const std::string& bytes) {
        return fuzz::image8Name(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    };
    expectLoadsOrError("image8", name, [](const fs::path& p, size_t size) {
        const Image8 image = io::loadImage8(p, int(size % 5));
        EXPECT_EQ(image.pixels.size(), image.expectedSize());
    });
}

TEST(FuzzRegression, ImageFInputsLoadOrThrowError) {
    expectLoadsOrError("imagef", "input.img", [](const fs::path& p, size_t) {
        const ImageF image = io::loadImageF(p);
        EXPECT_EQ(image.pixels.size(), image.expectedSize());
        EXPECT_FALSE(asset::findNonFinite(image).has_value());
    });
}

// ---- the inputs the fuzzers found -------------------------------------------------------

namespace {

// One input kept in tests/fuzz/regressions/<target>/ and the substring its Error must hold.
struct Finding {
    const char* name;      // the test's name
    const char* target;    // "image8" (loadImage8) or "imagef" (loadImageF)
    const char* file;      // in tests/fuzz/regressions/<target>/
    const char* expected;  // a substring of the message
};

class ImageReaderFinding : public ::testing::TestWithParam<Finding> {};

TEST_P(ImageReaderFinding, IsRefusedWithItsMessage) {
    const Finding& f = GetParam();
    const fs::path input = kFuzzDir / "regressions" / f.target / f.file;
    try {
        if (std::string(f.target) == "imagef")
            io::loadImageF(input);
        else
            io::loadImage8(input);
        ADD_FAILURE() << "loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(f.expected), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    FuzzFindings, ImageReaderFinding,
    ::testing::Values(
        // 457 bytes whose header claims 5243003x3 RGBA pixels (under the 2^28 limit);
        // tinyexr "decoded" it for seconds into hundreds of MB. A file cannot hold more than
        // ~1100 bytes of pixels per byte.
        Finding{"ExrClaimingMorePixelsThanTheFileHolds", "imagef",
                "exr-claims-more-pixels-than-file.exr", "more than 457 bytes can hold"},
        // An EXR whose "type" attribute is not one tinyexr knows; Debian's libtinyexr asserts
        // on it, aborting the process. It is an Error, found before tinyexr parses the header.
        Finding{"ExrWithAnUnknownTypeAttribute", "imagef", "exr-unknown-type-attribute.exr",
                "type '"},
        // A tiled EXR whose "tiles" attribute is not 9 bytes; libtinyexr asserts on it.
        Finding{"ExrWithAMalformedTilesAttribute", "imagef", "exr-tiles-attribute-wrong-size.exr",
                "tiles attribute"},
        // 38 bytes claiming 47771x3885 pixels; 2.2 GB were allocated before the data ran out.
        Finding{"HdrClaimingMoreRowsThanTheFileHolds", "imagef",
                "hdr-claims-more-rows-than-file.hdr", "the data ends early"},
        // The image8 findings: headers that claim more pixels than the file can hold, which
        // stb allocated for (and decoded zeros into) before the data ran out. Each is refused
        // before stb sees the pixels (src/core/io/image/StbImage.cpp, checkClaimAgainstFile).
        // 510 bytes; a chunk length past the end of the file desynchronised stb's chunk walk,
        // and an IDAT it then read claimed enough to realloc 2 GiB (libFuzzer: out-of-memory).
        Finding{"PngChunkRunningPastTheEnd", "image8",
                "png-chunk-lengths-past-the-end-realloc-2-GiB.png",
                "claims 3907578088 bytes, more than the 434 left in the file"},
        // 1000 zero bytes deflated to 17, claimed as 16384x16384 RGBA; stb allocated and
        // filled 1 GiB (3 s under ASan) before finding too few pixels.
        Finding{"PngClaimingMorePixelsThanItsDataHolds", "image8",
                "png-16384x16384-in-74-bytes.png",
                "16384x16384 pixels claimed, more than 17 bytes of compressed pixel data can "
                "hold"},
        // stb sizes its inflate buffer in an int; 16384 x (16384 x 8 + 1) bytes wrapped
        // negative, and malloc was asked for 2^64 - 2^31 (AddressSanitizer:
        // allocation-size-too-big).
        Finding{"Png16BitNearTheTexelLimit", "image8",
                "png-16-bit-rgba-16384x16384-in-74-bytes.png",
                "PNG image of 16384x16384 at 16 bits per channel is too large to decode"},
        // A 613-byte JPEG whose frame header claims 16384x16384; stb decoded 2^28 pixels of
        // padding before the truncation showed (21 s in the fuzz build, 13 s in a release
        // build).
        Finding{"JpegClaimingMorePixelsThanTheFileHolds", "image8",
                "jpeg-16384x16384-in-613-bytes.jpg",
                "16384x16384 pixels claimed, more than 613 bytes can hold"},
        // The same for a BMP (10 s).
        Finding{"BmpClaimingMorePixelsThanTheFileHolds", "image8",
                "bmp-16384x16384-in-102-bytes.bmp",
                "16384x16384 pixels claimed, more than 102 bytes can hold"},
        // Ten run-length packets claimed as 16384x16384 (made by hand once the image8 target
        // reached TGA); stb allocated 1 GiB and decoded until the truncation showed. TGA has
        // no signature: loadImage8 knows it by the extension.
        Finding{"TgaClaimingMorePixelsThanTheFileHolds", "image8",
                "tga-16384x16384-in-58-bytes.tga",
                "16384x16384 pixels claimed, more than 58 bytes can hold"}),
    [](const auto& param) { return std::string(param.param.name); });

}  // namespace
