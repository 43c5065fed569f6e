// The shipped meshes as volume boundaries: the head and the hand are closed once their UV
// seams are welded, the ogre is open (and refused by name), and a lossless head in a white
// furnace is invisible: no walk leaks through the scan's 17 684 triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/io/mesh/MeshLoader.h"
#include "dermis/physics/Sampling.h"
#include "dermis/reference/MeshBoundary.h"
#include "dermis/reference/RandomWalk.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::reference;

namespace {

std::vector<glm::vec3> positionsMm(const Mesh& mesh, float unitsMm) {
    std::vector<glm::vec3> out;
    out.reserve(mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) out.push_back(v.posObject * unitsMm);
    return out;
}

}  // namespace

TEST(ShippedMesh, HeadAndHandAreClosedTheOgreIsNot) {
    const auto assets = test::findAssetDir("lee-perry-smith/LeePerrySmith.glb");
    if (!assets) GTEST_SKIP() << "demo assets not found (set DERMIS_ASSET_PATH)";
    for (const char* file : {"lee-perry-smith/LeePerrySmith.glb", "generic-hand/right.glb"}) {
        const Mesh mesh = io::loadMesh(*assets / file);
        const std::vector<glm::vec3> p = positionsMm(mesh, 1.0f);
        EXPECT_TRUE(checkClosed(p, mesh.indices).closed()) << file;
    }
    const Mesh ogre = io::loadMesh(*assets / "ogre/bs_rest.obj");
    const std::vector<glm::vec3> p = positionsMm(ogre, 1.0f);
    EXPECT_GT(checkClosed(p, ogre.indices).openEdges, 0u);
    try {
        MeshBoundary boundary(p, ogre.indices, "bs_rest.obj");
        ADD_FAILURE() << "the open ogre was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("bs_rest.obj: the mesh is not closed (", 0), 0u)
            << e.what();
    }
}

TEST(ShippedMesh, LosslessHeadIsInvisibleInAWhiteFurnace) {
    const auto assets = test::findAssetDir("lee-perry-smith/LeePerrySmith.glb");
    if (!assets) GTEST_SKIP() << "demo assets not found (set DERMIS_ASSET_PATH)";
    const Mesh mesh = io::loadMesh(*assets / "lee-perry-smith/LeePerrySmith.glb");
    const std::vector<glm::vec3> p = positionsMm(mesh, 18.0f);  // scenes/head.json's units_mm
    const MeshBoundary boundary(p, mesh.indices, "LeePerrySmith.glb");
    // σt small enough that a walk across the ~200 mm head takes tens of collisions.
    const ChannelMedium medium{0.05, 1.0, 0.0, 1.4};
    std::vector<double> cdf;  // triangle areas, cumulative
    const size_t triangles = mesh.indices.size() / 3;
    double total = 0.0;
    for (size_t t = 0; t < triangles; ++t) {
        const glm::dvec3 a(p[mesh.indices[3 * t]]), b(p[mesh.indices[3 * t + 1]]),
            c(p[mesh.indices[3 * t + 2]]);
        total += 0.5 * glm::length(glm::cross(b - a, c - a));
        cdf.push_back(total);
    }
    const size_t walks = 20'000;
    double meanCos = 0.0;
    size_t escaped = 0, entered = 0;
    for (size_t i = 0; i < walks; ++i) {
        physics::Pcg32 rng = physics::streamFor(21, i);
        const size_t t =
            size_t(std::lower_bound(cdf.begin(), cdf.end(), rng.uniform() * total) - cdf.begin());
        const glm::dvec3 a(p[mesh.indices[3 * t]]), b(p[mesh.indices[3 * t + 1]]),
            c(p[mesh.indices[3 * t + 2]]);
        double u = rng.uniform(), v = rng.uniform();
        if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
        const glm::dvec3 start = a + u * (b - a) + v * (c - a);
        const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
        glm::dvec3 tx, ty;
        physics::basisAround(n, tx, ty);
        const glm::dvec3 local = physics::cosineHemisphere(rng.uniform(), rng.uniform());
        const Entry e =
            enterMedium(-(local.x * tx + local.y * ty + local.z * n), n, medium.ior, rng.uniform());
        double cosOut = glm::dot(e.direction, n);
        if (e.entered) {
            ++entered;
            const WalkResult r = walk(boundary, medium, start, e.direction, rng);
            ASSERT_EQ(r.end, WalkEnd::Escaped) << "walk " << i << " after " << r.collisions;
            cosOut = glm::dot(r.direction, r.normal);
            ++escaped;
        }
        meanCos += cosOut;
    }
    EXPECT_EQ(escaped, entered);
    EXPECT_NEAR(meanCos / walks, 2.0 / 3.0, 0.01);
}
