#include "dermis/asset/Curvature.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include "dermis/asset/Weld.h"

namespace dermis {

std::vector<float> vertexMeanCurvature(const Mesh& mesh, const glm::mat4& model,
                                       int smoothingPasses) {
    const size_t n = mesh.vertices.size();
    std::vector<glm::vec3> positions(n);
    std::vector<glm::dvec3> normals(n);
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(model));
    for (size_t i = 0; i < n; ++i) {
        positions[i] = glm::vec3(model * glm::vec4(mesh.vertices[i].posObject, 1.0f));
        const glm::dvec3 nw(normalMatrix * mesh.vertices[i].normalObject);
        const double len = glm::length(nw);
        normals[i] = len > 0.0 ? nw / len : glm::dvec3(0.0);
    }
    const std::vector<uint32_t> id = weldPositions(positions);
    uint32_t points = 0;
    for (uint32_t v : id) points = std::max(points, v + 1);
    // Per welded point: the mean of its vertices' normals (a seam's two copies agree; a
    // hard edge's differ, and their mean is the edge's smoothed normal).
    std::vector<glm::dvec3> pointNormal(points, glm::dvec3(0.0));
    std::vector<glm::dvec3> pointPosition(points);
    for (size_t i = 0; i < n; ++i) {
        pointNormal[id[i]] += normals[i];
        pointPosition[id[i]] = glm::dvec3(positions[i]);
    }
    for (glm::dvec3& nn : pointNormal) {
        const double len = glm::length(nn);
        nn = len > 0.0 ? nn / len : glm::dvec3(0.0);
    }
    // Each edge's normal curvature, weighted per triangle by the cotangent of the angle
    // opposite it times its squared length (a triangle's share of the edge's dual area, so
    // the weights sum to the vertex's Voronoi area): the mean over directions of the normal
    // curvature whatever the triangulation. Plain edge counts would favour the directions
    // the grid happens to run along (on a cylinder's quads split one way, +14 %). Obtuse
    // angles (negative cotangents) add nothing.
    std::vector<double> sum(points, 0.0), weight(points, 0.0);
    std::vector<std::vector<uint32_t>> neighbours(points);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t v[3] = {id[mesh.indices[t]], id[mesh.indices[t + 1]],
                               id[mesh.indices[t + 2]]};
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
        for (int e = 0; e < 3; ++e) {
            const uint32_t a = v[e], b = v[(e + 1) % 3], c = v[(e + 2) % 3];
            const glm::dvec3 dp = pointPosition[a] - pointPosition[b];
            const double len2 = glm::dot(dp, dp);
            if (!(len2 > 0.0) || !std::isfinite(len2)) continue;
            const glm::dvec3 ca = pointPosition[a] - pointPosition[c];
            const glm::dvec3 cb = pointPosition[b] - pointPosition[c];
            const double area2 = glm::length(glm::cross(ca, cb));
            if (!(area2 > 0.0)) continue;
            const double w = std::max(glm::dot(ca, cb) / area2, 0.0) * len2;
            const double k = glm::dot(pointNormal[a] - pointNormal[b], dp) / len2;
            sum[a] += w * k;
            sum[b] += w * k;
            weight[a] += w;
            weight[b] += w;
            neighbours[a].push_back(b);
            neighbours[b].push_back(a);
        }
    }
    std::vector<double> h(points, 0.0);
    for (uint32_t p = 0; p < points; ++p) h[p] = weight[p] > 0.0 ? sum[p] / weight[p] : 0.0;
    std::vector<double> next(points);
    for (int pass = 0; pass < smoothingPasses; ++pass) {
        for (uint32_t p = 0; p < points; ++p) {
            double s = h[p];
            for (uint32_t q : neighbours[p]) s += h[q];
            next[p] = s / double(1 + neighbours[p].size());
        }
        h.swap(next);
    }
    std::vector<float> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = float(std::abs(h[id[i]]));
    return out;
}

}  // namespace dermis
