#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "dermis/asset/ProceduralMesh.h"
#include "dermis/bake/AoBaker.h"
#include "dermis/base/Error.h"
#include "dermis/io/mesh/MeshLoader.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::bake;

using dermis::test::base64;
using dermis::test::thrownMessage;
using dermis::test::writeText;

namespace {

// Appends the quad a b c d (counter-clockwise seen from the side its normal faces) with
// the given UVs; a UV of all zeros makes it an occluder that owns no texels.
void addQuad(Mesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 normal,
             glm::vec2 uvA = {}, glm::vec2 uvB = {}, glm::vec2 uvC = {}, glm::vec2 uvD = {}) {
    const auto base = uint32_t(mesh.vertices.size());
    const glm::vec3 corners[4] = {a, b, c, d};
    const glm::vec2 uvs[4] = {uvA, uvB, uvC, uvD};
    for (int k = 0; k < 4; ++k) {
        Vertex v;
        v.posObject = corners[k];
        v.normalObject = normal;
        v.uv = uvs[k];
        mesh.vertices.push_back(v);
    }
    for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + k);
}

// A floor [−1, 1]² at z = 0 facing +z, UV-mapped with u from x over [uMin, uMax] and v from
// y (v = 0 at y = +1, glTF's top row). Only the floor owns texels.
void addFloor(Mesh& mesh, float uMax = 1.0f) {
    addQuad(mesh, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1}, {0, 1}, {uMax, 1},
            {uMax, 0}, {0, 0});
}

// The open-top box: the floor plus four inward-facing walls of height `h`, side 2.
Mesh openTopBox(float h, float uMax = 1.0f) {
    Mesh mesh;
    mesh.name = "box";
    addFloor(mesh, uMax);
    addQuad(mesh, {-1, -1, 0}, {-1, 1, 0}, {-1, 1, h}, {-1, -1, h}, {1, 0, 0});  // x = −1
    addQuad(mesh, {1, 1, 0}, {1, -1, 0}, {1, -1, h}, {1, 1, h}, {-1, 0, 0});     // x = +1
    addQuad(mesh, {1, -1, 0}, {-1, -1, 0}, {-1, -1, h}, {1, -1, h}, {0, 1, 0});  // y = −1
    addQuad(mesh, {-1, 1, 0}, {1, 1, 0}, {1, 1, h}, {-1, 1, h}, {0, -1, 0});     // y = +1
    return mesh;
}

// Form factor from a differential area to a parallel rectangle a × b at height c whose
// corner lies on the area's normal (Howell's catalogue, configuration B-3):
//   F = 1/(2π) [ A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²)) ],  A = a/c, B = b/c.
double cornerFormFactor(double a, double b, double c) {
    const double A = a / c, B = b / c;
    const double sa = std::sqrt(1.0 + A * A), sb = std::sqrt(1.0 + B * B);
    return (A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb)) / (2.0 * std::numbers::pi);
}

// Cosine-weighted visibility at floor point (x, y) of the open-top box: the form factor
// to the opening [−1, 1]² at height h, as four rectangles meeting above the point.
double boxVisibility(double x, double y, double h) {
    return cornerFormFactor(1 - x, 1 - y, h) + cornerFormFactor(1 + x, 1 - y, h) +
           cornerFormFactor(1 - x, 1 + y, h) + cornerFormFactor(1 + x, 1 + y, h);
}

float texel(const AoBakeResult& r, int i, int j) {
    return r.visibility.pixels[size_t(j) * size_t(r.visibility.width) + size_t(i)];
}

}  // namespace

TEST(AoBaker, FormFactorFormulaSanity) {
    // An infinite opening sees the whole hemisphere; a square of side 2 at height 1 seen
    // from its centre: (4/π)(1/√2) atan(1/√2) = 0.5541.
    EXPECT_NEAR(boxVisibility(0, 0, 1e-6), 1.0, 1e-5);
    EXPECT_NEAR(boxVisibility(0, 0, 1.0),
                4.0 / std::numbers::pi / std::sqrt(2.0) * std::atan(1.0 / std::sqrt(2.0)), 1e-12);
}

TEST(AoBaker, OpenTopBoxMatchesAnalyticFormFactor) {
    // 9 × 9 texels on the 2 × 2 floor: texel (4, 4) is centred on the floor's centre.
    const float h = 1.0f;
    AoBakeOptions o;
    o.sizeTexels = 9;
    o.raysPerTexel = 4096;  // 64 × 64 strata
    o.maxDistance = 1e3;    // every wall hit counts; escapes go to infinity
    o.dilateTexels = 0;
    const AoBakeResult r = computeAmbientOcclusion(openTopBox(h), o);
    EXPECT_EQ(r.coveredTexels, 81);
    // Texels away from the wall joints (a ray leaking through a seam is not the question here).
    const int cases[][2] = {{4, 4}, {2, 4}, {4, 1}, {1, 1}, {6, 3}, {7, 7}, {3, 5}};
    for (const auto& c : cases) {
        const int i = c[0], j = c[1];
        const double x = 2.0 * (i + 0.5) / 9.0 - 1.0, y = 1.0 - 2.0 * (j + 0.5) / 9.0;
        const double expected = boxVisibility(x, y, h);
        // 3σ of a binomial with N rays bounds the estimator: stratification only lowers
        // the variance. The origin bias (1e-4 × diagonal) shifts V by < 1e-4.
        const double sigma = std::sqrt(expected * (1.0 - expected) / o.raysPerTexel);
        EXPECT_NEAR(texel(r, i, j), expected, 3.0 * sigma + 1e-4)
            << "texel (" << i << ", " << j << ") at floor (" << x << ", " << y << ")";
    }
    // Not uniform-hemisphere weighting: that would give the opening's solid angle / 2π
    // = 1/3 at the centre, 0.22 below the cosine-weighted 0.554.
    EXPECT_GT(texel(r, 4, 4), 0.5f);
}

TEST(AoBaker, UnoccludedPlaneIsExactlyOne) {
    Mesh plane = asset::makePlane(1.0f, 1.0f, 3, 2);
    AoBakeOptions o;
    o.sizeTexels = 16;
    o.raysPerTexel = 64;
    o.maxDistance = 1e6;
    const AoBakeResult r = computeAmbientOcclusion(plane, o);
    EXPECT_EQ(r.coveredTexels, 256);
    for (float v : r.visibility.pixels) ASSERT_EQ(v, 1.0f);
    const Image8 ao8 = toAo8(r.visibility);
    EXPECT_EQ(ao8.channels, 1);
    for (uint8_t v : ao8.pixels) ASSERT_EQ(v, 255);
}

TEST(AoBaker, LargeCeilingOccludesAlmostEverything) {
    // A floor under a 2000 × 2000 ceiling 0.01 above: the escaping fraction is 1 − F with
    // F the form factor to the ceiling, ~1e-9 here, so every texel is 0 in 8 bits.
    Mesh mesh;
    mesh.name = "ceiling";
    addFloor(mesh);
    addQuad(mesh, {-1000, 1000, 0.01f}, {1000, 1000, 0.01f}, {1000, -1000, 0.01f},
            {-1000, -1000, 0.01f}, {0, 0, -1});
    EXPECT_NEAR(1.0 - 4.0 * cornerFormFactor(1000, 1000, 0.01), 0.0, 1e-8);
    AoBakeOptions o;
    o.sizeTexels = 8;
    o.raysPerTexel = 256;
    o.maxDistance = std::numeric_limits<double>::infinity();
    // The default bias (1e-4 × the 2828-unit diagonal) would lift origins above the ceiling.
    o.bias = 1e-5;
    const AoBakeResult r = computeAmbientOcclusion(mesh, o);
    for (uint8_t v : toAo8(r.visibility).pixels) ASSERT_EQ(v, 0);

    // The same ceiling farther than maxDistance occludes nothing.
    for (auto& v : mesh.vertices)
        if (v.posObject.z > 0) v.posObject.z = 1.0f;
    o.maxDistance = 0.5;
    for (float v : computeAmbientOcclusion(mesh, o).visibility.pixels) ASSERT_EQ(v, 1.0f);
}

TEST(AoBaker, DeterministicForAnyThreadCount) {
    const Mesh box = openTopBox(0.5f);
    AoBakeOptions o;
    o.sizeTexels = 32;
    o.raysPerTexel = 37;  // not a square: strata plus uniform rays
    o.maxDistance = 10;
    o.threads = 1;
    const AoBakeResult one = computeAmbientOcclusion(box, o);
    o.threads = 2;
    const AoBakeResult two = computeAmbientOcclusion(box, o);
    o.threads = 5;
    const AoBakeResult five = computeAmbientOcclusion(box, o);
    EXPECT_EQ(one.visibility.pixels, two.visibility.pixels);
    EXPECT_EQ(one.visibility.pixels, five.visibility.pixels);
    o.seed = 2;
    EXPECT_NE(one.visibility.pixels, computeAmbientOcclusion(box, o).visibility.pixels);
}

TEST(AoBaker, DilatesPastChartBorders) {
    // The floor maps to u ∈ [0, 0.5]: columns 0–7 of 16 are covered, 8 and 9 are the two
    // dilated rings, 10 and beyond keep the background 1.
    AoBakeOptions o;
    o.sizeTexels = 16;
    o.raysPerTexel = 16;
    o.maxDistance = 10;
    o.dilateTexels = 2;
    const AoBakeResult r = computeAmbientOcclusion(openTopBox(1.0f, 0.5f), o);
    EXPECT_EQ(r.coveredTexels, 8 * 16);
    EXPECT_EQ(r.dilatedTexels, 2 * 16);
    for (int j = 0; j < 16; ++j) {
        EXPECT_LT(texel(r, 8, j), 1.0f) << j;  // next to the x = +1 wall
        EXPECT_LT(texel(r, 9, j), 1.0f) << j;
        EXPECT_EQ(texel(r, 10, j), 1.0f) << j;
    }
    // Ring 1 is the mean of its covered neighbours in column 7 (8-neighbourhood).
    const float expected = (texel(r, 7, 4) + texel(r, 7, 5) + texel(r, 7, 6)) / 3.0f;
    EXPECT_NEAR(texel(r, 8, 5), expected, 1e-6f);
}

TEST(AoBaker, ReportsProgressOnTheCallingThread) {
    std::vector<double> fractions;
    AoBakeOptions o;
    o.sizeTexels = 64;
    o.raysPerTexel = 16;
    o.progress = [&](double f) { fractions.push_back(f); };
    computeAmbientOcclusion(openTopBox(1.0f), o);
    ASSERT_FALSE(fractions.empty());
    EXPECT_EQ(fractions.back(), 1.0);
    for (size_t k = 1; k < fractions.size(); ++k) EXPECT_GE(fractions[k], fractions[k - 1]);
}

TEST(AoBaker, MeshWithoutUvsIsRejectedByTheLoader) {
    const auto dir = test::scratchDir("AoBaker.MeshWithoutUvs");
    const auto path = dir / "no-uv.obj";
    std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n";
    const std::string message = thrownMessage([&] { io::loadMesh(path); });
    EXPECT_NE(message.find("no-uv.obj"), std::string::npos) << message;
    EXPECT_NE(message.find("UVs"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(AoBaker, BadInputThrowsErrorNamingTheMesh) {
    AoBakeOptions o;
    o.sizeTexels = 8;
    o.raysPerTexel = 4;

    Mesh empty;
    empty.name = "empty.glb";
    EXPECT_NE(thrownMessage([&] {
                  computeAmbientOcclusion(empty, o);
              }).find("empty.glb: mesh has no triangles"),
              std::string::npos);

    Mesh flatUvs = openTopBox(1.0f);  // every UV (0, 0): nothing to rasterise
    for (auto& v : flatUvs.vertices) v.uv = {0.0f, 0.0f};
    EXPECT_NE(
        thrownMessage([&] { computeAmbientOcclusion(flatUvs, o); }).find("box: no texel centre"),
        std::string::npos);

    Mesh outside = openTopBox(1.0f);  // UVs far outside [0, 1]² and huge: no overflow, no texels
    for (auto& v : outside.vertices) v.uv = v.uv * 1e30f + glm::vec2(1e30f);
    EXPECT_NE(thrownMessage([&] { computeAmbientOcclusion(outside, o); }).find("no texel centre"),
              std::string::npos);

    Mesh badIndex = openTopBox(1.0f);
    badIndex.indices[4] = 999;
    EXPECT_NE(
        thrownMessage([&] { computeAmbientOcclusion(badIndex, o); }).find("index 999 out of range"),
        std::string::npos);

    Mesh nanPosition = openTopBox(1.0f);
    nanPosition.vertices[2].posObject.x = std::nanf("");
    EXPECT_NE(thrownMessage([&] { computeAmbientOcclusion(nanPosition, o); }).find("non-finite"),
              std::string::npos);

    // Finite floats whose distances would overflow float ray arithmetic.
    Mesh huge = openTopBox(1.0f);
    huge.vertices[0].posObject = glm::vec3(3e38f, -3e38f, 3e38f);
    EXPECT_NE(thrownMessage([&] { computeAmbientOcclusion(huge, o); }).find("too large"),
              std::string::npos);

    const Mesh box = openTopBox(1.0f);
    for (auto change : std::vector<void (*)(AoBakeOptions&)>{
             [](AoBakeOptions& x) { x.sizeTexels = 0; },
             [](AoBakeOptions& x) { x.sizeTexels = 100000; },
             [](AoBakeOptions& x) { x.raysPerTexel = 0; },
             [](AoBakeOptions& x) { x.maxDistance = -1; },
             [](AoBakeOptions& x) { x.maxDistance = std::nan(""); },
             [](AoBakeOptions& x) { x.bias = -1; }, [](AoBakeOptions& x) { x.dilateTexels = -1; },
             [](AoBakeOptions& x) { x.threads = -3; }}) {
        AoBakeOptions bad = o;
        change(bad);
        EXPECT_NE(thrownMessage([&] { computeAmbientOcclusion(box, bad); }).find("box: AO bake"),
                  std::string::npos);
    }
}

TEST(AoBaker, ZeroNormalsFallBackToTheFaceNormal) {
    // Vertex normals that are zero (a hand-made mesh) must not give NaN directions.
    Mesh plane = asset::makePlane(1.0f, 1.0f, 1, 1);
    for (auto& v : plane.vertices) v.normalObject = glm::vec3(0.0f);
    AoBakeOptions o;
    o.sizeTexels = 4;
    o.raysPerTexel = 16;
    for (float v : computeAmbientOcclusion(plane, o).visibility.pixels) ASSERT_EQ(v, 1.0f);
}

TEST(AoBaker, RandomTriangleSoupsNeverCrash) {
    // Overlapping, degenerate, out-of-range UVs and intersecting triangles: values stay in
    // [0, 1] and nothing but Error escapes.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pos(-1.0f, 1.0f), uv(-0.5f, 1.5f);
    for (int trial = 0; trial < 20; ++trial) {
        Mesh mesh;
        mesh.name = "soup";
        for (int k = 0; k < 60; ++k) {
            Vertex v;
            v.posObject = {pos(rng), pos(rng), pos(rng)};
            v.normalObject = {pos(rng), pos(rng), pos(rng)};  // not unit, sometimes tiny
            v.uv = k % 7 == 0 ? glm::vec2(0.25f) : glm::vec2(uv(rng), uv(rng));
            mesh.vertices.push_back(v);
        }
        std::uniform_int_distribution<uint32_t> index(0, 59);
        for (int k = 0; k < 3 * 40; ++k) mesh.indices.push_back(index(rng));
        AoBakeOptions o;
        o.sizeTexels = 16;
        o.raysPerTexel = 9;
        o.seed = uint64_t(trial);
        try {
            const AoBakeResult r = computeAmbientOcclusion(mesh, o);
            for (float v : r.visibility.pixels) ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << v;
        } catch (const Error&) {
            // acceptable: e.g. no texel covered
        }
    }
}
