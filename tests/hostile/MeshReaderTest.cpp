// Hostile meshes (io::loadMesh: glTF, GLB, OBJ), one table: every input in it must end in a
// dermis::Error whose message is one line that names the file and the problem, within its
// time and without allocating what the file merely claims. The inputs are made here, small
// (a claim of 2^28 vertices is a 600-byte glTF whose accessor says so). A second table holds
// their valid neighbours, which must load: the checks refuse the hostile case, not the
// format. Then the gltf, glb and obj fuzz targets' inputs: each loads or ends in an Error.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/io/mesh/MeshLoader.h"
#include "hostile/HostileSupport.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::io;
namespace fs = std::filesystem;

using dermis::test::base64;
using dermis::test::thrownMessage;
using dermis::test::writeText;
using dermis::test::hostile::expectLoadsOrError;
using dermis::test::hostile::expectOneLine;
using dermis::test::hostile::secondsOf;

namespace {

template <typename T>
void put(std::vector<uint8_t>& out, const std::vector<T>& values) {
    const auto* p = reinterpret_cast<const uint8_t*>(values.data());
    out.insert(out.end(), p, p + values.size() * sizeof(T));
}

// One non-indexed triangle. POSITION is three floats per vertex, or (quantized) three
// 16-bit values per vertex padded to an 8-byte stride.
struct Triangle {
    int positionComponentType = 5126;  // FLOAT; 5123 UNSIGNED_SHORT
    bool positionNormalized = false;
    std::vector<uint16_t> quantizedPositions{0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0};  // with padding
    std::string top;                  // more top-level members, each ending in ','
    std::string bufferUri;            // "" → a data URI
    std::string positionCount = "3";  // what the accessor claims
    bool positionView = true;

    std::vector<uint8_t> bin() const {
        std::vector<uint8_t> out;
        if (positionComponentType == 5126)
            put(out, std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
        else
            put(out, quantizedPositions);
        put(out, std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1});
        put(out, std::vector<float>{0, 1, 1, 1, 0, 0});
        return out;
    }

    std::string json() const {
        const std::vector<uint8_t> data = bin();
        const size_t posBytes = positionComponentType == 5126 ? 36 : 24;
        const std::string posView =
            positionComponentType == 5126
                ? fmt::format(R"({{"buffer":0,"byteOffset":0,"byteLength":{}}})", posBytes)
                : fmt::format(R"({{"buffer":0,"byteOffset":0,"byteLength":{},"byteStride":8}})",
                              posBytes);
        const std::string uri =
            bufferUri.empty() ? "data:application/octet-stream;base64," + base64(data) : bufferUri;
        return fmt::format(
            R"({{{}"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],)"
            R"("meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2}}}}]}}],)"
            R"("accessors":[{{{}"componentType":{},"normalized":{},"count":{},"type":"VEC3"}},)"
            R"({{"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}},)"
            R"({{"bufferView":2,"componentType":5126,"count":3,"type":"VEC2"}}],)"
            R"("bufferViews":[{},{{"buffer":0,"byteOffset":{},"byteLength":36}},)"
            R"({{"buffer":0,"byteOffset":{},"byteLength":24}}],)"
            R"("buffers":[{{"byteLength":{},"uri":"{}"}}]}})",
            top, positionView ? R"("bufferView":0,)" : "", positionComponentType,
            positionNormalized ? "true" : "false", positionCount, posView, posBytes, posBytes + 36,
            data.size(), uri);
    }
};
// ---- the table ------------------------------------------------------------------------

const char* const kObjTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const char* const kObjTail = "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n";

std::string gltfWith(const std::function<void(Triangle&)>& edit) {
    Triangle t;
    edit(t);
    return t.json();
}

std::string gltfWithBuffer(const std::string& uri, const std::string& top = {}) {
    return gltfWith([&](Triangle& t) {
        t.bufferUri = uri;
        t.top = top;
    });
}

std::string nested(size_t depth) {
    return gltfWith([&](Triangle& t) {
        t.top = "\"extras\":" + std::string(depth, '[') + std::string(depth, ']') + ",";
    });
}

// One input: `file` (under the case's folder, which holds assets/tri.bin, the triangle's
// buffer, secret.bin beside assets/ and an empty folder assets/sub) with `contents`.
struct MeshInput {
    const char* name;  // the test's name
    const char* file;  // relative to the case's folder
    std::function<std::string()> contents;
    const char* expected = "";      // Refusals: a substring of the message (after the file name)
    const char* alsoExpected = "";  // and another
    double maxSeconds = 1.0;        // Refusals: how long the refusal may take
    const char* notExpected = nullptr;  // Refusals: a word the message must not hold
    size_t maxChars = 400;              // Refusals: the message's length at most
};

class MeshInputTest : public ::testing::TestWithParam<MeshInput> {
protected:
    fs::path write() const {
        const MeshInput& in = GetParam();
        const fs::path dir = dermis::test::scratchDir(std::string("MeshInput") + in.name);
        fs::create_directories(dir / "assets" / "sub");
        const std::vector<uint8_t> data = Triangle{}.bin();
        std::ofstream(dir / "assets" / "tri.bin", std::ios::binary)
            .write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size()));
        writeText(dir / "secret.bin", std::string(data.size(), 'x'));
        const fs::path file = dir / in.file;
        writeText(file, in.contents());
        return file;
    }
};

class MeshRefusal : public MeshInputTest {};
class MeshAccepted : public MeshInputTest {};

TEST_P(MeshRefusal, IsOneLineNamingTheFileAndTheProblem) {
    const MeshInput& in = GetParam();
    const fs::path file = write();
    std::string m;
    const double s = secondsOf([&] { m = thrownMessage([&] { loadMesh(file); }); });
    expectOneLine(m);
    // The file is named (a newline in its name escaped), then the problem.
    std::string name = file.filename().string();
    for (size_t at = name.find('\n'); at != std::string::npos; at = name.find('\n', at + 2))
        name.replace(at, 1, "\\n");
    EXPECT_NE(m.find(name + ": "), std::string::npos) << m;
    EXPECT_NE(m.find(in.expected), std::string::npos) << m;
    EXPECT_NE(m.find(in.alsoExpected), std::string::npos) << m;
    if (in.notExpected) {
        EXPECT_EQ(m.find(in.notExpected), std::string::npos) << m;
    }
    EXPECT_LT(s, in.maxSeconds);
    EXPECT_LT(m.size(), in.maxChars) << m.size();
}

TEST_P(MeshAccepted, Loads) {
    const fs::path file = write();
    EXPECT_EQ(thrownMessage([&] { loadMesh(file); }), "");
}

INSTANTIATE_TEST_SUITE_P(
    Hostile, MeshRefusal,
    ::testing::Values(
        // ---- glTF
        // 2^28 vertices, 3 GiB of floats if allocated before the check.
        MeshInput{"ClaimedCountBeyondTheBuffer", "claim.gltf",
                  [] { return gltfWith([](Triangle& g) { g.positionCount = "268435456"; }); },
                  "accessor 0 (POSITION) reads bytes", "", 0.5},
        // Without a buffer view the values are zeros: the count is bounded on its own.
        MeshInput{"ClaimedCountWithoutABufferView", "zeros.gltf",
                  [] {
                      return gltfWith([](Triangle& g) {
                          g.positionCount = "268435456";
                          g.positionView = false;
                      });
                  },
                  "accessor 0 (POSITION) has 268435456 elements but no buffer view", "", 0.5},
        MeshInput{"UnsupportedRequiredExtension", "ext.gltf",
                  [] {
                      return gltfWith([](Triangle& g) {
                          g.top = R"("extensionsUsed":["KHR_texture_basisu"],)"
                                  R"("extensionsRequired":["KHR_texture_basisu"],)";
                      });
                  },
                  "glTF requires extension 'KHR_texture_basisu', which dermis does not support"},
        MeshInput{"BufferUriLeavingTheFolder", "assets/m.gltf",
                  [] { return gltfWithBuffer("../../etc/passwd"); },
                  "buffers[0].uri '../../etc/passwd' leaves the glTF file's folder"},
        MeshInput{"BufferUriToASiblingOfTheFolder", "assets/m.gltf",
                  [] { return gltfWithBuffer("../secret.bin"); }, "leaves the glTF file's folder"},
        // Percent-decoded as tinygltf decodes it.
        MeshInput{"PercentEncodedBufferUriLeavingTheFolder", "assets/m.gltf",
                  [] { return gltfWithBuffer("%2e%2e/secret.bin"); },
                  "leaves the glTF file's folder"},
        MeshInput{"AbsoluteBufferUri", "assets/m.gltf",
                  [] { return gltfWithBuffer("/etc/passwd"); }, "is an absolute path"},
        MeshInput{"BufferUriWithAScheme", "assets/m.gltf",
                  [] { return gltfWithBuffer("file:///etc/passwd"); }, "has a URI scheme"},
        // A uri naming a folder: an error naming the folder, not std::bad_alloc.
        MeshInput{"BufferUriNamingAFolder", "assets/m.gltf", [] { return gltfWithBuffer("sub"); },
                  "cannot read a buffer it names", "sub: is a folder, not a file"},
        // Images are read by tinygltf (not decoded): the same rules.
        MeshInput{
            "ImageUriLeavingTheFolder", "assets/m.gltf",
            [] { return gltfWithBuffer("tri.bin", R"("images":[{"uri":"../secret.png"}],)"); },
            "images[0].uri '../secret.png' leaves the glTF file's folder"},
        MeshInput{"DeepNesting", "deep.gltf", [] { return nested(100000); },
                  "arrays and objects are nested more than 256 levels deep"},
        MeshInput{"QuantizedPositionWithoutTheExtension", "q.gltf",
                  [] { return gltfWith([](Triangle& g) { g.positionComponentType = 5123; }); },
                  "accessor 0 (POSITION) has component type UNSIGNED_SHORT; POSITION must be "
                  "FLOAT unless the file declares KHR_mesh_quantization",
                  "", 1.0, "TEXCOORD"},
        // ---- OBJ
        MeshInput{"ObjIndentedNan", "nan.obj",
                  [] {
                      return std::string("v 0 0 0\n  v nan nan nan\nv 0 1 0\n") + kObjTail +
                             "f 1/1/1 2/2/1 3/3/1\n";
                  },
                  "line 2: 'nan' is a NaN or Inf number"},
        MeshInput{"ObjTabIndentedInf", "tab.obj",
                  [] {
                      return std::string("v 0 0 0\n\tvn inf 0 0\nv 1 0 0\nv 0 1 0\n") + kObjTail +
                             "f 1/1/1 3/2/1 4/3/1\n";
                  },
                  "line 2: 'inf' is a NaN or Inf number"},
        MeshInput{"ObjFaceIndexBeyondInt", "idx.obj",
                  [] {
                      return std::string(kObjTriangle) + kObjTail +
                             "f 1/1/1 2/2/1 99999999999999999999/3/1\n";
                  },
                  "line 8: face index '99999999999999999999/3/1' is out of range"},
        MeshInput{
            "ObjNegativeFaceIndexBeyondInt", "neg.obj",
            [] { return std::string(kObjTriangle) + kObjTail + "f 1/1/1 2/2/1 3/3/-2147483649\n"; },
            "out of range"},
        // A megabyte-long number: the message quotes its start and clips the rest.
        MeshInput{"ObjHugeToken", "huge.obj",
                  [] {
                      return "v 1" + std::string(1000000, '0') + " 0 0\n" + "v 1 0 0\nv 0 1 0\n" +
                             kObjTail + "f 1/1/1 2/2/1 3/3/1\n";
                  },
                  "line 1: '1000", "...'", 1.0, nullptr, 300},
        MeshInput{"ObjFileNameWithANewline", "two\nlines.obj",
                  [] { return std::string(kObjTriangle) + "vn 0 0 1\nf 1//1 2//1 3//1\n"; },
                  "mesh has no TEXCOORD_0"}),
    [](const auto& param) { return std::string(param.param.name); });

INSTANTIATE_TEST_SUITE_P(Hostile, MeshAccepted,
                         ::testing::Values(
                             // Used but not required: the file loads.
                             MeshInput{"ExtensionUsedButNotRequired", "used.gltf",
                                       [] {
                                           return gltfWith([](Triangle& g) {
                                               g.top =
                                                   R"("extensionsUsed":["KHR_texture_basisu"],)";
                                           });
                                       }},
                             MeshInput{"BufferUriBesideTheFile", "assets/m.gltf",
                                       [] { return gltfWithBuffer("tri.bin"); }},
                             MeshInput{"BufferUriThroughASubfolder", "assets/m.gltf",
                                       [] { return gltfWithBuffer("sub/../tri.bin"); }},
                             MeshInput{"BufferUriWithADotSegment", "assets/m.gltf",
                                       [] { return gltfWithBuffer("./tri.bin"); }},
                             MeshInput{"NestingOf200Levels", "ok.gltf", [] { return nested(200); }},
                             MeshInput{"ObjRelativeAndOrdinaryIndices", "ok.obj",
                                       [] {
                                           return std::string(kObjTriangle) + kObjTail +
                                                  "  f -3/1/1 2/2/1 3/-1/-1\n";
                                       }}),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace

// ---- values a refusal's valid neighbour loads with ---------------------------------------

TEST(HostileGltf, QuantizedPositionLoadsWithTheExtension) {
    const fs::path dir = dermis::test::scratchDir("HostileGltfQuantized");
    Triangle t;
    t.positionComponentType = 5123;  // UNSIGNED_SHORT
    // Declared (the table above refuses it undeclared): integer positions as they are, normalized
    // ones divided by 65535.
    t.top =
        R"("extensionsUsed":["KHR_mesh_quantization"],"extensionsRequired":["KHR_mesh_quantization"],)";
    writeText(dir / "q.gltf", t.json());
    Mesh mesh;
    ASSERT_EQ(thrownMessage([&] { mesh = loadMesh(dir / "q.gltf"); }), "");
    ASSERT_EQ(mesh.vertices.size(), 3u);
    EXPECT_EQ(mesh.vertices[1].posObject, glm::vec3(2, 0, 0));
    EXPECT_EQ(mesh.vertices[2].posObject, glm::vec3(0, 2, 0));
    t.positionNormalized = true;
    t.quantizedPositions = {0, 0, 0, 0, 65535, 0, 0, 0, 0, 32768, 0, 0};
    writeText(dir / "qn.gltf", t.json());
    ASSERT_EQ(thrownMessage([&] { mesh = loadMesh(dir / "qn.gltf"); }), "");
    EXPECT_EQ(mesh.vertices[1].posObject, glm::vec3(1, 0, 0));
    EXPECT_NEAR(mesh.vertices[2].posObject.y, 32768.0f / 65535.0f, 1e-6f);
    EXPECT_EQ(mesh.boundsMax.x, 1.0f);
}

// ---- the fuzz targets' inputs ----------------------------------------------------------

TEST(FuzzRegression, GltfInputsLoadOrThrowError) {
    expectLoadsOrError("gltf", "input.gltf", [](const fs::path& p, size_t) { io::loadMesh(p); });
}

TEST(FuzzRegression, GlbInputsLoadOrThrowError) {
    expectLoadsOrError("glb", "input.glb", [](const fs::path& p, size_t) { io::loadMesh(p); });
}

TEST(FuzzRegression, ObjInputsLoadOrThrowError) {
    expectLoadsOrError("obj", "input.obj", [](const fs::path& p, size_t) { io::loadMesh(p); });
}
