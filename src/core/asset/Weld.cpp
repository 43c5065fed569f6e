#include "dermis/asset/Weld.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <unordered_map>

#include "dermis/physics/Sampling.h"

namespace dermis {

namespace {

struct CellKey {
    int64_t x, y, z;
    bool operator==(const CellKey&) const = default;
};
struct CellHash {
    size_t operator()(const CellKey& k) const {
        return size_t(physics::mixSeed(
            physics::mixSeed(physics::mixSeed(uint64_t(k.x)) ^ uint64_t(k.y)) ^ uint64_t(k.z)));
    }
};

}  // namespace

std::vector<uint32_t> weldPositions(std::span<const glm::vec3> positions) {
    std::vector<uint32_t> out(positions.size());
    if (positions.empty()) return out;
    glm::dvec3 lo(positions[0]), hi(positions[0]);
    for (const glm::vec3& p : positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const double extent = glm::length(hi - lo);
    const double tolerance = extent > 0.0 && std::isfinite(extent) ? 1e-6 * extent : 0.0;
    if (tolerance == 0.0) return std::vector<uint32_t>(positions.size(), 0);
    std::unordered_map<CellKey, std::vector<uint32_t>, CellHash> cells;  // → each id's first vertex
    cells.reserve(positions.size());
    uint32_t next = 0;
    for (size_t i = 0; i < positions.size(); ++i) {
        const glm::dvec3 p(positions[i]);
        const CellKey key{int64_t(std::floor(p.x / tolerance)),
                          int64_t(std::floor(p.y / tolerance)),
                          int64_t(std::floor(p.z / tolerance))};
        bool found = false;
        for (int dx = -1; dx <= 1 && !found; ++dx)
            for (int dy = -1; dy <= 1 && !found; ++dy)
                for (int dz = -1; dz <= 1 && !found; ++dz) {
                    const auto it = cells.find({key.x + dx, key.y + dy, key.z + dz});
                    if (it == cells.end()) continue;
                    for (uint32_t j : it->second)
                        if (glm::length(glm::dvec3(positions[j]) - p) <= tolerance) {
                            out[i] = out[j];
                            found = true;
                            break;
                        }
                }
        if (found) continue;
        out[i] = next++;
        cells[key].push_back(uint32_t(i));
    }
    return out;
}

}  // namespace dermis
