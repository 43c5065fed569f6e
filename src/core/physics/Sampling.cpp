#include "dermis/physics/Sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dermis::physics {

glm::dvec2 concentricDisk(double u1, double u2) {
    const double ox = 2.0 * u1 - 1.0, oy = 2.0 * u2 - 1.0;
    if (ox == 0.0 && oy == 0.0) return {0.0, 0.0};
    constexpr double kQuarterPi = std::numbers::pi / 4.0;
    double r, theta;
    if (std::abs(ox) > std::abs(oy)) {
        r = ox;
        theta = kQuarterPi * (oy / ox);
    } else {
        r = oy;
        theta = 2.0 * kQuarterPi - kQuarterPi * (ox / oy);
    }
    return {r * std::cos(theta), r * std::sin(theta)};
}

glm::dvec3 cosineHemisphere(double u1, double u2) {
    const glm::dvec2 d = concentricDisk(u1, u2);
    return {d.x, d.y, std::sqrt(std::max(0.0, 1.0 - d.x * d.x - d.y * d.y))};
}

glm::dvec3 uniformSphere(double u1, double u2) {
    const double z = 1.0 - 2.0 * u1;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = 2.0 * std::numbers::pi * u2;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

void basisAround(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double c = n.x * n.y * a;
    t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
    b = {c, sign + n.y * n.y * a, -n.y};
}

double henyeyGreenstein(double cosTheta, double g) {
    const double d = 1.0 + g * g - 2.0 * g * cosTheta;
    return (1.0 - g * g) / (4.0 * std::numbers::pi * d * std::sqrt(d));
}

glm::dvec3 sampleHenyeyGreenstein(const glm::dvec3& direction, double g, double u1, double u2) {
    // Inverse of the cumulative distribution in cosθ (pbrt-v3 §15.2.3, in propagation
    // directions: g > 0 keeps the direction).
    double cosTheta;
    if (std::abs(g) < 1e-3) {
        cosTheta = 1.0 - 2.0 * u1;
    } else {
        const double s = (1.0 - g * g) / (1.0 - g + 2.0 * g * u1);
        cosTheta = (1.0 + g * g - s * s) / (2.0 * g);
    }
    cosTheta = std::clamp(cosTheta, -1.0, 1.0);
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    const double phi = 2.0 * std::numbers::pi * u2;
    glm::dvec3 t, b;
    basisAround(direction, t, b);
    return sinTheta * std::cos(phi) * t + sinTheta * std::sin(phi) * b + cosTheta * direction;
}

}  // namespace dermis::physics
