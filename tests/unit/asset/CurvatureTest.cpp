// Per-vertex mean curvature (pre-integrated skin's ring radius) on shapes whose curvature is
// known: a sphere (1/r everywhere, its UV seam and poles included), a plane (0), a cylinder
// (1/(2r) away from its rims), a scaled sphere (the model matrix counts), a seam that splits
// vertices (one value on both sides).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "dermis/asset/Curvature.h"
#include "dermis/asset/ProceduralMesh.h"

using namespace dermis;

namespace {

// An open cylinder of radius r along y, `around` × `along` quads, outward normals.
Mesh cylinder(float r, float height, int around, int along) {
    Mesh m;
    for (int j = 0; j <= along; ++j)
        for (int i = 0; i <= around; ++i) {
            const float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(around);
            Vertex v;
            v.posObject = {r * std::cos(a), height * float(j) / float(along), r * std::sin(a)};
            v.normalObject = {std::cos(a), 0.0f, std::sin(a)};
            v.uv = {float(i) / float(around), float(j) / float(along)};
            m.vertices.push_back(v);
        }
    for (int j = 0; j < along; ++j)
        for (int i = 0; i < around; ++i) {
            const uint32_t a = uint32_t(j * (around + 1) + i), b = a + 1,
                           c = a + uint32_t(around + 1), d = c + 1;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        }
    return m;
}

}  // namespace

TEST(Curvature, SphereReadsOneOverItsRadiusEverywhere) {
    const Mesh sphere = asset::makeSphere(2.0f, 48, 24);
    const std::vector<float> k = vertexMeanCurvature(sphere, glm::mat4(1.0f));
    ASSERT_EQ(k.size(), sphere.vertices.size());
    for (size_t i = 0; i < k.size(); ++i) ASSERT_NEAR(k[i], 0.5f, 1e-4f) << i;
    // The model matrix: scaled by 5, radius 10.
    const std::vector<float> scaled =
        vertexMeanCurvature(sphere, glm::scale(glm::mat4(1.0f), glm::vec3(5.0f)));
    for (float v : scaled) ASSERT_NEAR(v, 0.1f, 2e-5f);
}

TEST(Curvature, PlaneIsFlatCylinderIsHalfOfOneOverR) {
    for (float v : vertexMeanCurvature(asset::makePlane(3.0f, 2.0f, 6, 4), glm::mat4(1.0f)))
        EXPECT_EQ(v, 0.0f);
    // H = (1/r + 0)/2. The edges at a vertex of this grid run around (κ = 1/r), along (0)
    // and diagonally (between): counted alike they would read +14 %; with the cotangent
    // weights the mean is H within 0.5 %. Away from the rims, whose one-sided rings the
    // smoothing mixes in.
    const float r = 4.0f;
    const Mesh m = cylinder(r, 8.0f, 96, 48);
    const std::vector<float> k = vertexMeanCurvature(m, glm::mat4(1.0f));
    double worst = 0.0;
    for (size_t i = 0; i < k.size(); ++i) {
        const float y = m.vertices[i].posObject.y;
        if (y < 1.0f || y > 7.0f) continue;
        worst = std::max(worst, std::abs(double(k[i]) - 0.5 / r) / (0.5 / r));
    }
    EXPECT_LT(worst, 0.005) << "worst relative error " << worst;
}

TEST(Curvature, SplitVerticesAtASeamShareOneValue) {
    // The cylinder's seam (i = 0 and i = around) holds two vertices per point: welded, so
    // both read the same value as their neighbours.
    const Mesh m = cylinder(4.0f, 8.0f, 32, 16);
    const std::vector<float> k = vertexMeanCurvature(m, glm::mat4(1.0f));
    for (int j = 4; j <= 12; ++j) {
        const size_t a = size_t(j) * 33, b = a + 32;
        EXPECT_EQ(k[a], k[b]) << j;
        EXPECT_NEAR(k[a], k[a + 16], 1e-5f) << j;  // the far side of the cylinder
    }
}
