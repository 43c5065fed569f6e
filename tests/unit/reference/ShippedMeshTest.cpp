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
#include "unit/reference/Furnace.h"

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
    const test::FurnaceResult r = test::runFurnace(boundary, p, mesh.indices, medium, 20'000, 21);
    EXPECT_EQ(r.escaped, r.entered);
    EXPECT_GT(r.entered, r.walks * 9 / 10);
    EXPECT_NEAR(r.meanCos, 2.0 / 3.0, 0.01);
    EXPECT_NEAR(r.meanCos2, 0.5, 0.01);
}
