// Hostile meshes (io::loadMesh: glTF, GLB, OBJ): every one must end in a dermis::Error
// whose message is one line that names the file and the problem, fast and without
// allocating what the file merely claims. The inputs are made here, small; a claim of 2^28
// vertices is a 600-byte glTF whose accessor says so. Then the gltf, glb and obj fuzz
// targets' inputs: each loads or ends in a dermis::Error.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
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
}  // namespace

// ---- glTF ----------------------------------------------------------------------------

TEST(HostileGltf, ClaimedCountIsCheckedBeforeAllocating) {
    const fs::path dir = dermis::test::scratchDir("HostileGltfCount");
    Triangle t;
    t.positionCount = "268435456";  // 2^28 vertices, 3 GiB of floats if allocated first
    writeText(dir / "claim.gltf", t.json());
    EXPECT_LT(fs::file_size(dir / "claim.gltf"), 1000u);
    std::string m;
    const double s = secondsOf([&] { m = thrownMessage([&] { loadMesh(dir / "claim.gltf"); }); });
    EXPECT_NE(m.find("claim.gltf: accessor 0 (POSITION) reads bytes"), std::string::npos) << m;
    EXPECT_LT(s, 0.5);

    // Without a buffer view the values are zeros: the count is bounded on its own.
    t.positionView = false;
    writeText(dir / "zeros.gltf", t.json());
    m = thrownMessage([&] { loadMesh(dir / "zeros.gltf"); });
    EXPECT_NE(m.find("zeros.gltf: accessor 0 (POSITION) has 268435456 elements but no buffer view"),
              std::string::npos)
        << m;
}

TEST(HostileGltf, UnsupportedRequiredExtensionIsRefused) {
    const fs::path dir = dermis::test::scratchDir("HostileGltfExtension");
    Triangle t;
    t.top =
        R"("extensionsUsed":["KHR_texture_basisu"],"extensionsRequired":["KHR_texture_basisu"],)";
    writeText(dir / "ext.gltf", t.json());
    const std::string m = thrownMessage([&] { loadMesh(dir / "ext.gltf"); });
    EXPECT_NE(m.find("ext.gltf: glTF requires extension 'KHR_texture_basisu', which dermis does "
                     "not support"),
              std::string::npos)
        << m;
    // Used but not required: the file loads.
    t.top = R"("extensionsUsed":["KHR_texture_basisu"],)";
    writeText(dir / "used.gltf", t.json());
    EXPECT_EQ(thrownMessage([&] { loadMesh(dir / "used.gltf"); }), "");
}

TEST(HostileGltf, UrisStayInsideTheFilesFolder) {
    const fs::path dir = dermis::test::scratchDir("HostileGltfUri");
    fs::create_directories(dir / "assets" / "sub");
    Triangle t;
    const std::vector<uint8_t> data = t.bin();
    {
        std::ofstream out(dir / "assets" / "tri.bin", std::ios::binary);
        out.write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size()));
    }
    writeText(dir / "secret.bin", std::string(data.size(), 'x'));
    auto load = [&](const std::string& uri, const std::string& extraTop = {}) {
        Triangle u;
        u.bufferUri = uri;
        u.top = extraTop;
        writeText(dir / "assets" / "m.gltf", u.json());
        return thrownMessage([&] { loadMesh(dir / "assets" / "m.gltf"); });
    };
    EXPECT_EQ(load("tri.bin"), "");
    EXPECT_EQ(load("sub/../tri.bin"), "");
    EXPECT_EQ(load("./tri.bin"), "");

    std::string m = load("../../etc/passwd");
    EXPECT_NE(m.find("m.gltf: buffers[0].uri '../../etc/passwd' leaves the glTF file's folder"),
              std::string::npos)
        << m;
    m = load("../secret.bin");
    EXPECT_NE(m.find("leaves the glTF file's folder"), std::string::npos) << m;
    m = load("%2e%2e/secret.bin");  // percent-decoded as tinygltf decodes it
    EXPECT_NE(m.find("leaves the glTF file's folder"), std::string::npos) << m;
    m = load("/etc/passwd");
    EXPECT_NE(m.find("is an absolute path"), std::string::npos) << m;
    m = load("file:///etc/passwd");
    EXPECT_NE(m.find("has a URI scheme"), std::string::npos) << m;

    // A uri naming a folder: an error naming the folder, not std::bad_alloc.
    m = load("sub");
    EXPECT_NE(m.find("m.gltf: cannot read a buffer it names"), std::string::npos) << m;
    EXPECT_NE(m.find("sub: is a folder, not a file"), std::string::npos) << m;
    expectOneLine(m);

    // Images are read by tinygltf (not decoded): the same rules.
    m = load("tri.bin", R"("images":[{"uri":"../secret.png"}],)");
    EXPECT_NE(m.find("m.gltf: images[0].uri '../secret.png' leaves the glTF file's folder"),
              std::string::npos)
        << m;
}

TEST(HostileGltf, DeepNestingFailsFast) {
    const fs::path dir = dermis::test::scratchDir("HostileGltfDeep");
    Triangle t;
    const size_t depth = 100000;
    t.top = "\"extras\":" + std::string(depth, '[') + std::string(depth, ']') + ",";
    writeText(dir / "deep.gltf", t.json());
    std::string m;
    const double s = secondsOf([&] { m = thrownMessage([&] { loadMesh(dir / "deep.gltf"); }); });
    EXPECT_NE(m.find("deep.gltf: arrays and objects are nested more than 256 levels deep"),
              std::string::npos)
        << m;
    EXPECT_LT(s, 1.0);
    // 200 levels are fine.
    t.top = "\"extras\":" + std::string(200, '[') + std::string(200, ']') + ",";
    writeText(dir / "ok.gltf", t.json());
    EXPECT_EQ(thrownMessage([&] { loadMesh(dir / "ok.gltf"); }), "");
}

TEST(HostileGltf, QuantizedPositionNeedsTheExtension) {
    const fs::path dir = dermis::test::scratchDir("HostileGltfQuantized");
    Triangle t;
    t.positionComponentType = 5123;  // UNSIGNED_SHORT
    writeText(dir / "q.gltf", t.json());
    const std::string m = thrownMessage([&] { loadMesh(dir / "q.gltf"); });
    EXPECT_NE(
        m.find("q.gltf: accessor 0 (POSITION) has component type UNSIGNED_SHORT; POSITION must "
               "be FLOAT unless the file declares KHR_mesh_quantization"),
        std::string::npos)
        << m;
    EXPECT_EQ(m.find("TEXCOORD"), std::string::npos) << m;

    // Declared: integer positions as they are, normalized ones divided by 65535.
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

// ---- OBJ -----------------------------------------------------------------------------

const char* const kObjTail = "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n";

TEST(HostileObj, IndentedNanIsAnError) {
    const fs::path dir = dermis::test::scratchDir("HostileObjNan");
    writeText(dir / "nan.obj", std::string("v 0 0 0\n  v nan nan nan\nv 0 1 0\n") + kObjTail +
                                   "f 1/1/1 2/2/1 3/3/1\n");
    std::string m = thrownMessage([&] { loadMesh(dir / "nan.obj"); });
    EXPECT_NE(m.find("nan.obj: line 2: 'nan' is a NaN or Inf number"), std::string::npos) << m;
    writeText(dir / "tab.obj", std::string("v 0 0 0\n\tvn inf 0 0\nv 1 0 0\nv 0 1 0\n") + kObjTail +
                                   "f 1/1/1 3/2/1 4/3/1\n");
    m = thrownMessage([&] { loadMesh(dir / "tab.obj"); });
    EXPECT_NE(m.find("tab.obj: line 2: 'inf' is a NaN or Inf number"), std::string::npos) << m;
}

TEST(HostileObj, FaceIndexBeyondIntIsAnError) {
    const fs::path dir = dermis::test::scratchDir("HostileObjIndex");
    writeText(dir / "idx.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n") + kObjTail +
                                   "f 1/1/1 2/2/1 99999999999999999999/3/1\n");
    std::string m = thrownMessage([&] { loadMesh(dir / "idx.obj"); });
    EXPECT_NE(m.find("idx.obj: line 8: face index '99999999999999999999/3/1' is out of range"),
              std::string::npos)
        << m;
    writeText(dir / "neg.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n") + kObjTail +
                                   "f 1/1/1 2/2/1 3/3/-2147483649\n");
    m = thrownMessage([&] { loadMesh(dir / "neg.obj"); });
    EXPECT_NE(m.find("out of range"), std::string::npos) << m;
    // Relative and ordinary indices still load.
    writeText(dir / "ok.obj",
              std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n") + kObjTail + "  f -3/1/1 2/2/1 3/-1/-1\n");
    EXPECT_EQ(thrownMessage([&] { loadMesh(dir / "ok.obj"); }), "");
}

TEST(HostileObj, HugeTokensAreClippedInMessages) {
    const fs::path dir = dermis::test::scratchDir("HostileObjClip");
    writeText(dir / "huge.obj", "v 1" + std::string(1000000, '0') + " 0 0\n" +
                                    "v 1 0 0\nv 0 1 0\n" + kObjTail + "f 1/1/1 2/2/1 3/3/1\n");
    const std::string m = thrownMessage([&] { loadMesh(dir / "huge.obj"); });
    EXPECT_NE(m.find("huge.obj: line 1: '1000"), std::string::npos) << m;
    EXPECT_NE(m.find("...'"), std::string::npos) << m;
    EXPECT_LT(m.size(), 300u) << m.size();
}

TEST(HostileObj, FileNameWithANewlineStaysOneLine) {
    const fs::path dir = dermis::test::scratchDir("HostileObjName");
    const fs::path file = dir / "two\nlines.obj";
    writeText(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");  // no UVs
    const std::string m = thrownMessage([&] { loadMesh(file); });
    expectOneLine(m);
    EXPECT_NE(m.find("two\\nlines.obj: mesh has no TEXCOORD_0"), std::string::npos) << m;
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
