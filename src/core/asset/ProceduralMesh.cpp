// Procedural meshes: makePlane, makeSphere, makeCube.
#include "dermis/asset/ProceduralMesh.h"

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <numbers>

#include "dermis/asset/Tangents.h"
#include "dermis/base/Error.h"

namespace dermis::asset {

Mesh makePlane(float sizeX, float sizeY, int segX, int segY) {
    if (!(sizeX > 0.0f) || !(sizeY > 0.0f) || !std::isfinite(sizeX) || !std::isfinite(sizeY))
        throw Error("plane: size {} x {} must be positive and finite", sizeX, sizeY);
    if (segX < 1 || segY < 1 || segX > 4096 || segY > 4096)
        throw Error("plane: segments {} x {} must each be in [1, 4096]", segX, segY);
    Mesh mesh;
    mesh.name = "plane";
    mesh.vertices.reserve(size_t(segX + 1) * size_t(segY + 1));
    for (int row = 0; row <= segY; ++row) {      // row 0 is the top edge (+Y, v = 0)
        for (int col = 0; col <= segX; ++col) {  // col 0 is the left edge (−X, u = 0)
            const float u = float(col) / float(segX), v = float(row) / float(segY);
            Vertex vert;
            vert.posObject = {(u - 0.5f) * sizeX, (0.5f - v) * sizeY, 0.0f};
            vert.normalObject = {0.0f, 0.0f, 1.0f};
            vert.uv = {u, v};
            vert.tangentObject = {1.0f, 0.0f, 0.0f, 1.0f};  // +u = +X; cross(Z, X) = +Y = −v
            mesh.vertices.push_back(vert);
        }
    }
    const uint32_t stride = uint32_t(segX + 1);
    mesh.indices.reserve(size_t(segX) * size_t(segY) * 6);
    for (uint32_t row = 0; row < uint32_t(segY); ++row) {
        for (uint32_t col = 0; col < uint32_t(segX); ++col) {
            const uint32_t topLeft = row * stride + col, bottomLeft = topLeft + stride;
            // Counter-clockwise seen from +Z: top-left, bottom-left, bottom-right, top-right.
            mesh.indices.insert(mesh.indices.end(), {topLeft, bottomLeft, bottomLeft + 1, topLeft,
                                                     bottomLeft + 1, topLeft + 1});
        }
    }
    computeBounds(mesh);
    return mesh;
}

Mesh makeSphere(float radius, int segments, int rings) {
    if (!(radius > 0.0f) || !std::isfinite(radius))
        throw Error("sphere: radius {} must be positive and finite", radius);
    if (segments < 3 || rings < 2 || segments > 4096 || rings > 4096)
        throw Error("sphere: {} segments (3 to 4096) x {} rings (2 to 4096) are out of range",
                    segments, rings);
    Mesh mesh;
    mesh.name = "sphere";
    mesh.vertices.reserve(size_t(segments + 1) * size_t(rings + 1));
    const double pi = std::numbers::pi;
    for (int ring = 0; ring <= rings; ++ring) {
        const double v = double(ring) / rings;
        const double theta = v * pi;  // polar angle from +Y
        for (int seg = 0; seg <= segments; ++seg) {
            const double u = double(seg) / segments;
            const double phi = 2.0 * pi * (u - 0.5);  // u = 0.5 faces +Z, the seam is at −Z
            // p(φ, θ) = (sin φ sin θ, cos θ, cos φ sin θ): dp/dφ is +X at the front, so +u
            // runs to the right seen from outside and the winding below faces outward.
            const glm::dvec3 n(std::sin(phi) * std::sin(theta), std::cos(theta),
                               std::cos(phi) * std::sin(theta));
            Vertex vert;
            vert.posObject = glm::vec3(n * double(radius));
            vert.normalObject = glm::vec3(n);
            vert.uv = {float(u), float(v)};
            // dp/du ∝ (cos φ, 0, −sin φ), defined at the poles too; cross(n, t) points to
            // +Y along the meridian, i.e. toward v = 0: w = +1.
            vert.tangentObject = {float(std::cos(phi)), 0.0f, float(-std::sin(phi)), 1.0f};
            mesh.vertices.push_back(vert);
        }
    }
    const uint32_t stride = uint32_t(segments + 1);
    for (uint32_t ring = 0; ring < uint32_t(rings); ++ring) {
        for (uint32_t seg = 0; seg < uint32_t(segments); ++seg) {
            const uint32_t a = ring * stride + seg, b = a + stride, c = b + 1, d = a + 1;
            // Quads touching a pole have two coincident corners: keep one triangle.
            if (ring != 0) mesh.indices.insert(mesh.indices.end(), {a, b, d});
            if (ring + 1 != uint32_t(rings)) mesh.indices.insert(mesh.indices.end(), {d, b, c});
        }
    }
    computeBounds(mesh);
    return mesh;
}

Mesh makeCube() {
    struct Face {
        glm::vec3 normal, tangent;  // tangent: along +u
        int col, row;               // cell of the 3 × 2 UV atlas
    };
    static constexpr float kGutter = 1.0f / 16.0f;  // of a cell, on every side of an island
    const Face faces[6] = {{{1, 0, 0}, {0, 0, -1}, 0, 0}, {{-1, 0, 0}, {0, 0, 1}, 1, 0},
                           {{0, 1, 0}, {1, 0, 0}, 2, 0},  {{0, -1, 0}, {1, 0, 0}, 0, 1},
                           {{0, 0, 1}, {1, 0, 0}, 1, 1},  {{0, 0, -1}, {-1, 0, 0}, 2, 1}};
    Mesh mesh;
    mesh.name = "cube";
    for (const Face& f : faces) {
        // (tangent, up, normal) is right-handed, so the quad below is counter-clockwise seen
        // from outside; up = cross(n, t) points toward v = 0, hence w = +1 as for the plane.
        const glm::vec3 up = glm::cross(f.normal, f.tangent);
        const glm::vec2 cell(1.0f / 3.0f, 0.5f);
        const glm::vec2 origin = glm::vec2(f.col, f.row) * cell + kGutter * cell;
        const glm::vec2 extent = (1.0f - 2.0f * kGutter) * cell;
        const auto base = static_cast<uint32_t>(mesh.vertices.size());
        for (int corner = 0; corner < 4; ++corner) {
            const glm::vec2 local(corner == 1 || corner == 2 ? 1.0f : 0.0f,
                                  corner >= 2 ? 1.0f : 0.0f);
            Vertex v;
            v.posObject = 0.5f * f.normal + (local.x - 0.5f) * f.tangent + (0.5f - local.y) * up;
            v.normalObject = f.normal;
            v.uv = origin + local * extent;
            v.tangentObject = glm::vec4(f.tangent, 1.0f);
            mesh.vertices.push_back(v);
        }
        // Corners: 0 top-left, 1 top-right, 2 bottom-right, 3 bottom-left.
        mesh.indices.insert(mesh.indices.end(),
                            {base, base + 3, base + 2, base, base + 2, base + 1});
    }
    computeBounds(mesh);
    return mesh;
}

}  // namespace dermis::asset
