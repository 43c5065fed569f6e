// A closed mesh as a medium's boundary: the white furnace on a faceted sphere, the
// refusal of an open or non-manifold mesh, inward winding, and welding across UV seams.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/physics/Sampling.h"
#include "dermis/reference/MeshBoundary.h"
#include "dermis/reference/RandomWalk.h"
#include "support/TestSupport.h"
#include "unit/reference/Furnace.h"

using namespace dermis;
using namespace dermis::reference;

namespace {

struct TriangleMesh {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
};

// An icosphere of radius `radiusMm`, wound outward, `levels` times subdivided.
TriangleMesh icosphere(float radiusMm, int levels) {
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    TriangleMesh m;
    for (const glm::vec3& p : {glm::vec3{-1, t, 0},
                               {1, t, 0},
                               {-1, -t, 0},
                               {1, -t, 0},
                               {0, -1, t},
                               {0, 1, t},
                               {0, -1, -t},
                               {0, 1, -t},
                               {t, 0, -1},
                               {t, 0, 1},
                               {-t, 0, -1},
                               {-t, 0, 1}})
        m.positions.push_back(glm::normalize(p));
    m.indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                 6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
        const auto middle = [&](uint32_t a, uint32_t b) {
            const auto key = std::minmax(a, b);
            if (auto it = mid.find(key); it != mid.end()) return it->second;
            m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
            return mid[key] = uint32_t(m.positions.size() - 1);
        };
        std::vector<uint32_t> next;
        for (size_t i = 0; i < m.indices.size(); i += 3) {
            const uint32_t a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
            const uint32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        m.indices = std::move(next);
    }
    for (glm::vec3& p : m.positions) p *= radiusMm;
    return m;
}

// A cube of side 2 mm with four vertices per face, as an exporter that splits the UVs
// writes it.
TriangleMesh splitCube() {
    TriangleMesh m;
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.0f, 1.0f}) {
            glm::vec3 n(0.0f), u(0.0f), v(0.0f);
            n[axis] = sign;
            u[(axis + 1) % 3] = 1.0f;
            v[(axis + 2) % 3] = 1.0f;
            if (sign < 0) std::swap(u, v);  // keep the winding outward
            const uint32_t base = uint32_t(m.positions.size());
            for (const glm::vec2 c : {glm::vec2{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
                m.positions.push_back(n + c.x * u + c.y * v);
            m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    return m;
}

std::string errorOf(const TriangleMesh& m, const std::string& name) {
    return test::thrownMessage([&] { MeshBoundary b(m.positions, m.indices, name); });
}

}  // namespace

TEST(MeshBoundary, FacetedSphereIsInvisibleInAWhiteFurnace) {
    const TriangleMesh mesh = icosphere(1.0f, 3);
    const MeshBoundary boundary(mesh.positions, mesh.indices, "ico.glb");
    EXPECT_NEAR(boundary.volumeMm3(), 4.0 / 3.0 * 3.14159265, 0.05);
    const ChannelMedium medium{4.0, 1.0, 0.5, 1.4};
    size_t outward = 0, onSurface = 0;
    const test::FurnaceResult r = test::runFurnace(
        boundary, mesh.positions, mesh.indices, medium, 60'000, 9, [&](const WalkResult& w) {
            outward += glm::dot(w.normal, w.positionMm) > 0.0;
            const double radius = glm::length(w.positionMm);
            onSurface += radius < 1.0 + 1e-5 && radius > 0.98;
        });
    EXPECT_EQ(r.escaped, r.entered);
    EXPECT_EQ(outward, r.entered) << "every exit normal points outward";
    EXPECT_EQ(onSurface, r.entered) << "every exit lies on the faceted sphere";
    EXPECT_GT(r.entered, r.walks * 9 / 10);
    EXPECT_NEAR(r.meanCos, 2.0 / 3.0, 0.006);
    EXPECT_NEAR(r.meanCos2, 0.5, 0.006);
}

TEST(MeshBoundary, InwardWindingIsTurnedOut) {
    TriangleMesh mesh = icosphere(2.0f, 1);
    for (size_t i = 0; i < mesh.indices.size(); i += 3)
        std::swap(mesh.indices[i], mesh.indices[i + 1]);
    const MeshBoundary boundary(mesh.positions, mesh.indices, "inside-out.obj");
    const auto hit = boundary.exit({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 10.0, false);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->distanceMm, 2.0, 0.15);
    EXPECT_GT(hit->outwardNormal.y, 0.9);
    EXPECT_FALSE(boundary.exit({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 1.0, false).has_value());
}

TEST(MeshBoundary, SplitVerticesAreWeldedIntoAClosedSurface) {
    const TriangleMesh cube = splitCube();
    EXPECT_TRUE(checkClosed(cube.positions, cube.indices).closed());
    const MeshBoundary boundary(cube.positions, cube.indices, "cube.glb");
    EXPECT_NEAR(boundary.volumeMm3(), 8.0, 1e-9);
    const auto hit = boundary.exit({0.5, 0.25, 0.0}, {1.0, 0.0, 0.0}, 5.0, false);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->distanceMm, 0.5, 1e-6);
    EXPECT_NEAR(hit->outwardNormal.x, 1.0, 1e-12);
}

TEST(MeshBoundary, OpenOrNonManifoldMeshesAreRefusedWithTheirName) {
    TriangleMesh open = icosphere(1.0f, 1);
    open.indices.resize(open.indices.size() - 3);
    const ClosednessReport r = checkClosed(open.positions, open.indices);
    EXPECT_EQ(r.openEdges, 3u);
    const std::string message = errorOf(open, "head.glb");
    EXPECT_EQ(message.rfind("head.glb: the mesh is not closed (3 edge(s) border a hole", 0), 0u)
        << message;

    TriangleMesh doubled = splitCube();  // one face twice: its edges run one way twice
    doubled.indices.insert(doubled.indices.end(), doubled.indices.begin(),
                           doubled.indices.begin() + 6);
    EXPECT_GT(checkClosed(doubled.positions, doubled.indices).nonManifoldEdges, 0u);
    EXPECT_NE(errorOf(doubled, "twice.obj").find("twice.obj: the mesh is not closed"),
              std::string::npos);

    TriangleMesh flat;  // two triangles back to back: closed, no volume
    flat.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    flat.indices = {0, 1, 2, 0, 2, 1};
    EXPECT_NE(errorOf(flat, "flat.obj").find("flat.obj: the closed mesh encloses no volume"),
              std::string::npos);
    TriangleMesh bad = flat;
    bad.indices = {0, 1, 7};
    EXPECT_NE(errorOf(bad, "bad.obj").find("bad.obj: index 7 out of range"), std::string::npos);
}
