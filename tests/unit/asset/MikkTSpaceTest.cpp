#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "dermis/asset/MikkTSpace.h"
#include "dermis/asset/ProceduralMesh.h"
#include "dermis/io/mesh/MeshLoader.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::io;
namespace fs = std::filesystem;

using dermis::test::base64;
using dermis::test::thrownMessage;
using dermis::test::writeText;

namespace {

void clearTangents(Mesh& mesh) {
    for (Vertex& v : mesh.vertices) v.tangentObject = glm::vec4(0.0f);
}

glm::vec3 bitangentOf(const Vertex& v) {
    return glm::cross(v.normalObject, glm::vec3(v.tangentObject)) * v.tangentObject.w;
}

// Two unit quads facing +Z that share the edge x = 0; the right one has u mirrored, so
// the shared column has one UV (u = 1) and belongs to both charts, as on a face whose
// halves share one half of the texture. v = 0 on the top row (glTF).
//   0 --- 1 --- 2     y = +1, v = 0      u: 0   1   0
//   |  L  |  R  |
//   3 --- 4 --- 5     y = −1, v = 1
Mesh mirroredQuads(float xOffset = 0.0f) {
    Mesh mesh;
    mesh.name = "mirrored";
    for (int row = 0; row < 2; ++row) {
        for (int col = 0; col < 3; ++col) {
            Vertex v;
            v.posObject = {float(col - 1) + xOffset, row == 0 ? 1.0f : -1.0f, 0.0f};
            v.normalObject = {0, 0, 1};
            v.uv = {col == 1 ? 1.0f : 0.0f, float(row)};
            mesh.vertices.push_back(v);
        }
    }
    // Counter-clockwise seen from +Z.
    mesh.indices = {0, 3, 4, 0, 4, 1, 1, 4, 5, 1, 5, 2};
    return mesh;
}

void expectUnitAndPerpendicular(const Mesh& mesh) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        ASSERT_NEAR(glm::length(glm::vec3(v.tangentObject)), 1.0f, 1e-5f) << "vertex " << i;
        ASSERT_NEAR(glm::dot(glm::vec3(v.tangentObject), v.normalObject), 0.0f, 1e-5f)
            << "vertex " << i;
        ASSERT_TRUE(v.tangentObject.w == 1.0f || v.tangentObject.w == -1.0f) << "vertex " << i;
    }
}

// The same triangles with every corner its own vertex (a triangle soup, as exporters
// that write per-corner data produce).
Mesh unwelded(const Mesh& mesh) {
    Mesh soup;
    soup.name = mesh.name;
    for (const uint32_t index : mesh.indices) {
        soup.indices.push_back(uint32_t(soup.vertices.size()));
        soup.vertices.push_back(mesh.vertices[index]);
    }
    return soup;
}

// A .gltf with one mesh whose primitives are `parts`, each given TANGENT if `tangents`
// is set for it (one vec4 for all its vertices).
struct GltfPart {
    Mesh mesh;
    std::optional<glm::vec4> tangent;
};
void writeGltf(const fs::path& file, const std::vector<GltfPart>& parts) {
    std::vector<uint8_t> bin;
    std::string views, accessors, primitives;
    int index = 0;
    auto add = [&](const std::vector<float>& values, const char* type, int componentType,
                   size_t count) {
        const size_t offset = bin.size();
        bin.resize(offset + values.size() * 4);
        std::memcpy(bin.data() + offset, values.data(), values.size() * 4);
        views += fmt::format(R"({}{{"buffer":0,"byteOffset":{},"byteLength":{}}})",
                             index ? "," : "", offset, values.size() * 4);
        accessors +=
            fmt::format(R"({}{{"bufferView":{},"componentType":{},"count":{},"type":"{}"}})",
                        index ? "," : "", index, componentType, count, type);
        return index++;
    };
    for (const GltfPart& part : parts) {
        std::vector<float> pos, nrm, uv, tan, idx;
        for (const Vertex& v : part.mesh.vertices) {
            pos.insert(pos.end(), {v.posObject.x, v.posObject.y, v.posObject.z});
            nrm.insert(nrm.end(), {v.normalObject.x, v.normalObject.y, v.normalObject.z});
            uv.insert(uv.end(), {v.uv.x, v.uv.y});
            if (part.tangent)
                tan.insert(tan.end(),
                           {part.tangent->x, part.tangent->y, part.tangent->z, part.tangent->w});
        }
        std::vector<float> indexBits(part.mesh.indices.size());
        std::memcpy(indexBits.data(), part.mesh.indices.data(), indexBits.size() * 4);
        const size_t n = part.mesh.vertices.size();
        std::string attributes =
            fmt::format(R"("POSITION":{},"NORMAL":{},"TEXCOORD_0":{})", add(pos, "VEC3", 5126, n),
                        add(nrm, "VEC3", 5126, n), add(uv, "VEC2", 5126, n));
        if (part.tangent) attributes += fmt::format(R"(,"TANGENT":{})", add(tan, "VEC4", 5126, n));
        const int indices = add(indexBits, "SCALAR", 5125, part.mesh.indices.size());
        primitives += fmt::format(R"({}{{"attributes":{{{}}},"indices":{}}})",
                                  primitives.empty() ? "" : ",", attributes, indices);
    }
    std::ofstream(file, std::ios::binary) << fmt::format(
        R"({{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],)"
        R"("nodes":[{{"mesh":0}}],"meshes":[{{"primitives":[{}]}}],"accessors":[{}],)"
        R"("bufferViews":[{}],"buffers":[{{"byteLength":{},)"
        R"("uri":"data:application/octet-stream;base64,{}"}}]}})",
        primitives, accessors, views, bin.size(), base64(bin));
}

}  // namespace

TEST(MikkTSpace, FlatQuadGridTangentIsExactlyPlusU) {
    // Power-of-two sizes keep every position and UV exact, so the frame is exact too.
    Mesh plane = asset::makePlane(2.0f, 4.0f, 4, 8);
    const size_t count = plane.vertices.size();
    clearTangents(plane);
    const std::vector<uint32_t> source = asset::computeMikkTSpaceTangents(plane);
    ASSERT_EQ(plane.vertices.size(), count) << "nothing to split on one chart";
    for (uint32_t i = 0; i < count; ++i) {
        EXPECT_EQ(source[i], i);
        const Vertex& v = plane.vertices[i];
        EXPECT_NEAR(v.tangentObject.x, 1.0f, 1e-6f) << "vertex " << i;
        EXPECT_EQ(v.tangentObject.y, 0.0f) << "vertex " << i;
        EXPECT_EQ(v.tangentObject.z, 0.0f) << "vertex " << i;
        EXPECT_EQ(v.tangentObject.w, 1.0f) << "vertex " << i;
        // The loaders' convention: the bitangent points to +Y, toward v = 0.
        EXPECT_NEAR(bitangentOf(v).y, 1.0f, 1e-6f) << "vertex " << i;
    }
}

TEST(MikkTSpace, MirroredUvsSplitTheSharedVertices) {
    Mesh mesh = mirroredQuads();
    const std::vector<uint32_t> source = asset::computeMikkTSpaceTangents(mesh);
    // Vertices 1 and 4 (the shared column) are split: one copy per side.
    ASSERT_EQ(mesh.vertices.size(), 8u);
    ASSERT_EQ(source.size(), 8u);
    EXPECT_EQ(source[6], 1u);
    EXPECT_EQ(source[7], 4u);
    for (uint32_t i = 0; i < 8; ++i) {
        EXPECT_EQ(mesh.vertices[i].posObject, mesh.vertices[source[i]].posObject);
        EXPECT_EQ(mesh.vertices[i].uv, mesh.vertices[source[i]].uv);
    }
    std::map<uint32_t, int> sideOfVertex;  // −1 left, +1 right
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        const bool right = t >= 2;  // the triangle order is kept
        for (size_t c = 0; c < 3; ++c) {
            const uint32_t index = mesh.indices[3 * t + c];
            const Vertex& v = mesh.vertices[index];
            // +u runs along +X on the left, along −X on the right.
            const glm::vec4 expected = right ? glm::vec4(-1, 0, 0, -1) : glm::vec4(1, 0, 0, 1);
            EXPECT_NEAR(glm::length(glm::vec3(v.tangentObject) - glm::vec3(expected)), 0.0f, 1e-6f)
                << "triangle " << t << " corner " << c;
            EXPECT_EQ(v.tangentObject.w, expected.w) << "triangle " << t << " corner " << c;
            // Either way the bitangent points toward v = 0 (+Y).
            EXPECT_NEAR(bitangentOf(v).y, 1.0f, 1e-6f);
            const auto [it, inserted] = sideOfVertex.try_emplace(index, right ? 1 : -1);
            EXPECT_EQ(it->second, right ? 1 : -1) << "vertex " << index << " used by both sides";
        }
    }
    // The loaders split too (OBJ dedups the shared column into one vertex first).
    const fs::path dir = dermis::test::scratchDir("MikkTSpaceMirroredObj");
    std::ofstream(dir / "mirrored.obj")
        << "v -1 1 0\nv 0 1 0\nv 1 1 0\nv -1 -1 0\nv 0 -1 0\nv 1 -1 0\n"
           "vt 0 1\nvt 1 1\nvt 0 0\nvt 1 0\nvn 0 0 1\n"
           "f 1/1/1 4/3/1 5/4/1 2/2/1\nf 2/2/1 5/4/1 6/3/1 3/1/1\n";
    const Mesh obj = loadMesh(dir / "mirrored.obj");
    EXPECT_EQ(obj.vertices.size(), 8u);
    expectUnitAndPerpendicular(obj);
    for (size_t t = 0; t < obj.indices.size() / 3; ++t) {
        const glm::vec3 centroid = (obj.vertices[obj.indices[3 * t]].posObject +
                                    obj.vertices[obj.indices[3 * t + 1]].posObject +
                                    obj.vertices[obj.indices[3 * t + 2]].posObject) /
                                   3.0f;
        for (size_t c = 0; c < 3; ++c)
            EXPECT_EQ(obj.vertices[obj.indices[3 * t + c]].tangentObject.w,
                      centroid.x < 0.0f ? 1.0f : -1.0f);
    }
}

TEST(MikkTSpace, GltfCopiesKeepGivenTangentsAndGeneratedOnesSplit) {
    // One primitive with TANGENT, one mirrored without: the loader generates for the
    // second, splits its shared column, and keeps the first's tangents as given.
    const fs::path dir = dermis::test::scratchDir("MikkTSpaceGltf");
    Mesh given = mirroredQuads(10.0f);
    const glm::vec4 odd(0, 1, 0, -1);  // deliberately not the UV frame
    writeGltf(dir / "mixed.gltf", {{given, odd}, {mirroredQuads(), std::nullopt}});
    const Mesh mesh = loadMesh(dir / "mixed.gltf");
    ASSERT_EQ(mesh.vertices.size(), 6u + 8u);
    expectUnitAndPerpendicular(mesh);
    size_t keptGiven = 0, left = 0, right = 0;
    for (const Vertex& v : mesh.vertices) {
        if (v.posObject.x > 5.0f) {
            keptGiven += v.tangentObject == odd;
        } else {
            left += v.tangentObject == glm::vec4(1, 0, 0, 1);
            right += v.tangentObject == glm::vec4(-1, 0, 0, -1);
        }
    }
    EXPECT_EQ(keptGiven, 6u);
    EXPECT_EQ(left, 4u);
    EXPECT_EQ(right, 4u);
}

TEST(MikkTSpace, SphereTangentsAreUnitPerpendicularAndFollowU) {
    const Mesh analytic = asset::makeSphere(1.5f, 24, 12);
    Mesh sphere = analytic;
    clearTangents(sphere);
    asset::computeMikkTSpaceTangents(sphere);
    ASSERT_EQ(sphere.vertices.size(), analytic.vertices.size()) << "one chart: no splits";
    expectUnitAndPerpendicular(sphere);
    for (size_t i = 0; i < sphere.vertices.size(); ++i) {
        EXPECT_EQ(sphere.vertices[i].tangentObject.w, 1.0f) << "vertex " << i;
        if (std::abs(sphere.vertices[i].normalObject.y) > 0.99f) continue;  // pole fans
        // On the seam (u = 0 or 1) the triangles lie on one side only, so the chords
        // there lean by half a segment (7.5°) from the analytic dP/du.
        const bool seam = sphere.vertices[i].uv.x == 0.0f || sphere.vertices[i].uv.x == 1.0f;
        EXPECT_GT(glm::dot(glm::vec3(sphere.vertices[i].tangentObject),
                           glm::vec3(analytic.vertices[i].tangentObject)),
                  seam ? 0.99f : 0.9999f)
            << "vertex " << i;
    }
}

TEST(MikkTSpace, CornerAngleWeightingMatchesAHandComputation) {
    // A coarse sphere with one UV nudged, so the six triangles around vertex `centre`
    // have different tangents and unequal corner angles.
    const int segments = 8, rings = 6, stride = segments + 1;
    Mesh sphere = asset::makeSphere(1.0f, segments, rings);
    const uint32_t centre = uint32_t(2 * stride + 3);
    sphere.vertices[centre + 1].uv += glm::vec2(0.02f, 0.05f);
    asset::computeMikkTSpaceTangents(sphere);

    // By hand, in double: each triangle at `centre` gives dP/du, projected onto the
    // tangent plane and normalised, weighted by its corner angle in that plane.
    const glm::dvec3 n(sphere.vertices[centre].normalObject);
    auto inPlane = [&](glm::dvec3 v) { return glm::normalize(v - n * glm::dot(n, v)); };
    glm::dvec3 weighted(0.0), unweighted(0.0);
    std::vector<double> angles;
    for (size_t t = 0; t < sphere.indices.size() / 3; ++t) {
        int c = -1;
        for (int k = 0; k < 3; ++k)
            if (sphere.indices[3 * t + size_t(k)] == centre) c = k;
        if (c < 0) continue;
        const Vertex& a = sphere.vertices[sphere.indices[3 * t + size_t(c)]];
        const Vertex& b = sphere.vertices[sphere.indices[3 * t + size_t(c + 1) % 3]];
        const Vertex& d = sphere.vertices[sphere.indices[3 * t + size_t(c + 2) % 3]];
        const glm::dvec3 e1 = glm::dvec3(b.posObject) - glm::dvec3(a.posObject);
        const glm::dvec3 e2 = glm::dvec3(d.posObject) - glm::dvec3(a.posObject);
        const glm::dvec2 s1 = glm::dvec2(b.uv) - glm::dvec2(a.uv);
        const glm::dvec2 s2 = glm::dvec2(d.uv) - glm::dvec2(a.uv);
        const glm::dvec3 dPdu = (e1 * s2.y - e2 * s1.y) / (s1.x * s2.y - s2.x * s1.y);
        const double angle = std::acos(glm::dot(inPlane(e1), inPlane(e2)));
        angles.push_back(angle);
        weighted += angle * inPlane(dPdu);
        unweighted += inPlane(dPdu);
    }
    ASSERT_EQ(angles.size(), 6u);
    EXPECT_GT(*std::max_element(angles.begin(), angles.end()) -
                  *std::min_element(angles.begin(), angles.end()),
              0.3)
        << "corner angles differ";
    const glm::dvec3 expected = glm::normalize(weighted);
    const glm::dvec3 got(sphere.vertices[centre].tangentObject);
    EXPECT_LT(glm::length(got - expected), 1e-5);
    EXPECT_EQ(sphere.vertices[centre].tangentObject.w, 1.0f);
    // Equal weights would give a visibly different frame: the weighting is what is tested.
    EXPECT_GT(glm::length(glm::normalize(unweighted) - expected), 1e-3);
}

TEST(MikkTSpace, DegenerateTrianglesTakeTheirNeighboursFrame) {
    // makePlane(2 × 1): triangles (0 3 4) (0 4 1) (1 4 5) (1 5 2). Moving vertex 1's UV
    // onto the segment from vertex 0's to vertex 4's leaves (0 4 1) with zero UV area.
    Mesh plane = asset::makePlane(2.0f, 1.0f, 2, 1);
    plane.vertices[1].uv = (plane.vertices[0].uv + plane.vertices[4].uv) * 0.5f;
    // And a triangle with two corners at one position.
    plane.indices.insert(plane.indices.end(), {5, 2, 2});
    const size_t count = plane.vertices.size();
    clearTangents(plane);
    asset::computeMikkTSpaceTangents(plane);
    ASSERT_EQ(plane.vertices.size(), count) << "degenerate triangles join, they do not split";
    expectUnitAndPerpendicular(plane);
    // Vertex 0's only proper triangle is (0 3 4): u along +X there.
    EXPECT_NEAR(glm::length(glm::vec3(plane.vertices[0].tangentObject) - glm::vec3(1, 0, 0)), 0.0f,
                1e-6f);
    for (const Vertex& v : plane.vertices) EXPECT_EQ(v.tangentObject.w, 1.0f);
}

TEST(MikkTSpace, TriangleSoupGetsTheFramesOfItsIndexedMesh) {
    // Corners are one vertex by value (position, normal, UV), not by index: an exporter
    // that writes every corner separately must get the same tangents.
    Mesh indexed = asset::makeSphere(1.0f, 12, 7);
    indexed.vertices[20].uv += glm::vec2(0.01f, -0.02f);
    Mesh soup = unwelded(indexed);
    asset::computeMikkTSpaceTangents(indexed);
    asset::computeMikkTSpaceTangents(soup);
    ASSERT_EQ(soup.indices.size(), indexed.indices.size());
    for (size_t k = 0; k < soup.indices.size(); ++k)
        ASSERT_EQ(soup.vertices[soup.indices[k]].tangentObject,
                  indexed.vertices[indexed.indices[k]].tangentObject)
            << "corner " << k;
}

TEST(MikkTSpace, SuzanneShipsPerTriangleTangentsNotMikkTSpace) {
    // The only demo asset with TANGENT, and no MikkTSpace reference: its exporter (VKTS)
    // wrote one tangent per triangle, so the corners of one vertex (Suzanne is a triangle
    // soup: one vertex by position, normal and UV) disagree, where MikkTSpace gives them
    // one frame. This checks both, and prints how far apart the two are.
    const auto assets = dermis::test::findAssetDir("suzanne/Suzanne.gltf");
    if (!assets) GTEST_SKIP() << "demo assets not found (set DERMIS_ASSET_PATH)";
    const Mesh given = loadMesh(*assets / "suzanne/Suzanne.gltf");
    Mesh generated = given;
    asset::computeMikkTSpaceTangents(generated);
    ASSERT_EQ(generated.vertices.size(), given.vertices.size());

    // Corners within 1° of the first corner of their vertex, in the file and here.
    const float cos1Degree = float(std::cos(3.14159265 / 180.0));
    using Key = std::tuple<float, float, float, float, float, float, float, float>;
    std::map<Key, size_t> firstCorner;
    size_t givenShared = 0, generatedShared = 0, within1Degree = 0, oppositeSign = 0;
    auto close = [&](const glm::vec4& a, const glm::vec4& b) {
        return a.w == b.w && glm::dot(glm::vec3(a), glm::vec3(b)) > cos1Degree;
    };
    for (size_t i = 0; i < generated.vertices.size(); ++i) {
        const Vertex& v = generated.vertices[i];
        const Key key{v.posObject.x,    v.posObject.y,    v.posObject.z, v.normalObject.x,
                      v.normalObject.y, v.normalObject.z, v.uv.x,        v.uv.y};
        const size_t first = firstCorner.try_emplace(key, i).first->second;
        givenShared += close(given.vertices[first].tangentObject, given.vertices[i].tangentObject);
        generatedShared += generated.vertices[first].tangentObject == v.tangentObject;
        within1Degree += glm::dot(glm::vec3(v.tangentObject),
                                  glm::vec3(given.vertices[i].tangentObject)) > cos1Degree;
        oppositeSign += v.tangentObject.w == -given.vertices[i].tangentObject.w;
    }
    const size_t n = generated.vertices.size();
    EXPECT_EQ(generatedShared, n);
    EXPECT_LT(givenShared, n / 2) << "the file's tangents are per triangle";
    std::printf(
        "[ suzanne  ] %zu corners, %zu vertices; one frame per vertex: file %.1f%%, here "
        "%.1f%%; here vs file: %.1f%% within 1 degree, %.1f%% opposite w\n",
        n, firstCorner.size(), 100.0 * double(givenShared) / double(n),
        100.0 * double(generatedShared) / double(n), 100.0 * double(within1Degree) / double(n),
        100.0 * double(oppositeSign) / double(n));
}
