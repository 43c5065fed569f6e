#include "dermis/physics/SphericalHarmonics.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <numbers>
#include <vector>

#include "ParamChecks.h"
#include "dermis/base/Error.h"

namespace dermis::physics {

namespace {

constexpr double kPi = std::numbers::pi;

// Real SH normalisation constants (R&H 2001 eq. 3), exact forms of 0.282095, 0.488603,
// 1.092548, 0.315392 and 0.546274.
const double kY00 = 0.5 * std::sqrt(1.0 / kPi);
const double kY1 = std::sqrt(3.0 / (4.0 * kPi));
const double kY2Cross = 0.5 * std::sqrt(15.0 / kPi);  // Y2−2, Y2−1, Y21
const double kY20 = 0.25 * std::sqrt(5.0 / kPi);
const double kY22 = 0.25 * std::sqrt(15.0 / kPi);

// The constant of Y_i, i = l(l+1) + m, in the polynomial form of the header, and its band l.
const std::array<double, 9> kBasisConstant = {kY00,     kY1,  kY1,      kY1, kY2Cross,
                                              kY2Cross, kY20, kY2Cross, kY22};
constexpr std::array<int, 9> kBand = {0, 1, 1, 1, 2, 2, 2, 2, 2};

double rotationRad(const EquirectFrame& frame, std::string_view what) {
    if (!std::isfinite(frame.rotationYDeg))
        throw Error("{}: rotationYDeg must be a finite number of degrees, got {}", what,
                    frame.rotationYDeg);
    return frame.rotationYDeg * kPi / 180.0;
}

// Column (azimuth) integrals over [ψ0, ψ0 + Δ] of 1, cosψ, sinψ, cos²ψ, sin²ψ, sinψ·cosψ,
// written around the midpoint ψm so no two nearly equal numbers are subtracted.
struct AzimuthIntegrals {
    double one, cos, sin, cos2, sin2, sinCos;
};
AzimuthIntegrals azimuthIntegrals(double psiMid, double width) {
    const double h = std::sin(0.5 * width);
    const double s2 = std::sin(width);
    return {.one = width,
            .cos = 2.0 * std::cos(psiMid) * h,
            .sin = 2.0 * std::sin(psiMid) * h,
            .cos2 = 0.5 * width + 0.5 * std::cos(2.0 * psiMid) * s2,
            .sin2 = 0.5 * width - 0.5 * std::cos(2.0 * psiMid) * s2,
            .sinCos = 0.5 * std::sin(2.0 * psiMid) * s2};
}

// Polar integrals over a row band [θ0, θ1] with the solid-angle measure sinθ dθ, of
// 1, t, s, t·s, s², t² (t = cosθ, s = sinθ): antiderivatives in θ, evaluated at both ends.
struct PolarIntegrals {
    double one, t, s, ts, ss, tt;
};
PolarIntegrals polarIntegrals(double theta0, double theta1) {
    auto antiderivative = [](double theta) {
        const double t = std::cos(theta), s = std::sin(theta);
        // ∫ f(θ) sinθ dθ = −∫ f dt; listed as G(θ) with G' = f·sinθ.
        return PolarIntegrals{.one = -t,
                              .t = -0.5 * t * t,
                              .s = -0.5 * (t * s + 0.5 * kPi - theta),  // −∫ √(1−t²) dt
                              .ts = s * s * s / 3.0,
                              .ss = -(t - t * t * t / 3.0),
                              .tt = -t * t * t / 3.0};
    };
    const PolarIntegrals a = antiderivative(theta0), b = antiderivative(theta1);
    return {b.one - a.one, b.t - a.t, b.s - a.s, b.ts - a.ts, b.ss - a.ss, b.tt - a.tt};
}

}  // namespace

double clampedCosineFactor(int band) {
    DERMIS_ASSERT(band >= 0 && band <= 2);
    // R&H 2001 §3: Â_0 = π, Â_1 = 2π/3, Â_2 = π/4 (odd l > 1 vanish, even l decay as l^−5/2).
    constexpr double kFactors[3] = {kPi, 2.0 * kPi / 3.0, kPi / 4.0};
    return kFactors[band];
}

glm::dvec3 equirectDirection(double u, double v, const EquirectFrame& frame) {
    const double theta = kPi * v;
    const double psi = 2.0 * kPi * u - frame.rotationYDeg * kPi / 180.0;  // world azimuth
    return {-std::sin(theta) * std::sin(psi), std::cos(theta), std::sin(theta) * std::cos(psi)};
}

glm::dvec2 equirectUv(const glm::dvec3& directionWorld, const EquirectFrame& frame) {
    const double len =
        std::sqrt(directionWorld.x * directionWorld.x + directionWorld.y * directionWorld.y +
                  directionWorld.z * directionWorld.z);
    DERMIS_ASSERT(len > 0.0);
    const double theta = std::acos(std::clamp(directionWorld.y / len, -1.0, 1.0));
    const double psi = std::atan2(-directionWorld.x, directionWorld.z);
    double u = (psi + frame.rotationYDeg * kPi / 180.0) / (2.0 * kPi);
    u -= std::floor(u);
    if (u >= 1.0) u = 0.0;  // floor rounding for u just below an integer
    return {u, theta / kPi};
}

ShIrradiance projectEquirect(std::span<const float> rgb, int width, int height,
                             const EquirectFrame& frame, std::string_view what) {
    if (width <= 0 || height <= 0)
        throw Error("{}: empty image ({} x {} texels)", what, width, height);
    const size_t expected = size_t(width) * size_t(height) * 3;
    if (rgb.size() != expected)
        throw Error("{}: expected {} x {} x 3 = {} floats (RGB), got {}", what, width, height,
                    expected, rgb.size());
    const double alpha = rotationRad(frame, what);

    // World azimuth of column c spans ψ ∈ [2πc/W − α, 2π(c+1)/W − α] (header convention).
    const double dPsi = 2.0 * kPi / width;
    std::vector<AzimuthIntegrals> columns(static_cast<size_t>(width));
    for (int c = 0; c < width; ++c) columns[c] = azimuthIntegrals(dPsi * (c + 0.5) - alpha, dPsi);

    // Integrals of the monomials of x = −s·sinψ, y = t, z = s·cosψ against the
    // piecewise-constant map, accumulated per row: row sums over columns first, then
    // times the row's polar integrals (every monomial is a product f(θ)·g(ψ)).
    glm::dvec3 m1{0.0}, mx{0.0}, my{0.0}, mz{0.0}, mxy{0.0}, myz{0.0}, mxz{0.0}, mxx{0.0}, myy{0.0},
        mzz{0.0};
    for (int r = 0; r < height; ++r) {
        glm::dvec3 s1{0.0}, sc{0.0}, ss{0.0}, scc{0.0}, sss{0.0}, ssc{0.0};
        const float* row = rgb.data() + size_t(r) * size_t(width) * 3;
        for (int c = 0; c < width; ++c) {
            const float* p = row + size_t(c) * 3;
            for (int k = 0; k < 3; ++k) {
                if (!std::isfinite(p[k]))
                    throw Error("{}: texel ({}, {}) {} is {} (radiance must be finite)", what, c, r,
                                detail::channelName(k), p[k]);
            }
            const glm::dvec3 L{p[0], p[1], p[2]};
            const AzimuthIntegrals& b = columns[c];
            s1 += L * b.one;
            sc += L * b.cos;
            ss += L * b.sin;
            scc += L * b.cos2;
            sss += L * b.sin2;
            ssc += L * b.sinCos;
        }
        const PolarIntegrals a = polarIntegrals(kPi * r / height, kPi * (r + 1) / height);
        m1 += a.one * s1;
        my += a.t * s1;
        mz += a.s * sc;
        mx -= a.s * ss;
        mxy -= a.ts * ss;
        myz += a.ts * sc;
        mxz -= a.ss * ssc;
        mxx += a.ss * sss;
        mzz += a.ss * scc;
        myy += a.tt * s1;
    }

    // L_lm = ∫ L Y_lm dω, then E coefficients Â_l · L_lm (R&H 2001 §3).
    const std::array<glm::dvec3, 9> radianceSh = {kY00 * m1,
                                                  kY1 * my,
                                                  kY1 * mz,
                                                  kY1 * mx,
                                                  kY2Cross * mxy,
                                                  kY2Cross * myz,
                                                  kY20 * (3.0 * mzz - m1),
                                                  kY2Cross * mxz,
                                                  kY22 * (mxx - myy)};
    ShIrradiance sh;
    for (int i = 0; i < kShCoefficientCount; ++i)
        sh.coefficients[i] = glm::vec3(clampedCosineFactor(kBand[i]) * radianceSh[i]);
    return sh;
}

ShIrradiance uniformEnvironment(const glm::vec3& radiance) {
    // L_00 = ∫ L Y00 dω = 4π·Y00·L, the other L_lm vanish; E = Â_0·Y00·L_00 = π·L.
    ShIrradiance sh;
    sh.coefficients[0] = glm::vec3(kPi * 4.0 * kPi * kY00 * glm::dvec3(radiance));
    return sh;
}

std::array<glm::vec3, 9> shaderCoefficients(const ShIrradiance& sh) {
    std::array<glm::vec3, 9> k{};
    for (int i = 0; i < kShCoefficientCount; ++i)
        k[i] = glm::vec3(kBasisConstant[i] * glm::dvec3(sh.coefficients[i]));
    return k;
}

glm::vec3 evaluateShaderForm(const std::array<glm::vec3, 9>& k, const glm::vec3& n) {
    // Keep this identical to shIrradiance() in shaders/common/sh_irradiance.glsl.
    const glm::vec3 e = k[0] + k[1] * n.y + k[2] * n.z + k[3] * n.x + k[4] * (n.x * n.y) +
                        k[5] * (n.y * n.z) + k[6] * (3.0f * n.z * n.z - 1.0f) + k[7] * (n.x * n.z) +
                        k[8] * (n.x * n.x - n.y * n.y);
    return glm::max(e, glm::vec3(0.0f));
}

glm::vec3 evaluate(const ShIrradiance& sh, const glm::vec3& normalWorld) {
    return evaluateShaderForm(shaderCoefficients(sh), normalWorld);
}

}  // namespace dermis::physics
