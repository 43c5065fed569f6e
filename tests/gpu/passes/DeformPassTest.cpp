// The deformation pre-pass (DeformPass) against the CPU reference (deformCpu), and its
// skinned normals against the analytic ones.

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "gpu/DeformSupport.h"
#include "gpu/GpuFixture.h"
#include "support/RigFixtures.h"

using namespace dermis;
using namespace dermis::test::deform;
using dermis::test::GpuTest;
using Deform = GpuTest;

TEST_F(Deform, SkinningOnTheGpuMatchesTheCpuReference) {
    const auto dir = test::scratchDir("DeformGpuVsCpu");
    const auto mesh = test::writeBentCylinder(dir / "cyl.gltf", {.secondSkin = true});
    auto doc = cylinderScene(mesh);
    // Two skins; the first animated (clip time 0.37 s), the second posed by a joint edit.
    doc["objects"][0]["animation"] = {{"clip", "bend"}, {"time", 0.37}, {"speed", 0}};
    doc["objects"][0]["pose"] = {{{"joint", "k1"}, {"rotate_deg", {30, 0, 20}}},
                                 {{"joint", "j0"}, {"translate", {0.1, 0, 0}}}};
    Renderer r(parseScene(doc, {}), library());
    r.render();
    Errors e = compare(readDeformed(r, 0), cpuReference(r, 0));
    std::printf(
        "[ measure  ] GPU vs CPU skinning: max |Δp| = %.2e (%.2e of the bbox), |Δn| = %.2e, "
        "|Δt| = %.2e\n",
        e.position, e.position / e.diagonal, e.normal, e.tangent);
    EXPECT_LE(e.position, 1e-4 * e.diagonal);
    EXPECT_LE(e.normal, 1e-4);
    EXPECT_LE(e.tangent, 1e-4);

    // The animated path: scene time drives the clip, each frame deforms again.
    doc["objects"][0]["animation"] = {{"clip", 0}, {"time", 0}, {"speed", 0.5}};
    r.setScene(parseScene(doc, {}));
    for (double t : {0.3, 1.1, 1.9}) {
        r.setTime(t);
        r.render();
        e = compare(readDeformed(r, 0), cpuReference(r, 0));
        EXPECT_LE(e.position, 1e-4 * e.diagonal) << t;
        EXPECT_LE(e.normal, 1e-4) << t;
    }
}

TEST_F(Deform, BentCylinderNormalsMatchTheAnalyticNormal) {
    const auto dir = test::scratchDir("DeformBentNormals");
    auto doc = cylinderScene(test::writeBentCylinder(dir / "cyl.gltf"));
    doc["objects"][0]["animation"] = {
        {"clip", "bend"}, {"time", 1.0}, {"speed", 0}, {"loop", false}};
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const std::vector<Vertex> gpu = readDeformed(r, 0);
    const Mesh& rest = *r.gpuScene().objects[0].mesh.deform.rest;
    // Upper part rigidly rotated 90° about +Z at (0, 1, 0): its normals are R n; the lower part
    // stays. Everywhere, normals are unit and tangents perpendicular to them.
    const glm::mat3 R = glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1}));
    double worstRigid = 0, worstUnit = 0, worstOrtho = 0;
    for (size_t i = 0; i < gpu.size(); ++i) {
        const Vertex& v = rest.vertices[i];
        const glm::vec3 n = gpu[i].normalObject, t = glm::vec3(gpu[i].tangentObject);
        worstUnit = std::max<double>(worstUnit, std::abs(glm::length(n) - 1.0f));
        worstOrtho = std::max<double>(worstOrtho, std::abs(glm::dot(n, t)));
        if (v.posObject.y >= 1.2f)
            worstRigid = std::max<double>(worstRigid, glm::length(n - R * v.normalObject));
        else if (v.posObject.y <= 0.8f)
            worstRigid = std::max<double>(worstRigid, glm::length(n - v.normalObject));
    }
    std::printf(
        "[ measure  ] bent cylinder: max |n - n_analytic| = %.2e, | |n| - 1 | = %.2e, "
        "|n.t| = %.2e\n",
        worstRigid, worstUnit, worstOrtho);
    EXPECT_LE(worstRigid, 1e-4);
    EXPECT_LE(worstUnit, 1e-4);
    EXPECT_LE(worstOrtho, 1e-4);
}
