// The fuzz targets' inputs as unit tests (docs/architecture.md §Tests, "Fuzzing"): every
// seed in tests/fuzz/corpus/<target>/ and every input a fuzzer once crashed on, kept in
// tests/fuzz/regressions/<target>/, must load or end in a dermis::Error — never a crash,
// a sanitizer report or another exception. The loaders are called as the fuzz targets call
// them (tests/fuzz/Fuzz*.cpp); the scene target's inputs are tests/unit/scene's, the
// fitparams target's are here (src/app/FitParams.cpp is built into this suite).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/io/mesh/MeshLoader.h"
#include "dermis/tools/FitParams.h"
#include "fuzz/FuzzSupport.h"
#include "support/TestSupport.h"

using namespace dermis;
namespace fs = std::filesystem;

namespace {

const fs::path kFuzzDir = fs::path(DERMIS_SOURCE_DIR) / "tests" / "fuzz";

// The files of corpus/<target> and regressions/<target>, sorted.
std::vector<fs::path> inputsOf(const std::string& target) {
    std::vector<fs::path> files;
    for (const char* folder : {"corpus", "regressions"}) {
        const fs::path dir = kFuzzDir / folder / target;
        if (!fs::is_directory(dir)) continue;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Copies `input` to a temporary file named `name` (the loaders dispatch on the extension,
// and the fuzz targets name their input so; `name` is a string or a function of the
// input's bytes) and runs `load` on it.
template <typename Name, typename Load>
void expectLoadsOrError(const std::string& target, Name&& name, Load&& load) {
    const std::vector<fs::path> inputs = inputsOf(target);
    ASSERT_FALSE(inputs.empty()) << "no inputs in " << (kFuzzDir / "corpus" / target);
    const fs::path dir = fs::temp_directory_path() / ("dermis-fuzz-regression-" + target);
    fs::create_directories(dir);
    for (const fs::path& input : inputs) {
        SCOPED_TRACE(input.string());
        fs::path copy;
        if constexpr (std::is_invocable_v<Name, const std::string&>)
            copy = dir / name(readFile(input));
        else
            copy = dir / name;
        fs::copy_file(input, copy, fs::copy_options::overwrite_existing);
        try {
            load(copy, fs::file_size(copy));
        } catch (const Error&) {
            // expected for bad input
        }
    }
    fs::remove_all(dir);
}

}  // namespace

TEST(FuzzRegression, GltfInputsLoadOrThrowError) {
    expectLoadsOrError("gltf", "input.gltf", [](const fs::path& p, size_t) { io::loadMesh(p); });
}

TEST(FuzzRegression, GlbInputsLoadOrThrowError) {
    expectLoadsOrError("glb", "input.glb", [](const fs::path& p, size_t) { io::loadMesh(p); });
}

TEST(FuzzRegression, ObjInputsLoadOrThrowError) {
    expectLoadsOrError("obj", "input.obj", [](const fs::path& p, size_t) { io::loadMesh(p); });
}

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

TEST(FuzzRegression, FitParamsInputsParseOrThrowError) {
    expectLoadsOrError("fitparams", "params.json", [](const fs::path& p, size_t) {
        (void)app::parseParamsText(readFile(p), "params.json");
    });
}

// tests/fuzz/regressions/imagef/exr-claims-more-pixels-than-file.exr: 457 bytes whose
// header claims 5243003x3 RGBA pixels (under the 2^28 limit); tinyexr "decoded" it for
// seconds into hundreds of MB. A file cannot hold more than ~1100 bytes of pixels per byte.
TEST(FuzzRegression, ExrClaimingMorePixelsThanTheFileHoldsIsRefused) {
    const fs::path input =
        kFuzzDir / "regressions" / "imagef" / "exr-claims-more-pixels-than-file.exr";
    try {
        io::loadImageF(input);
        ADD_FAILURE() << "loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("more than 457 bytes can hold"), std::string::npos)
            << e.what();
    }
}

// tests/fuzz/regressions/imagef/exr-unknown-type-attribute.exr: an EXR whose "type"
// attribute is not one tinyexr knows; Debian's libtinyexr asserts on it, aborting the
// process. It is an Error now, found before tinyexr parses the header.
TEST(FuzzRegression, ExrWithAnUnknownTypeAttributeIsRefused) {
    const fs::path input = kFuzzDir / "regressions" / "imagef" / "exr-unknown-type-attribute.exr";
    try {
        io::loadImageF(input);
        ADD_FAILURE() << "loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("type '"), std::string::npos) << e.what();
    }
}

// tests/fuzz/regressions/imagef/exr-tiles-attribute-wrong-size.exr: a tiled EXR whose
// "tiles" attribute is not 9 bytes; libtinyexr asserts on it. An Error now.
TEST(FuzzRegression, ExrWithAMalformedTilesAttributeIsRefused) {
    const fs::path input =
        kFuzzDir / "regressions" / "imagef" / "exr-tiles-attribute-wrong-size.exr";
    try {
        io::loadImageF(input);
        ADD_FAILURE() << "loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tiles attribute"), std::string::npos) << e.what();
    }
}

// tests/fuzz/regressions/imagef/hdr-claims-more-rows-than-file.hdr: 38 bytes claiming
// 47771x3885 pixels; 2.2 GB were allocated before the data ran out. Refused first now.
TEST(FuzzRegression, HdrClaimingMoreRowsThanTheFileHoldsIsRefused) {
    const fs::path input =
        kFuzzDir / "regressions" / "imagef" / "hdr-claims-more-rows-than-file.hdr";
    try {
        io::loadImageF(input);
        ADD_FAILURE() << "loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("the data ends early"), std::string::npos) << e.what();
    }
}

// The image8 findings: headers that claim more pixels than the file can hold, which stb
// allocated for (and decoded zeros into) before the data ran out. Each is now refused
// before stb sees the pixels (src/core/io/StbImage.cpp, checkClaimAgainstFile).
std::string image8Error(const std::string& name) {
    const fs::path input = kFuzzDir / "regressions" / "image8" / name;
    try {
        io::loadImage8(input);
    } catch (const Error& e) {
        return e.what();
    }
    return "loaded";
}

// png-chunk-lengths-past-the-end-realloc-2-GiB.png: 510 bytes (seed 3 of the CI run
// counts); a chunk length past the end of the file desynchronised stb's chunk walk, and
// an IDAT it then read claimed enough to realloc 2 GiB (libFuzzer: out-of-memory).
TEST(FuzzRegression, PngChunkRunningPastTheEndIsRefused) {
    const std::string m = image8Error("png-chunk-lengths-past-the-end-realloc-2-GiB.png");
    EXPECT_NE(m.find("claims 3907578088 bytes, more than the 434 left in the file"),
              std::string::npos)
        << m;
}

// png-16384x16384-in-74-bytes.png: 1000 zero bytes deflated to 17, claimed as 16384x16384
// RGBA; stb allocated and filled 1 GiB (3 s under ASan) before finding too few pixels.
TEST(FuzzRegression, PngClaimingMorePixelsThanItsDataHoldsIsRefused) {
    const std::string m = image8Error("png-16384x16384-in-74-bytes.png");
    EXPECT_NE(m.find("16384x16384 pixels claimed, more than 17 bytes of compressed pixel data "
                     "can hold"),
              std::string::npos)
        << m;
}

// png-16-bit-rgba-16384x16384-in-74-bytes.png: stb sizes its inflate buffer in an int;
// 16384 x (16384 x 8 + 1) bytes wrapped negative, and malloc was asked for 2^64 - 2^31
// (AddressSanitizer: allocation-size-too-big).
TEST(FuzzRegression, Png16BitNearTheTexelLimitIsRefused) {
    const std::string m = image8Error("png-16-bit-rgba-16384x16384-in-74-bytes.png");
    EXPECT_NE(m.find("PNG image of 16384x16384 at 16 bits per channel is too large to decode"),
              std::string::npos)
        << m;
}

// jpeg-16384x16384-in-613-bytes.jpg: a 613-byte JPEG whose frame header claims
// 16384x16384; stb decoded 2^28 pixels of padding before the truncation showed (21 s in
// the fuzz build, 13 s in a release build).
TEST(FuzzRegression, JpegClaimingMorePixelsThanTheFileHoldsIsRefused) {
    const std::string m = image8Error("jpeg-16384x16384-in-613-bytes.jpg");
    EXPECT_NE(m.find("16384x16384 pixels claimed, more than 613 bytes can hold"), std::string::npos)
        << m;
}

// bmp-16384x16384-in-102-bytes.bmp: the same for a BMP (10 s).
TEST(FuzzRegression, BmpClaimingMorePixelsThanTheFileHoldsIsRefused) {
    const std::string m = image8Error("bmp-16384x16384-in-102-bytes.bmp");
    EXPECT_NE(m.find("16384x16384 pixels claimed, more than 102 bytes can hold"), std::string::npos)
        << m;
}

// tga-16384x16384-in-58-bytes.tga (by hand, once the image8 target reached TGA): ten
// run-length packets claimed as 16384x16384; stb allocated 1 GiB and decoded until the
// truncation showed. TGA has no signature: loadImage8 knows it by the extension.
TEST(FuzzRegression, TgaClaimingMorePixelsThanTheFileHoldsIsRefused) {
    const std::string m = image8Error("tga-16384x16384-in-58-bytes.tga");
    EXPECT_NE(m.find("16384x16384 pixels claimed, more than 58 bytes can hold"), std::string::npos)
        << m;
}
