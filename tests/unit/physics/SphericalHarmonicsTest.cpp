#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/physics/SphericalHarmonics.h"

using namespace dermis::physics;

// Real-file checks (shared/assets/hdri/*.hdr) need dermis_io, which this suite does not
// link: they belong to the renderer's tests (docs/environment.md, "Testing").

namespace {

constexpr double kPi = std::numbers::pi;

struct Map {
    int width = 0, height = 0;
    std::vector<float> rgb;  // row 0 = top
    void set(int col, int row, glm::vec3 L) {
        float* p = &rgb[(size_t(row) * width + col) * 3];
        p[0] = L.r, p[1] = L.g, p[2] = L.b;
    }
};

// Radiance per texel from its (column, row).
Map makeMap(int width, int height, const std::function<glm::vec3(int, int)>& radiance) {
    Map m{width, height, std::vector<float>(size_t(width) * height * 3)};
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c) m.set(c, r, radiance(c, r));
    return m;
}

ShIrradiance project(const Map& m, const EquirectFrame& frame = {}) {
    return projectEquirect(m.rgb, m.width, m.height, frame);
}

// Solid angle of a texel in row `row` of an H-row map: Δφ·(cosθ_top − cosθ_bottom).
double texelSolidAngle(int width, int height, int row) {
    return 2.0 * kPi / width * (std::cos(kPi * row / height) - std::cos(kPi * (row + 1) / height));
}

// Unit normals spread over the sphere (Fibonacci lattice) plus the six axes.
std::vector<glm::vec3> sphereNormals(int count = 300) {
    std::vector<glm::vec3> n = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double y = 1.0 - 2.0 * (i + 0.5) / count, r = std::sqrt(1.0 - y * y);
        n.push_back(glm::vec3(glm::dvec3(r * std::cos(golden * i), y, r * std::sin(golden * i))));
    }
    return n;
}

// An independent copy of the basis, with R&H 2001's printed constants (eq. 3).
double basisRH(int i, glm::dvec3 n) {
    const double x = n.x, y = n.y, z = n.z;
    switch (i) {
        case 0:
            return 0.282095;
        case 1:
            return 0.488603 * y;
        case 2:
            return 0.488603 * z;
        case 3:
            return 0.488603 * x;
        case 4:
            return 1.092548 * x * y;
        case 5:
            return 1.092548 * y * z;
        case 6:
            return 0.315392 * (3.0 * z * z - 1.0);
        case 7:
            return 1.092548 * x * z;
        default:
            return 0.546274 * (x * x - y * y);
    }
}

glm::dvec3 rotateY(glm::dvec3 v, double deg) {
    const double a = deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
    return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

// The order-2 SH irradiance of a point light of power LΩ at angle γ (c = cosγ) before the
// clamp: LΩ·Σ_l Â_l (2l+1)/(4π) P_l(c) = LΩ·(1/4 + c/2 + (5/16)·(3c² − 1)/2).
double pointLightKernel(double c) {
    return 0.25 + 0.5 * c + 5.0 / 32.0 * (3.0 * c * c - 1.0);
}

}  // namespace

TEST(Equirect, ConventionAxes) {
    auto expectDir = [](glm::dvec3 got, glm::dvec3 want, const char* what) {
        EXPECT_NEAR(glm::length(got - want), 0.0, 1e-12) << what;
    };
    expectDir(equirectDirection(0.5, 0.5), {0, 0, -1}, "image centre faces -Z");
    expectDir(equirectDirection(0.75, 0.5), {1, 0, 0}, "u = 3/4 faces +X");
    expectDir(equirectDirection(0.25, 0.5), {-1, 0, 0}, "u = 1/4 faces -X");
    expectDir(equirectDirection(0.0, 0.5), {0, 0, 1}, "left edge faces +Z");
    expectDir(equirectDirection(0.3, 0.0), {0, 1, 0}, "top row is up");
    expectDir(equirectDirection(0.3, 1.0), {0, -1, 0}, "bottom row is down");
    // Not mirrored: from the centre, increasing u turns right (forward × up).
    const glm::dvec3 forward = equirectDirection(0.5, 0.5);
    const glm::dvec3 step = equirectDirection(0.5 + 1e-6, 0.5) - forward;
    EXPECT_GT(glm::dot(step, glm::cross(forward, glm::dvec3(0, 1, 0))), 0.0);
    // rotationYDeg turns counter-clockwise seen from above: the centre goes −Z → −X → +Z.
    expectDir(equirectDirection(0.5, 0.5, {.rotationYDeg = 90}), {-1, 0, 0}, "centre at 90°");
    expectDir(equirectDirection(0.5, 0.5, {.rotationYDeg = 180}), {0, 0, 1}, "centre at 180°");
}

TEST(Equirect, UvRoundTrip) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (double deg : {0.0, 33.0, -200.0, 720.0}) {
        for (int i = 0; i < 200; ++i) {
            const double u = unit(rng), v = 0.01 + 0.98 * unit(rng);
            const glm::dvec2 uv = equirectUv(equirectDirection(u, v, {deg}), {deg});
            EXPECT_NEAR(std::remainder(uv.x - u, 1.0), 0.0, 1e-12) << deg;
            EXPECT_NEAR(uv.y, v, 1e-12) << deg;
            EXPECT_GE(uv.x, 0.0);
            EXPECT_LT(uv.x, 1.0);
        }
    }
}

TEST(ShIrradiance, UniformEnvironmentGivesPiTimesRadiance) {
    const glm::vec3 L{0.2f, 1.5f, 3.0f};
    // Exact at any resolution (closed-form texel integrals), even 4 × 2.
    for (auto [w, h] : {std::pair{4, 2}, {7, 5}, {64, 32}, {1024, 512}}) {
        for (double deg : {0.0, 41.0}) {
            const ShIrradiance sh = project(makeMap(w, h, [&](int, int) { return L; }), {deg});
            for (glm::vec3 n : sphereNormals()) {
                const glm::vec3 E = evaluate(sh, n);
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(E[c], kPi * L[c], 1e-5 * kPi * L[c]) << w << "x" << h << " c" << c;
            }
        }
    }
    for (glm::vec3 n : sphereNormals(50)) {
        const glm::vec3 E = evaluate(uniformEnvironment(L), n);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(E[c], kPi * L[c], 1e-6 * kPi * L[c]);
    }
}

TEST(ShIrradiance, SkyHemisphereIsExactAtOrderTwo) {
    // L = 1 for y > 0 (rows 0 .. H/2 − 1, row 0 = top), 0 below. The exact irradiance is the
    // isotropic-sky view factor E(n) = π(1 + n_y)/2: π up, π/2 horizontal, 0 down. It has no
    // band above l = 1 (the step minus ½ is odd in y, so only odd l; Â_l = 0 for odd l ≥ 3),
    // so order-2 SH has NO truncation error here: we measure < 1e-6 (float rounding).
    const int w = 128, h = 64;
    const ShIrradiance sh = project(
        makeMap(w, h, [&](int, int r) { return r < h / 2 ? glm::vec3(1.0f) : glm::vec3(0.0f); }));
    EXPECT_NEAR(evaluate(sh, {0, 1, 0}).g, kPi, 1e-5);
    EXPECT_NEAR(evaluate(sh, {0, -1, 0}).g, 0.0, 1e-5);
    EXPECT_NEAR(evaluate(sh, {1, 0, 0}).g, kPi / 2, 1e-5);
    EXPECT_NEAR(evaluate(sh, {0, 0, -1}).g, kPi / 2, 1e-5);
    double maxErr = 0.0;
    for (glm::vec3 n : sphereNormals()) {
        const double err = std::abs(evaluate(sh, n).r - kPi * (1.0 + n.y) / 2.0);
        maxErr = std::max(maxErr, err);
    }
    EXPECT_LT(maxErr, 1e-5 * kPi);
    // The l = 2 coefficients vanish (up to rounding): nothing to ring.
    for (int i = 4; i < 9; ++i) EXPECT_NEAR(sh.coefficients[i].r, 0.0, 1e-6) << i;
}

TEST(ShIrradiance, SmallLightFollowsTheOrderTwoKernel) {
    // One bright texel of solid angle Ω and radiance L from direction d. Exact irradiance:
    // L·Ω·max(n·d, 0). Order-2 SH gives L·Ω·K(n·d) with K(c) = 1/4 + c/2 + (5/32)(3c² − 1):
    // K(1) = 1.0625 (6.25 % too bright facing the light), K(0) = 0.09375 (the largest
    // error, 9.4 % of the peak, at the terminator), K(−1) = 0.0625, minimum −0.0396 at
    // c = −8/15 (clamped to 0). The texel's finite size (1.4° here) shifts this by < 1e-3.
    const int w = 256, h = 128, col = 100, row = 40;
    const float radiance = 1000.0f;
    Map m = makeMap(w, h, [](int, int) { return glm::vec3(0.0f); });
    m.set(col, row, glm::vec3(radiance));
    const ShIrradiance sh = project(m);
    const double power = radiance * texelSolidAngle(w, h, row);  // L·Ω
    const glm::dvec3 d = equirectDirection((col + 0.5) / w, (row + 0.5) / h);

    EXPECT_NEAR(evaluate(sh, glm::vec3(d)).r / power, 1.0625, 1e-3);
    double maxKernelDiff = 0.0, maxErrVsExact = 0.0;
    for (glm::vec3 n : sphereNormals(1000)) {
        const double c = glm::dot(glm::dvec3(n), d);
        const double e = evaluate(sh, n).r / power;
        maxKernelDiff = std::max(maxKernelDiff, std::abs(e - std::max(pointLightKernel(c), 0.0)));
        maxErrVsExact = std::max(maxErrVsExact, std::abs(e - std::max(c, 0.0)));
    }
    EXPECT_LT(maxKernelDiff, 1e-3);
    EXPECT_NEAR(maxErrVsExact, 0.09375, 2e-3);  // R&H's ~9 % worst case for a point light
    // Behind the light the negative ring is clamped away.
    const double cMin = -8.0 / 15.0;
    const glm::dvec3 side = glm::normalize(glm::cross(d, glm::dvec3(0, 1, 0)));
    const glm::vec3 nMin(cMin * d + std::sqrt(1.0 - cMin * cMin) * side);
    EXPECT_LT(pointLightKernel(cMin), -0.039);
    EXPECT_EQ(evaluate(sh, nMin).r, 0.0f);
    EXPECT_NEAR(evaluate(sh, glm::vec3(-d)).r / power, 0.0625, 1e-3);
}

TEST(ShIrradiance, RotationTurnsTheEnvironment) {
    // Four texels around the image centre: a small light from −Z in the map's frame.
    const int w = 64, h = 32;
    Map m = makeMap(w, h, [](int, int) { return glm::vec3(0.01f); });
    for (int c : {w / 2 - 1, w / 2})
        for (int r : {h / 2 - 1, h / 2}) m.set(c, r, glm::vec3(50.0f, 40.0f, 30.0f));
    const ShIrradiance base = project(m);
    const glm::vec3 peak = evaluate(base, {0, 0, -1});
    EXPECT_GT(peak.r, 10.0f * evaluate(base, {0, 0, 1}).r);
    struct Case {
        double deg;
        glm::vec3 facing;
    };
    for (Case k : {Case{90, {-1, 0, 0}}, Case{180, {0, 0, 1}}, Case{-90, {1, 0, 0}}}) {
        const glm::vec3 e = evaluate(project(m, {k.deg}), k.facing);
        EXPECT_NEAR(e.r, peak.r, 1e-4 * peak.r) << k.deg;
        EXPECT_NEAR(e.b, peak.b, 1e-4 * peak.b) << k.deg;
    }
    // In general E_α(n) = E_0(R_y(−α)·n), for any α (not only multiples of a texel).
    for (double deg : {37.5, -123.0, 400.0}) {
        const ShIrradiance rotated = project(m, {deg});
        for (glm::vec3 n : sphereNormals(100)) {
            const glm::vec3 want = evaluate(base, glm::vec3(rotateY(glm::dvec3(n), -deg)));
            const glm::vec3 got = evaluate(rotated, n);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-4 * peak[c]) << deg;
        }
    }
}

TEST(ShIrradiance, ClosedFormMatchesQuadrature) {
    // The closed-form texel integrals against brute-force midpoint quadrature (sinθ dθ dφ,
    // 48 × 48 samples per texel) with the independently written basis, for a random map.
    const int w = 8, h = 4, sub = 48;
    const double deg = 30.0;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> value(0.0f, 2.0f);
    const Map m =
        makeMap(w, h, [&](int, int) { return glm::vec3(value(rng), value(rng), value(rng)); });
    const ShIrradiance sh = project(m, {deg});
    std::array<glm::dvec3, 9> want{};
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            const float* p = &m.rgb[(size_t(r) * w + c) * 3];
            const glm::dvec3 L{p[0], p[1], p[2]};
            for (int i = 0; i < sub; ++i)
                for (int j = 0; j < sub; ++j) {
                    const double u = (c + (j + 0.5) / sub) / w, v = (r + (i + 0.5) / sub) / h;
                    const double dOmega =
                        std::sin(kPi * v) * (kPi / (h * sub)) * (2 * kPi / (w * sub));
                    const glm::dvec3 dir = equirectDirection(u, v, {deg});
                    for (int k = 0; k < 9; ++k) want[k] += L * basisRH(k, dir) * dOmega;
                }
        }
    const double factor[9] = {kPi,     2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4,
                              kPi / 4, kPi / 4,     kPi / 4,     kPi / 4};
    for (int k = 0; k < 9; ++k)
        for (int c = 0; c < 3; ++c)
            // Midpoint error ~ (Δθ/sub)²; the printed constants are 6 digits.
            EXPECT_NEAR(sh.coefficients[k][c], factor[k] * want[k][c], 2e-4) << k << " c" << c;
}

TEST(ShIrradiance, ShaderFormIsTheBasisSumAndTheRHPolynomial) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> coef(-1.0f, 1.0f);
    ShIrradiance sh;
    for (auto& c : sh.coefficients) c = glm::vec3(coef(rng), coef(rng), coef(rng));
    sh.coefficients[0] += glm::vec3(3.0f);  // mostly positive, so the clamp rarely acts
    const auto k = shaderCoefficients(sh);
    // R&H 2001 eq. 13, in radiance coefficients L_lm = coefficients / Â_l.
    const double c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
    for (glm::vec3 nf : sphereNormals(200)) {
        const glm::dvec3 n(nf);
        const double x = n.x, y = n.y, z = n.z;
        const glm::vec3 got = evaluateShaderForm(k, nf);
        EXPECT_EQ(got, evaluate(sh, nf));
        for (int ch = 0; ch < 3; ++ch) {
            double basisSum = 0.0;
            for (int i = 0; i < 9; ++i) basisSum += sh.coefficients[i][ch] * basisRH(i, n);
            auto Llm = [&](int i) {
                return sh.coefficients[i][ch] / (i == 0 ? kPi : i < 4 ? 2 * kPi / 3 : kPi / 4);
            };
            const double rh = c1 * Llm(8) * (x * x - y * y) + c3 * Llm(6) * z * z + c4 * Llm(0) -
                              c5 * Llm(6) +
                              2 * c1 * (Llm(4) * x * y + Llm(7) * x * z + Llm(5) * y * z) +
                              2 * c2 * (Llm(3) * x + Llm(1) * y + Llm(2) * z);
            EXPECT_NEAR(got[ch], std::max(basisSum, 0.0), 2e-5);
            EXPECT_NEAR(got[ch], std::max(rh, 0.0), 2e-5);
        }
    }
}

TEST(ShIrradiance, StudioLikeMapWithinTheRHErrorRange) {
    // A smooth sky gradient, a warm ground, a 12°-wide soft box and a 4°-wide key light:
    // the order-2 irradiance against the exact E = Σ L·Ω·max(n·ω, 0) over all texels. We
    // measure a mean |error| of 0.67 % and a max of 2.1 % of the largest E (R&H report
    // ~1 % average, < 5 % max for their maps). A map whose light comes from a few tiny
    // sources approaches the point-light worst case, 9.4 % of the peak (test above;
    // studio_small_03: 9.4 %, docs/environment.md).
    const int w = 128, h = 64;
    const glm::dvec3 key = glm::normalize(glm::dvec3(0.6, 0.5, 0.62));
    const glm::dvec3 box = glm::normalize(glm::dvec3(-0.7, 0.3, 0.65));
    const Map m = makeMap(w, h, [&](int c, int r) {
        const glm::dvec3 d = equirectDirection((c + 0.5) / w, (r + 0.5) / h);
        glm::dvec3 L =
            d.y > 0 ? glm::dvec3(0.3, 0.4, 0.6) * (0.5 + 0.5 * d.y) : glm::dvec3(0.15, 0.1, 0.05);
        if (glm::dot(d, box) > std::cos(6.0 * kPi / 180)) L += glm::dvec3(4.0);
        if (glm::dot(d, key) > std::cos(2.0 * kPi / 180)) L += glm::dvec3(60.0, 55.0, 50.0);
        return glm::vec3(L);
    });
    const ShIrradiance sh = project(m);
    const std::vector<glm::vec3> normals = sphereNormals(400);
    std::vector<double> exact(normals.size(), 0.0);
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            const double LOmega = m.rgb[(size_t(r) * w + c) * 3] * texelSolidAngle(w, h, r);
            const glm::dvec3 d = equirectDirection((c + 0.5) / w, (r + 0.5) / h);
            for (size_t i = 0; i < normals.size(); ++i)
                exact[i] += LOmega * std::max(glm::dot(glm::dvec3(normals[i]), d), 0.0);
        }
    const double peak = *std::max_element(exact.begin(), exact.end());
    double sumErr = 0.0, maxErr = 0.0;
    for (size_t i = 0; i < normals.size(); ++i) {
        const double err = std::abs(evaluate(sh, normals[i]).r - exact[i]) / peak;
        sumErr += err;
        maxErr = std::max(maxErr, err);
    }
    const double meanErr = sumErr / normals.size();
    RecordProperty("mean_error", std::to_string(meanErr));
    RecordProperty("max_error", std::to_string(maxErr));
    EXPECT_LT(meanErr, 0.01) << "max " << maxErr;
    EXPECT_LT(maxErr, 0.03) << "mean " << meanErr;
}

TEST(ShIrradiance, RejectsBadInput) {
    const std::vector<float> one(3, 1.0f);
    auto expectError = [](auto&& call, const std::string& fragment) {
        try {
            call();
            ADD_FAILURE() << "no error; expected one containing '" << fragment << "'";
        } catch (const dermis::Error& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    expectError([&] { projectEquirect({}, 0, 0); }, "environment map: empty image (0 x 0");
    expectError([&] { projectEquirect(one, 1, 0, {}, "sky.hdr"); }, "sky.hdr: empty image");
    expectError([&] { projectEquirect(one, 2, 1); }, "expected 2 x 1 x 3 = 6 floats");
    std::vector<float> bad(2 * 2 * 3, 1.0f);
    bad[(1 * 2 + 1) * 3 + 2] = std::nanf("");
    expectError([&] { projectEquirect(bad, 2, 2); }, "texel (1, 1) blue is nan");
    bad[(1 * 2 + 1) * 3 + 2] = 1.0f;
    bad[1] = INFINITY;
    expectError([&] { projectEquirect(bad, 2, 2); }, "texel (0, 0) green is inf");
    expectError([&] { projectEquirect(one, 1, 1, {.rotationYDeg = NAN}); }, "rotationYDeg");
}
