#include "dermis/physics/DetailBumps.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "dermis/base/Error.h"

namespace dermis::physics {

namespace {

// A 32-bit integer hash (Wang/“lowbias32”, Wellons 2018): good avalanche, no state, the
// same on every platform.
std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

// Hash of a wrapped lattice point, a seed and a stream number, as a double in [0, 1).
double hashUnit(int i, int j, std::uint32_t seed, std::uint32_t stream) {
    std::uint32_t h = hash32(seed ^ hash32(stream * 0x9e3779b9U));
    h = hash32(h ^ static_cast<std::uint32_t>(i));
    h = hash32(h ^ static_cast<std::uint32_t>(j) * 0x85ebca6bU);
    return (h >> 8) * (1.0 / 16777216.0);  // 24 bits
}

int wrap(int i, int n) {
    const int r = i % n;
    return r < 0 ? r + n : r;
}

// Distance on the circle of circumference `period` between two coordinates.
double wrappedDelta(double a, double b, double period) {
    double d = std::fmod(a - b, period);
    if (d > 0.5 * period) d -= period;
    if (d < -0.5 * period) d += period;
    return d;
}

// Pores: Π over nearby cells of (1 − depth·exp(−d²/2r²)), in [0, 1] (see DetailBumps.h).
double poreField(double u, double v, std::uint32_t seed, const PoreTileParams& p) {
    const int n = p.cellsPerSide;
    const double x = u * n, y = v * n;  // in cells
    const int cx = static_cast<int>(std::floor(x)), cy = static_cast<int>(std::floor(y));
    double height = 1.0;
    // ±3 cells: a pore outside this window is ≥ 3 cells from (x, y); with radii up to
    // 0.35·1.5 cells its pit is below exp(−9/(2·0.525²)) ≈ 1e-7, so the cut-off is
    // invisible and the field stays continuous (cellsPerSide ≥ 8: each pore once).
    for (int dj = -3; dj <= 3; ++dj) {
        for (int di = -3; di <= 3; ++di) {
            const int i = wrap(cx + di, n), j = wrap(cy + dj, n);
            const double jitterX = (hashUnit(i, j, seed, 1) - 0.5) * p.positionJitter;
            const double jitterY = (hashUnit(i, j, seed, 2) - 0.5) * p.positionJitter;
            const double poreX = i + 0.5 + jitterX, poreY = j + 0.5 + jitterY;
            const double radius =
                p.poreRadiusCells * (1.0 + p.radiusJitter * (2.0 * hashUnit(i, j, seed, 3) - 1.0));
            const double depth = p.depthMin + (1.0 - p.depthMin) * hashUnit(i, j, seed, 4);
            const double dx = wrappedDelta(x, poreX, n), dy = wrappedDelta(y, poreY, n);
            const double d2 = dx * dx + dy * dy;
            height *= 1.0 - depth * std::exp(-d2 / (2.0 * radius * radius));
        }
    }
    return height;
}

double quintic(double t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// One octave of periodic value noise with `cells` lattice cells per unit, in [0, 1).
double valueNoise(double u, double v, int cells, std::uint32_t seed, std::uint32_t octave) {
    const double x = u * cells, y = v * cells;
    const double fx = std::floor(x), fy = std::floor(y);
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    const double tx = quintic(x - fx), ty = quintic(y - fy);
    auto lattice = [&](int a, int b) {
        return hashUnit(wrap(a, cells), wrap(b, cells), seed, 16 + octave);  // wraps: periodic
    };
    const double bottom = lattice(i, j) + tx * (lattice(i + 1, j) - lattice(i, j));
    const double top = lattice(i, j + 1) + tx * (lattice(i + 1, j + 1) - lattice(i, j + 1));
    return bottom + ty * (top - bottom);
}

}  // namespace

glm::dvec3 normalFromHeights(double heightCentre, double heightOver, double heightUp, double aspect,
                             double footprintUv, double strengthK) {
    // technique §7: n = normalize(h_c − h_o, s (h_c − h_u), |ddx uv| K).
    return glm::normalize(glm::dvec3(heightCentre - heightOver, aspect * (heightCentre - heightUp),
                                     footprintUv * strengthK));
}

glm::dvec3 normalFromHeightGradient(double dHeightDu, double dHeightDv, double strengthK) {
    return glm::normalize(glm::dvec3(-dHeightDu, -dHeightDv, strengthK));
}

glm::dvec3 combineNormalsUdn(const glm::dvec3& base, const glm::dvec3& detail) {
    return glm::normalize(glm::dvec3(base.x + detail.x, base.y + detail.y, base.z));
}

glm::dvec3 combineNormalsRnm(const glm::dvec3& base, const glm::dvec3& detail) {
    // Barré-Brisebois & Hill, "Blending in Detail" (2012), unpacked-normal form:
    // t = base + z, u = detail·(−1, −1, 1), r = t (t·u)/t.z − u.
    const glm::dvec3 t = base + glm::dvec3(0.0, 0.0, 1.0);
    if (t.z <= 1e-9) return detail;  // base = −z: no unique rotation; never for a normal map
    const glm::dvec3 u = detail * glm::dvec3(-1.0, -1.0, 1.0);
    return glm::normalize(t * (glm::dot(t, u) / t.z) - u);
}

double poreHeight(double u, double v, std::uint32_t seed, const PoreTileParams& params) {
    DERMIS_ASSERT(params.cellsPerSide >= 8 && params.noiseCells >= 1 && params.noiseOctaves >= 1);
    DERMIS_ASSERT(params.poreRadiusCells > 0.0 && params.poreRadiusCells <= 0.35);
    DERMIS_ASSERT(params.radiusJitter >= 0.0 && params.radiusJitter <= 0.5);
    DERMIS_ASSERT(params.positionJitter >= 0.0 && params.positionJitter <= 1.0);
    const double pores = poreField(u, v, seed, params);
    double noise = 0.0, amplitude = 1.0, amplitudeSum = 0.0;
    for (int octave = 0; octave < params.noiseOctaves; ++octave) {
        const int cells = params.noiseCells << octave;  // integer lattice: stays periodic
        noise += amplitude * valueNoise(u, v, cells, seed, static_cast<std::uint32_t>(octave));
        amplitudeSum += amplitude;
        amplitude *= 0.5;
    }
    noise /= amplitudeSum;
    return (1.0 - params.noiseAmount) * pores + params.noiseAmount * noise;
}

std::vector<float> makePoreTile(int sizeTexels, std::uint32_t seed, const PoreTileParams& params) {
    DERMIS_ASSERT(sizeTexels > 0);
    std::vector<float> tile(static_cast<size_t>(sizeTexels) * sizeTexels);
    for (int j = 0; j < sizeTexels; ++j) {
        for (int i = 0; i < sizeTexels; ++i) {
            tile[static_cast<size_t>(j) * sizeTexels + i] = static_cast<float>(
                poreHeight((i + 0.5) / sizeTexels, (j + 0.5) / sizeTexels, seed, params));
        }
    }
    return tile;
}

}  // namespace dermis::physics
