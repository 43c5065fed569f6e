#pragma once
// What the deformation tests share: the deformed vertices read back from the GPU, the CPU
// reference for the same frame, their largest differences, and the bent cylinder's scene.
#include <algorithm>
#include <filesystem>
#include <glm/glm.hpp>
#include <vector>

#include "gpu/GpuFixture.h"

namespace dermis::test::deform {

inline std::vector<Vertex> readDeformed(const Renderer& r, size_t object) {
    const GpuMesh& m = r.gpuScene().objects.at(object).mesh;
    std::vector<Vertex> v(m.vertices.bytes() / sizeof(Vertex));
    glGetNamedBufferSubData(m.vertices.id(), 0, GLsizeiptr(v.size() * sizeof(Vertex)), v.data());
    return v;
}

inline Mesh cpuReference(const Renderer& r, size_t object) {
    const GpuDeform& d = r.gpuScene().objects.at(object).mesh.deform;
    return deformCpu(*d.rest, *d.rig, frameAt(r.deformation(object), r.time()));
}

struct Errors {
    double position = 0, normal = 0, tangent = 0, diagonal = 0;
};

inline Errors compare(const std::vector<Vertex>& gpu, const Mesh& cpu) {
    Errors e;
    e.diagonal = glm::length(cpu.boundsMax - cpu.boundsMin);
    EXPECT_EQ(gpu.size(), cpu.vertices.size());
    for (size_t i = 0; i < std::min(gpu.size(), cpu.vertices.size()); ++i) {
        const Vertex& a = gpu[i];
        const Vertex& b = cpu.vertices[i];
        e.position = std::max<double>(e.position, glm::length(a.posObject - b.posObject));
        e.normal = std::max<double>(e.normal, glm::length(a.normalObject - b.normalObject));
        e.tangent = std::max<double>(
            e.tangent, glm::length(glm::vec3(a.tangentObject) - glm::vec3(b.tangentObject)));
    }
    return e;
}

inline nlohmann::json cylinderScene(const std::filesystem::path& mesh) {
    auto doc = test::flatPlaneScene(32, 64);
    doc["camera"] = {{"projection", "orthographic"},
                     {"eye", {0, 1, 10}},
                     {"target", {0, 1, 0}},
                     {"ortho_height", 3}};
    doc["objects"][0] = {{"mesh", mesh.string()}, {"material", "skin"}};
    return doc;
}

}  // namespace dermis::test::deform
