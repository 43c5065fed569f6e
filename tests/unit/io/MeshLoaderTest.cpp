#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <glm/geometric.hpp>
#include <limits>
#include <string>
#include <vector>

#include "dermis/asset/ProceduralMesh.h"
#include "dermis/asset/Tangents.h"
#include "dermis/base/Error.h"
#include "dermis/io/mesh/MeshLoader.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::io;
namespace fs = std::filesystem;

using dermis::test::base64;
using dermis::test::thrownMessage;
using dermis::test::writeText;

namespace {

void writeBytes(const fs::path& p, const std::vector<uint8_t>& bytes, size_t count) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(count));
}

// A tiny glTF made in the test: one primitive with the attributes asked for, its binary
// data either embedded as a base64 data URI (.gltf) or in a GLB container.
struct GltfSpec {
    // One triangle in the XY plane facing +Z. UVs follow glTF (v down): u along +X,
    // v = 0 at the top (y = 1).
    std::vector<float> positions{0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, 1};
    std::vector<float> uvs{0, 1, 1, 1, 0, 0};
    std::vector<float> tangents;  // optional
    std::vector<uint32_t> indices{0, 1, 2};
    bool withNormals = true, withUvs = true;
    std::string nodes = R"([{"mesh": 0}])";
    std::string extra;  // more top-level JSON members, each with a leading comma
    int positionCountOverride = -1;
    std::string bufferUri;  // set to use an external buffer file instead

    std::vector<uint8_t> bin() const {
        std::vector<uint8_t> out;
        auto put = [&](const void* p, size_t n) {
            out.insert(out.end(), static_cast<const uint8_t*>(p),
                       static_cast<const uint8_t*>(p) + n);
        };
        put(positions.data(), positions.size() * 4);
        put(normals.data(), normals.size() * 4);
        put(uvs.data(), uvs.size() * 4);
        put(tangents.data(), tangents.size() * 4);
        put(indices.data(), indices.size() * 4);
        return out;
    }

    std::string json(bool glb) const {
        const size_t n = positions.size() / 3;
        size_t offset = 0;
        std::string views, accessors, attributes;
        int index = 0;
        auto add = [&](const std::string& name, const std::vector<float>& data, int comps,
                       const char* type) {
            if (data.empty()) return;
            views += fmt::format(R"({}{{"buffer":0,"byteOffset":{},"byteLength":{}}})",
                                 index ? "," : "", offset, data.size() * 4);
            const size_t count = name == "POSITION" && positionCountOverride >= 0
                                     ? size_t(positionCountOverride)
                                     : data.size() / size_t(comps);
            accessors +=
                fmt::format(R"({}{{"bufferView":{},"componentType":5126,"count":{},"type":"{}"}})",
                            index ? "," : "", index, count, type);
            attributes += fmt::format(R"({}"{}":{})", index ? "," : "", name, index);
            offset += data.size() * 4;
            ++index;
        };
        add("POSITION", positions, 3, "VEC3");
        if (withNormals)
            add("NORMAL", normals, 3, "VEC3");
        else
            offset += normals.size() * 4;
        if (withUvs)
            add("TEXCOORD_0", uvs, 2, "VEC2");
        else
            offset += uvs.size() * 4;
        add("TANGENT", tangents, 4, "VEC4");
        views += fmt::format(R"(,{{"buffer":0,"byteOffset":{},"byteLength":{}}})", offset,
                             indices.size() * 4);
        accessors +=
            fmt::format(R"(,{{"bufferView":{},"componentType":5125,"count":{},"type":"SCALAR"}})",
                        index, indices.size());
        (void)n;
        const std::vector<uint8_t> data = bin();
        const std::string uri =
            glb ? ""
                : fmt::format(R"(,"uri":"{}")",
                              bufferUri.empty()
                                  ? "data:application/octet-stream;base64," + base64(data)
                                  : bufferUri);
        return fmt::format(
            R"({{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":{},)"
            R"("meshes":[{{"primitives":[{{"attributes":{{{}}},"indices":{}}}]}}],)"
            R"("accessors":[{}],"bufferViews":[{}],"buffers":[{{"byteLength":{}{}}}]{}}})",
            nodes, attributes, index, accessors, views, data.size(), uri, extra);
    }

    std::vector<uint8_t> glb() const {
        std::string text = json(true);
        while (text.size() % 4) text += ' ';
        std::vector<uint8_t> data = bin();
        while (data.size() % 4) data.push_back(0);
        std::vector<uint8_t> out;
        auto put32 = [&](uint32_t v) {
            for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
        };
        out.insert(out.end(), {'g', 'l', 'T', 'F'});
        put32(2);
        put32(uint32_t(12 + 8 + text.size() + 8 + data.size()));
        put32(uint32_t(text.size()));
        put32(0x4E4F534A);  // JSON
        out.insert(out.end(), text.begin(), text.end());
        put32(uint32_t(data.size()));
        put32(0x004E4942);  // BIN
        out.insert(out.end(), data.begin(), data.end());
        return out;
    }
};

fs::path writeGltf(const fs::path& dir, const std::string& name, const GltfSpec& spec) {
    writeText(dir / name, spec.json(false));
    return dir / name;
}

// Sign of the triangle's geometric normal along its vertices' normal: > 0 means
// counter-clockwise seen from the side the normal points to.
float windingAgreement(const Mesh& mesh, size_t triangle) {
    const Vertex& a = mesh.vertices[mesh.indices[3 * triangle]];
    const Vertex& b = mesh.vertices[mesh.indices[3 * triangle + 1]];
    const Vertex& c = mesh.vertices[mesh.indices[3 * triangle + 2]];
    return glm::dot(glm::cross(b.posObject - a.posObject, c.posObject - a.posObject),
                    a.normalObject + b.normalObject + c.normalObject);
}

void expectValidTangentFrames(const Mesh& mesh) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        const glm::vec3 t(v.tangentObject);
        ASSERT_NEAR(glm::length(v.normalObject), 1.0f, 1e-4f) << "vertex " << i;
        ASSERT_NEAR(glm::length(t), 1.0f, 1e-4f) << "vertex " << i;
        ASSERT_NEAR(glm::dot(t, v.normalObject), 0.0f, 1e-3f) << "vertex " << i;
        ASSERT_TRUE(v.tangentObject.w == 1.0f || v.tangentObject.w == -1.0f) << "vertex " << i;
    }
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace

// ---- procedural meshes and tangents -----------------------------------------------

TEST(MakePlane, LayoutUvsWindingAndTangents) {
    const Mesh plane = asset::makePlane(4.0f, 2.0f, 4, 2);
    EXPECT_EQ(plane.vertices.size(), 15u);
    EXPECT_EQ(plane.indices.size(), 4u * 2u * 6u);
    EXPECT_EQ(plane.boundsMin, glm::vec3(-2.0f, -1.0f, 0.0f));
    EXPECT_EQ(plane.boundsMax, glm::vec3(2.0f, 1.0f, 0.0f));
    for (const Vertex& v : plane.vertices) {
        // u = 0 at −X, v = 0 at the top edge (+Y).
        EXPECT_FLOAT_EQ(v.uv.x, (v.posObject.x + 2.0f) / 4.0f);
        EXPECT_FLOAT_EQ(v.uv.y, (1.0f - v.posObject.y) / 2.0f);
        EXPECT_EQ(v.normalObject, glm::vec3(0, 0, 1));
        EXPECT_EQ(v.tangentObject, glm::vec4(1, 0, 0, 1));
    }
    for (size_t t = 0; t < plane.indices.size() / 3; ++t)
        EXPECT_GT(windingAgreement(plane, t), 0.0f) << "triangle " << t << " faces +Z";
    EXPECT_NE(thrownMessage([] { asset::makePlane(0.0f, 1.0f, 1, 1); }), "");
    EXPECT_NE(thrownMessage([] { asset::makePlane(1.0f, 1.0f, 0, 1); }), "");
}

TEST(Tangents, PlaneTangentIsPlusUWithPositiveSign) {
    Mesh plane = asset::makePlane(3.0f, 1.0f, 3, 2);
    for (Vertex& v : plane.vertices) v.tangentObject = glm::vec4(0.0f);
    asset::computeTangents(plane);
    for (const Vertex& v : plane.vertices) {
        EXPECT_NEAR(v.tangentObject.x, 1.0f, 1e-5f);
        EXPECT_NEAR(v.tangentObject.y, 0.0f, 1e-5f);
        EXPECT_NEAR(v.tangentObject.z, 0.0f, 1e-5f);
        // bitangent = cross(n, t) * w = +Y, toward v = 0 (the image's top row).
        EXPECT_EQ(v.tangentObject.w, 1.0f);
    }
}

TEST(Tangents, MirroredUvsFlipTheSign) {
    // u mirrored: +u now runs along −X; the bitangent (toward v = 0) is still +Y, and
    // cross(Z, −X) = −Y, so w = −1.
    Mesh plane = asset::makePlane(2.0f, 2.0f, 2, 2);
    for (Vertex& v : plane.vertices) v.uv.x = 1.0f - v.uv.x;
    asset::computeTangents(plane);
    for (const Vertex& v : plane.vertices) {
        EXPECT_NEAR(v.tangentObject.x, -1.0f, 1e-5f);
        EXPECT_EQ(v.tangentObject.w, -1.0f);
    }
    // v mirrored (OBJ's convention, unflipped): the tangent stays +X, w = −1.
    Mesh flippedV = asset::makePlane(2.0f, 2.0f, 2, 2);
    for (Vertex& v : flippedV.vertices) v.uv.y = 1.0f - v.uv.y;
    asset::computeTangents(flippedV);
    for (const Vertex& v : flippedV.vertices) {
        EXPECT_NEAR(v.tangentObject.x, 1.0f, 1e-5f);
        EXPECT_EQ(v.tangentObject.w, -1.0f);
    }
}

TEST(Tangents, DegenerateUvsGiveAPerpendicularUnitTangent) {
    Mesh plane = asset::makePlane(2.0f, 2.0f, 2, 2);
    for (Vertex& v : plane.vertices) v.uv = glm::vec2(0.25f);  // every UV triangle has zero area
    plane.vertices[0].normalObject = glm::normalize(glm::vec3(1, 0, 1));
    asset::computeTangents(plane);
    expectValidTangentFrames(plane);
}

TEST(MakeSphere, NormalsWindingAndTangents) {
    const float radius = 2.5f;
    Mesh sphere = asset::makeSphere(radius, 16, 8);
    EXPECT_EQ(sphere.vertices.size(), 17u * 9u);
    EXPECT_EQ(sphere.indices.size(), (16u * 8u * 2u - 2u * 16u) * 3u);
    EXPECT_NEAR(sphere.boundsMax.y, radius, 1e-5f);
    EXPECT_NEAR(sphere.boundsMin.y, -radius, 1e-5f);
    for (const Vertex& v : sphere.vertices) {
        EXPECT_NEAR(glm::length(v.posObject), radius, 1e-5f);
        EXPECT_NEAR(glm::length(v.normalObject - v.posObject / radius), 0.0f, 1e-5f);
        EXPECT_GE(v.uv.x, 0.0f);
        EXPECT_LE(v.uv.x, 1.0f);
        EXPECT_NEAR(v.uv.y,
                    std::acos(std::clamp(v.posObject.y / radius, -1.0f, 1.0f)) / 3.14159265f, 1e-5f)
            << "v = 0 at +Y";
    }
    for (size_t t = 0; t < sphere.indices.size() / 3; ++t)
        ASSERT_GT(windingAgreement(sphere, t), 0.0f) << "triangle " << t << " faces outward";
    expectValidTangentFrames(sphere);

    // The generated tangents agree with the analytic ones away from the poles.
    Mesh generated = sphere;
    asset::computeTangents(generated);
    for (size_t i = 0; i < sphere.vertices.size(); ++i) {
        if (std::abs(sphere.vertices[i].normalObject.y) > 0.99f) continue;
        EXPECT_GT(glm::dot(glm::vec3(generated.vertices[i].tangentObject),
                           glm::vec3(sphere.vertices[i].tangentObject)),
                  0.98f)
            << "vertex " << i;
        EXPECT_EQ(generated.vertices[i].tangentObject.w, 1.0f) << "vertex " << i;
    }
    EXPECT_NE(thrownMessage([] { asset::makeSphere(1.0f, 2, 8); }), "");
    EXPECT_NE(thrownMessage([] { asset::makeSphere(-1.0f, 8, 8); }), "");
}

// ---- glTF -------------------------------------------------------------------------

TEST(GltfLoader, LoadsEmbeddedTriangleAndGlb) {
    const fs::path dir = dermis::test::scratchDir("GltfLoads");
    GltfSpec spec;
    for (const fs::path& file : {writeGltf(dir, "tri.gltf", spec), dir / "tri.glb"}) {
        if (file.extension() == ".glb") writeBytes(file, spec.glb(), spec.glb().size());
        const Mesh mesh = loadMesh(file);
        EXPECT_EQ(mesh.name, file.filename().string());
        ASSERT_EQ(mesh.vertices.size(), 3u);
        EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
        EXPECT_EQ(mesh.boundsMin, glm::vec3(0, 0, 0));
        EXPECT_EQ(mesh.boundsMax, glm::vec3(1, 1, 0));
        EXPECT_EQ(mesh.vertices[2].uv, glm::vec2(0, 0)) << "glTF UVs are taken as they are";
        for (const Vertex& v : mesh.vertices) {
            EXPECT_NEAR(v.tangentObject.x, 1.0f, 1e-5f);  // generated: +u = +X
            EXPECT_EQ(v.tangentObject.w, 1.0f);
        }
    }
}

TEST(GltfLoader, MeshWithoutUvsIsAnError) {
    const fs::path dir = dermis::test::scratchDir("GltfNoUvs");
    GltfSpec spec;
    spec.withUvs = false;
    const fs::path file = writeGltf(dir, "nouv.gltf", spec);
    EXPECT_EQ(thrownMessage([&] { loadMesh(file); }),
              file.string() + ": mesh has no TEXCOORD_0 / vt; texture-space diffusion needs UVs");
}

TEST(GltfLoader, MeshWithoutNormalsIsAnError) {
    const fs::path dir = dermis::test::scratchDir("GltfNoNormals");
    GltfSpec spec;
    spec.withNormals = false;
    const fs::path file = writeGltf(dir, "nonormal.gltf", spec);
    EXPECT_NE(thrownMessage([&] { loadMesh(file); }).find(file.string() + ": mesh has no NORMAL"),
              std::string::npos);
}

TEST(GltfLoader, NodeTransformsAreApplied) {
    const fs::path dir = dermis::test::scratchDir("GltfTransforms");
    GltfSpec spec;
    // Parent translates by +10 x; child rotates 90° about Z, then scales by 2.
    spec.nodes = R"([{"children":[1],"translation":[10,0,0]},)"
                 R"({"mesh":0,"rotation":[0,0,0.70710678,0.70710678],"scale":[2,2,2]}])";
    const Mesh mesh = loadMesh(writeGltf(dir, "xf.gltf", spec));
    ASSERT_EQ(mesh.vertices.size(), 3u);
    const glm::vec3 expected[3] = {{10, 0, 0}, {10, 2, 0}, {8, 0, 0}};
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(glm::length(mesh.vertices[size_t(i)].posObject - expected[i]), 0.0f, 1e-5f)
            << i;
    EXPECT_NEAR(mesh.vertices[0].normalObject.z, 1.0f, 1e-6f);
    // The tangent follows the rotation: +u was +X, now +Y.
    EXPECT_NEAR(mesh.vertices[0].tangentObject.y, 1.0f, 1e-5f);
    EXPECT_NEAR(mesh.boundsMin.x, 8.0f, 1e-5f);
    EXPECT_NEAR(mesh.boundsMax.y, 2.0f, 1e-5f);
}

TEST(GltfLoader, MirroringTransformFlipsWindingAndHandedness) {
    const fs::path dir = dermis::test::scratchDir("GltfMirror");
    GltfSpec spec;
    spec.nodes = R"([{"mesh":0,"scale":[-1,1,1]}])";
    spec.tangents = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
    const Mesh mesh = loadMesh(writeGltf(dir, "mirror.gltf", spec));
    EXPECT_GT(windingAgreement(mesh, 0), 0.0f) << "front faces still face the normal";
    EXPECT_NEAR(mesh.vertices[0].normalObject.z, 1.0f, 1e-6f);
    EXPECT_NEAR(mesh.vertices[0].tangentObject.x, -1.0f, 1e-6f);
    EXPECT_EQ(mesh.vertices[0].tangentObject.w, -1.0f);
    // Generated tangents on the mirrored triangle agree with the transformed given ones.
    Mesh generated = mesh;
    asset::computeTangents(generated);
    EXPECT_NEAR(generated.vertices[0].tangentObject.x, -1.0f, 1e-5f);
    EXPECT_EQ(generated.vertices[0].tangentObject.w, -1.0f);
}

TEST(GltfLoader, GivenTangentsAreKept) {
    const fs::path dir = dermis::test::scratchDir("GltfTangents");
    GltfSpec spec;
    spec.tangents = {0, 1, 0, -1, 0, 1, 0, -1, 0, 1, 0, -1};  // deliberately not the UV ones
    const Mesh mesh = loadMesh(writeGltf(dir, "tangents.gltf", spec));
    for (const Vertex& v : mesh.vertices) EXPECT_EQ(v.tangentObject, glm::vec4(0, 1, 0, -1));
}

TEST(GltfLoader, SkinnedMeshTakesItsBindPose) {
    const fs::path dir = dermis::test::scratchDir("GltfSkin");
    GltfSpec spec;
    spec.nodes = R"([{"mesh":0,"skin":0,"translation":[5,0,0]},{"name":"joint"}])";
    spec.extra = R"(,"skins":[{"joints":[1]}])";
    const Mesh mesh = loadMesh(writeGltf(dir, "skin.gltf", spec));
    EXPECT_EQ(mesh.boundsMin, glm::vec3(0, 0, 0)) << "a skinned mesh's node transform is ignored";
}

TEST(GltfLoader, BadDataIsAnError) {
    const fs::path dir = dermis::test::scratchDir("GltfBadData");
    {
        GltfSpec spec;
        spec.indices = {0, 1, 7};
        const fs::path file = writeGltf(dir, "index.gltf", spec);
        const std::string m = thrownMessage([&] { loadMesh(file); });
        EXPECT_NE(m.find(file.string() + ": "), std::string::npos) << m;
        EXPECT_NE(m.find("out of range"), std::string::npos) << m;
    }
    {
        GltfSpec spec;
        spec.positionCountOverride = 1000;  // reads past the end of its buffer view
        const fs::path file = writeGltf(dir, "overrun.gltf", spec);
        const std::string m = thrownMessage([&] { loadMesh(file); });
        EXPECT_NE(m.find(file.string() + ": "), std::string::npos) << m;
    }
    {
        GltfSpec spec;
        spec.positions[4] = std::numeric_limits<float>::quiet_NaN();
        const fs::path file = writeGltf(dir, "nan.gltf", spec);
        EXPECT_NE(thrownMessage([&] { loadMesh(file); }).find("NaN"), std::string::npos);
        spec.positions[4] = 0;
        spec.uvs[1] = std::numeric_limits<float>::infinity();
        EXPECT_NE(thrownMessage([&] { loadMesh(writeGltf(dir, "inf.gltf", spec)); }).find("UV"),
                  std::string::npos);
    }
    {
        GltfSpec spec;
        spec.nodes = R"([{"children":[1]},{"mesh":0,"children":[0]}])";  // a cycle
        const fs::path file = writeGltf(dir, "cycle.gltf", spec);
        EXPECT_NE(thrownMessage([&] { loadMesh(file); }).find(file.string()), std::string::npos);
    }
    {
        GltfSpec spec;
        spec.indices = {};  // no triangles at all
        spec.positions = {};
        spec.normals = {};
        spec.uvs = {};
        const fs::path file = writeGltf(dir, "empty.gltf", spec);
        EXPECT_NE(thrownMessage([&] { loadMesh(file); }).find(file.string()), std::string::npos);
    }
    {
        GltfSpec spec;
        spec.bufferUri = "missing.bin";
        const fs::path file = writeGltf(dir, "external.gltf", spec);
        const std::string m = thrownMessage([&] { loadMesh(file); });
        EXPECT_NE(m.find(file.string() + ": cannot parse glTF"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
    }
    EXPECT_NE(
        thrownMessage([&] { loadMesh(dir / "absent.glb"); }).find("absent.glb: file not found"),
        std::string::npos);
    writeText(dir / "mesh.fbx", "x");
    EXPECT_NE(thrownMessage([&] { loadMesh(dir / "mesh.fbx"); }).find("unsupported"),
              std::string::npos);
}

TEST(GltfLoader, TruncatedFilesAreErrors) {
    const fs::path dir = dermis::test::scratchDir("GltfTruncated");
    GltfSpec spec;
    const std::string text = spec.json(false);
    for (size_t length :
         {size_t(0), size_t(1), text.size() / 3, text.size() / 2, text.size() - 1}) {
        writeText(dir / "cut.gltf", text.substr(0, length));
        const std::string m = thrownMessage([&] { loadMesh(dir / "cut.gltf"); });
        EXPECT_NE(m.find("cut.gltf: cannot parse glTF"), std::string::npos) << length << ": " << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
    }
    const std::vector<uint8_t> glb = spec.glb();
    for (size_t length :
         {size_t(4), size_t(12), size_t(30), glb.size() / 2, glb.size() - 8, glb.size() - 1}) {
        writeBytes(dir / "cut.glb", glb, length);
        const std::string m = thrownMessage([&] { loadMesh(dir / "cut.glb"); });
        EXPECT_NE(m.find("cut.glb: "), std::string::npos)
            << length << " of " << glb.size() << ": '" << m << "'";
        EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
    }
}

// ---- OBJ --------------------------------------------------------------------------

TEST(ObjLoader, QuadIsTriangulatedAndVIsFlipped) {
    const fs::path dir = dermis::test::scratchDir("ObjQuad");
    // A unit quad in XY facing +Z; OBJ's vt has v up (v = 0 at the bottom, y = 0).
    writeText(dir / "quad.obj",
              "# quad\nmtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n");
    const Mesh mesh = loadMesh(dir / "quad.obj");
    EXPECT_EQ(mesh.name, "quad.obj");
    ASSERT_EQ(mesh.vertices.size(), 4u);
    ASSERT_EQ(mesh.indices.size(), 6u);
    for (const Vertex& v : mesh.vertices) {
        // After the flip the UVs follow glTF: v = 0 at the top (y = 1).
        EXPECT_FLOAT_EQ(v.uv.x, v.posObject.x);
        EXPECT_FLOAT_EQ(v.uv.y, 1.0f - v.posObject.y);
        // And so the tangent frame matches the plane's: +X, w = +1.
        EXPECT_NEAR(v.tangentObject.x, 1.0f, 1e-5f);
        EXPECT_EQ(v.tangentObject.w, 1.0f);
    }
    EXPECT_GT(windingAgreement(mesh, 0), 0.0f);
    EXPECT_GT(windingAgreement(mesh, 1), 0.0f);
    EXPECT_EQ(mesh.boundsMax, glm::vec3(1, 1, 0));
}

TEST(ObjLoader, CornersAreDedupedByIndexTriple) {
    const fs::path dir = dermis::test::scratchDir("ObjDedup");
    const std::string header =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\nvn 0 0 "
        "1\n";
    writeText(dir / "shared.obj", header + "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n");
    EXPECT_EQ(loadMesh(dir / "shared.obj").vertices.size(), 4u);
    // Same position, different vt (a UV seam): two vertices.
    writeText(dir / "seam.obj", header + "f 1/1/1 2/2/1 3/3/1\nf 1/5/1 3/3/1 4/4/1\n");
    EXPECT_EQ(loadMesh(dir / "seam.obj").vertices.size(), 5u);
}

TEST(ObjLoader, MissingUvsOrNormalsAreErrors) {
    const fs::path dir = dermis::test::scratchDir("ObjMissing");
    writeText(dir / "nouv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
    EXPECT_EQ(thrownMessage([&] { loadMesh(dir / "nouv.obj"); }),
              (dir / "nouv.obj").string() +
                  ": mesh has no TEXCOORD_0 / vt; texture-space diffusion needs UVs");
    writeText(dir / "nonormal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n");
    EXPECT_NE(
        thrownMessage([&] { loadMesh(dir / "nonormal.obj"); }).find("mesh has no NORMAL / vn"),
        std::string::npos);
    // vt present in the file but one face has none.
    writeText(
        dir / "partial.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\nf 1//1 2//1 3//1\n");
    EXPECT_NE(thrownMessage([&] { loadMesh(dir / "partial.obj"); }).find("TEXCOORD_0 / vt"),
              std::string::npos);
}

TEST(ObjLoader, BadFilesAreErrors) {
    const fs::path dir = dermis::test::scratchDir("ObjBad");
    writeText(dir / "range.obj",
              "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 9/1/1\n");
    EXPECT_NE(
        thrownMessage([&] { loadMesh(dir / "range.obj"); }).find((dir / "range.obj").string()),
        std::string::npos);
    writeText(dir / "empty.obj", "");
    EXPECT_NE(thrownMessage([&] { loadMesh(dir / "empty.obj"); }).find("no triangles"),
              std::string::npos);
    writeText(dir / "points.obj", "v 0 0 0\nv 1 0 0\nvt 0 0\nvn 0 0 1\n");
    EXPECT_NE(thrownMessage([&] { loadMesh(dir / "points.obj"); }).find("no triangles"),
              std::string::npos);
    writeText(dir / "inf.obj",
              "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
              "f 1/1/1 2/2/1 3/3/1\n");
    EXPECT_NE(thrownMessage([&] { loadMesh(dir / "inf.obj"); }).find("Inf"), std::string::npos);
    // A zero normal is repaired from the face, not an error.
    writeText(dir / "zero.obj",
              "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 0\n"
              "f 1/1/1 2/2/1 3/3/1\n");
    const Mesh repaired = loadMesh(dir / "zero.obj");
    EXPECT_NEAR(repaired.vertices[0].normalObject.z, 1.0f, 1e-6f);
}

// ---- demo assets (skipped without DERMIS_ASSET_PATH) ---------------------------------

TEST(DemoAssets, LeePerrySmithHead) {
    const auto assets = dermis::test::findAssetDir("lee-perry-smith/LeePerrySmith.glb");
    if (!assets) GTEST_SKIP() << "demo assets not found (set DERMIS_ASSET_PATH)";
    const auto start = std::chrono::steady_clock::now();
    const Mesh head = loadMesh(*assets / "lee-perry-smith/LeePerrySmith.glb");
    std::printf("[ timing ] LeePerrySmith.glb loaded in %.1f ms\n", millisecondsSince(start));
    EXPECT_EQ(head.vertices.size(), 9279u);
    EXPECT_EQ(head.indices.size(), 17684u * 3u);
    // README §Credits: about 8.6 x 7.9 x 5.2 scene units.
    const glm::vec3 extent = head.boundsMax - head.boundsMin;
    EXPECT_NEAR(extent.x, 8.6f, 0.2f);
    EXPECT_NEAR(extent.y, 7.9f, 0.2f);
    EXPECT_NEAR(extent.z, 5.2f, 0.2f);
    expectValidTangentFrames(head);
    size_t facing = 0;
    for (size_t t = 0; t < head.indices.size() / 3; ++t) facing += windingAgreement(head, t) > 0.0f;
    EXPECT_GT(facing, head.indices.size() / 3 * 95 / 100) << "counter-clockwise front faces";
}

TEST(DemoAssets, OgreObj) {
    const auto assets = dermis::test::findAssetDir("ogre/bs_rest.obj");
    if (!assets) GTEST_SKIP() << "demo assets not found (set DERMIS_ASSET_PATH)";
    const auto start = std::chrono::steady_clock::now();
    const Mesh ogre = loadMesh(*assets / "ogre/bs_rest.obj");
    std::printf("[ timing ] bs_rest.obj loaded in %.1f ms\n", millisecondsSince(start));
    EXPECT_EQ(ogre.vertices.size(), 19985u);
    EXPECT_EQ(ogre.indices.size(), 39856u * 3u);
    for (const Vertex& v : ogre.vertices) {
        ASSERT_GE(v.uv.x, 0.0f);
        ASSERT_LE(v.uv.x, 1.0f);
        ASSERT_GE(v.uv.y, 0.0f);
        ASSERT_LE(v.uv.y, 1.0f);
    }
    expectValidTangentFrames(ogre);
}

TEST(DemoAssets, SkinnedHands) {
    const auto assets = dermis::test::findAssetDir("generic-hand/left.glb");
    if (!assets) GTEST_SKIP() << "demo assets not found (set DERMIS_ASSET_PATH)";
    for (const char* name : {"generic-hand/left.glb", "generic-hand/right.glb"}) {
        const Mesh hand = loadMesh(*assets / name);
        EXPECT_EQ(hand.vertices.size(), 1360u) << name;
        EXPECT_EQ(hand.indices.size(), 2314u * 3u) << name;
        const glm::vec3 extent = hand.boundsMax - hand.boundsMin;
        EXPECT_LT(std::max({extent.x, extent.y, extent.z}), 0.5f) << "a hand in metres";
        EXPECT_GT(std::max({extent.x, extent.y, extent.z}), 0.1f) << "a hand in metres";
    }
}

TEST(DemoAssets, SuzanneTangentsAgreeInDirection) {
    // Suzanne ships tangents; the generated ones must point the same way. Their sign
    // differs everywhere, and that is the file's quirk, not ours: every Suzanne triangle
    // has a mirrored UV chart in glTF's v-down convention, yet the file says w = +1
    // throughout. Its tangents are not MikkTSpace's (all three corners of 3934 of its
    // 3936 triangles share one tangent: a per-face frame, MikkTSpaceTest.cpp) and were
    // computed on the v-down UVs as stored, which flips w against the glTF convention
    // (green = toward the image's top row; see KhronosGroup/glTF-Sample-Models#174).
    // Suzanne has no normal map, so nobody sees it. The loader keeps given tangents.
    const auto assets = dermis::test::findAssetDir("suzanne/Suzanne.gltf");
    if (!assets) GTEST_SKIP() << "demo assets not found (set DERMIS_ASSET_PATH)";
    const Mesh given = loadMesh(*assets / "suzanne/Suzanne.gltf");
    EXPECT_EQ(given.vertices.size(), 11808u);
    EXPECT_EQ(given.indices.size(), 3936u * 3u);
    Mesh generated = given;
    asset::computeTangents(generated);
    size_t sameDirection = 0, givenPositive = 0, generatedNegative = 0, mirroredUv = 0;
    for (size_t i = 0; i < given.vertices.size(); ++i) {
        sameDirection += glm::dot(glm::vec3(given.vertices[i].tangentObject),
                                  glm::vec3(generated.vertices[i].tangentObject)) > 0.9f;
        givenPositive += given.vertices[i].tangentObject.w > 0.0f;
        generatedNegative += generated.vertices[i].tangentObject.w < 0.0f;
    }
    for (size_t t = 0; t < given.indices.size() / 3; ++t) {
        const glm::vec2 a = given.vertices[given.indices[3 * t]].uv;
        const glm::vec2 b = given.vertices[given.indices[3 * t + 1]].uv;
        const glm::vec2 c = given.vertices[given.indices[3 * t + 2]].uv;
        // A front face that is counter-clockwise in (u, −v), as on makePlane, has
        // negative area in (u, v); positive area means a mirrored chart.
        const float uvArea = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        mirroredUv += uvArea * (windingAgreement(given, t) > 0.0f ? 1.0f : -1.0f) > 0.0f;
    }
    const size_t n = given.vertices.size();
    EXPECT_GT(sameDirection, n * 95 / 100);
    EXPECT_EQ(mirroredUv, given.indices.size() / 3);
    EXPECT_EQ(givenPositive, n);
    EXPECT_GT(generatedNegative, n * 99 / 100) << "mirrored charts get w = -1";
}

TEST(DemoAssets, SpotHasNoNormals) {
    // Spot (spot_triangulated.obj) ships without vn: an Error that says so, by policy.
    const auto assets = dermis::test::findAssetDir("spot/spot_triangulated.obj");
    if (!assets) GTEST_SKIP() << "demo assets not found (set DERMIS_ASSET_PATH)";
    EXPECT_NE(thrownMessage([&] {
                  loadMesh(*assets / "spot/spot_triangulated.obj");
              }).find("spot_triangulated.obj: mesh has no NORMAL / vn"),
              std::string::npos);
}
