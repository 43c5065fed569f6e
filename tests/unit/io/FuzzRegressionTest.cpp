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
#include <vector>

#include "app/FitParams.h"
#include "core/io/Image.h"
#include "core/io/MeshLoader.h"
#include "core/physics/Error.h"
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
// and the fuzz targets name their input so) and runs `load` on it.
template <typename Load>
void expectLoadsOrError(const std::string& target, const char* name, Load&& load) {
    const std::vector<fs::path> inputs = inputsOf(target);
    ASSERT_FALSE(inputs.empty()) << "no inputs in " << (kFuzzDir / "corpus" / target);
    const fs::path dir = fs::temp_directory_path() / ("dermis-fuzz-regression-" + target);
    fs::create_directories(dir);
    for (const fs::path& input : inputs) {
        SCOPED_TRACE(input.string());
        const fs::path copy = dir / name;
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
    expectLoadsOrError("image8", "input.img", [](const fs::path& p, size_t size) {
        const io::Image8 image = io::loadImage8(p, int(size % 5));
        EXPECT_EQ(image.pixels.size(), image.expectedSize());
    });
}

TEST(FuzzRegression, ImageFInputsLoadOrThrowError) {
    expectLoadsOrError("imagef", "input.img", [](const fs::path& p, size_t) {
        const io::ImageF image = io::loadImageF(p);
        EXPECT_EQ(image.pixels.size(), image.expectedSize());
        EXPECT_FALSE(io::findNonFinite(image).has_value());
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
