#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "dermis/physics/Brdf.h"
#include "dermis/physics/Luts.h"

using namespace dermis::physics;

namespace {

// An independent reference for T_spec: the definition itself, ∫ f_KSK (N·ω) dω over
// ω = (θ, φ) on the hemisphere, by composite 8-point Gauss–Legendre in θ and φ. It calls
// kskSpecular directly, so it shares nothing with specularAlbedoT's half-vector
// quadrature. Away from grazing the integrand is smooth and this converges to ~1e-12.
double referenceAlbedoT(double c, double m, double f0, int panels) {
    static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                    0.9602898564975363};
    static constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                    0.1012285362903763};
    auto gauss = [&](double a, double b, auto&& f) {
        const double h = (b - a) / panels;
        double sum = 0.0;
        for (int p = 0; p < panels; ++p) {
            const double mid = a + (p + 0.5) * h;
            for (int k = 0; k < 4; ++k)
                sum += w[k] * (f(mid - x[k] * h / 2) + f(mid + x[k] * h / 2));
        }
        return sum * h / 2;
    };
    const glm::dvec3 N{0, 0, 1}, V{std::sqrt(1 - c * c), 0, c};
    return 2.0 * gauss(0.0, std::numbers::pi / 2, [&](double theta) {
               const double st = std::sin(theta), ct = std::cos(theta);
               return gauss(0.0, std::numbers::pi, [&](double phi) {
                   const glm::dvec3 L{st * std::cos(phi), st * std::sin(phi), ct};
                   return kskSpecular(N, V, L, m, f0) * ct * st;
               });
           });
}

constexpr int kTableSize = 64;

// The default ρdt table, computed once for all tests (≈ 1.5 s).
const std::vector<float>& rhoDtTable() {
    static const std::vector<float> table = computeRhoDtTable(kTableSize);
    return table;
}

}  // namespace

TEST(BeckmannLut, EncodeDecodeRoundTrip) {
    for (double ph : {1e-6, 1e-3, 0.5, 1.0, 11.1, 400.0, 1024.0})
        EXPECT_NEAR(decodeBeckmannLut(encodeBeckmann(ph)) / ph, 1.0, 1e-12) << ph;
    EXPECT_DOUBLE_EQ(encodeBeckmann(1.0), 0.5);
    EXPECT_DOUBLE_EQ(encodeBeckmann(0.0), 0.0);
    EXPECT_DOUBLE_EQ(encodeBeckmann(5000.0), 1.0);  // saturates above 1024 (technique §5.2)
    EXPECT_DOUBLE_EQ(decodeBeckmannLut(1.0), 1024.0);
}

TEST(BeckmannLut, LayoutIsTexelCentresRowsByRoughness) {
    const int size = 16;
    const auto lut = computeBeckmannLut(size);
    ASSERT_EQ(lut.size(), 256u);
    // Texel (i, j) holds c = (i + ½)/size, m = (j + ½)/size; row 0 is the smallest m.
    for (int j : {0, 5, 15})
        for (int i : {0, 7, 15})
            EXPECT_FLOAT_EQ(
                lut[j * size + i],
                static_cast<float>(encodeBeckmann(beckmannPH((i + 0.5) / size, (j + 0.5) / size))));
    // Bilinear lookups at texel centres return the texel.
    EXPECT_NEAR(sampleTable(lut, size, 7.5 / size, 5.5 / size), lut[5 * size + 7], 1e-7);
}

TEST(BeckmannLut, BilinearErrorAt512) {
    // Error of decode(bilinear(LUT)) against P_H over c ∈ [0.2, 1], m ∈ [0.05, 1], relative
    // to P_H where P_H ≥ 1e-3 of the lobe's peak 1/m² (below that a relative error is
    // meaningless: the tail underflows). Float storage; an 8-bit texture adds up to ~9 %.
    const int size = 512;
    const auto lut = computeBeckmannLut(size);
    const double lastCentre = 1.0 - 0.5 / size;
    double interior = 0.0, full = 0.0;
    for (int a = 0; a <= 800; ++a) {
        for (int b = 0; b <= 190; ++b) {
            const double c = 0.2 + 0.8 * a / 800.0, m = 0.05 + 0.95 * b / 190.0;
            const double ph = beckmannPH(c, m);
            if (ph < 1e-3 / (m * m)) continue;
            const double rel = std::abs(decodeBeckmannLut(sampleTable(lut, size, c, m)) / ph - 1);
            full = std::max(full, rel);
            if (c <= lastCentre) interior = std::max(interior, rel);
        }
    }
    std::cout << "[ beckmann ] 512² bilinear, max relative error: " << interior
              << " for c <= 1 - 0.5/512, " << full << " up to c = 1\n";
    // Between texel centres: 2.94 % at m = 0.05 next to the peak, where 1 texel spans
    // 1.6 units of tan²α/m² (measured 0.0294).
    EXPECT_LT(interior, 0.03);
    // Up to c = 1 the lookup clamps to the last texel centre, c = 1 − 1/1024: the peak reads
    // exp(−tan²α/m²) low, 54 % at m = 0.05, 8 % at 0.15, 1.8 % at 0.3 (measured 0.541).
    EXPECT_LT(full, 0.55);
    EXPECT_NEAR(decodeBeckmannLut(sampleTable(lut, size, 1.0, 0.3)) * 0.09, 1.0 - 0.0177, 1e-3);
}

TEST(SampleTable, BilinearWithClampToEdge) {
    // A 2 × 2 table: centres at 0.25 and 0.75.
    const std::vector<float> t{0.0f, 1.0f, 2.0f, 3.0f};
    EXPECT_DOUBLE_EQ(sampleTable(t, 2, 0.25, 0.25), 0.0);
    EXPECT_DOUBLE_EQ(sampleTable(t, 2, 0.75, 0.75), 3.0);
    EXPECT_DOUBLE_EQ(sampleTable(t, 2, 0.5, 0.25), 0.5);
    EXPECT_DOUBLE_EQ(sampleTable(t, 2, 0.5, 0.5), 1.5);
    EXPECT_DOUBLE_EQ(sampleTable(t, 2, 0.0, 0.0), 0.0);     // clamped to texel (0, 0)
    EXPECT_DOUBLE_EQ(sampleTable(t, 2, 1.0, 0.25), 1.0);    // clamped to texel (1, 0)
    EXPECT_DOUBLE_EQ(sampleTable(t, 2, 0.375, 1.0), 2.25);  // row 1, a quarter of the way
}

TEST(SpecularAlbedo, MatchesBruteForceDefinition) {
    // Quadrature error of the half-vector scheme at its defaults (256²) against the
    // definition integrated over ω (converged to 1e-9 with 64 panels here). Measured
    // ≤ 4e-6 relative at these points.
    for (double m : {0.1, 0.3, 0.6, 1.0}) {
        for (double c : {0.15, 0.4, 0.7, 1.0}) {
            const double reference = referenceAlbedoT(c, m, kSkinF0, 64);
            EXPECT_NEAR(specularAlbedoT(c, m, kSkinF0) / reference, 1.0, 1e-5)
                << "c = " << c << ", m = " << m;
        }
    }
}

TEST(SpecularAlbedo, AccurateNearGrazing) {
    // At c = 0.05 the reference needs many more panels (the pole of 1/(h·h) at ω = −V sits
    // just below the horizon); the half-vector scheme does not (measured ≤ 8e-7).
    for (double m : {0.15, 0.45}) {
        const double reference = referenceAlbedoT(0.05, m, kSkinF0, 160);
        EXPECT_NEAR(specularAlbedoT(0.05, m, kSkinF0) / reference, 1.0, 1e-4) << "m = " << m;
    }
}

TEST(SpecularAlbedo, SpecTable) {
    // technique §4.4's T_spec table (F0 = 0.028), printed to 3 decimals.
    const double roughness[3] = {0.15, 0.30, 0.45};
    const double cosines[5] = {1.0, 0.7, 0.4, 0.2, 0.1};
    const double spec[3][5] = {{0.086, 0.096, 0.292, 0.713, 1.072},
                               {0.080, 0.091, 0.211, 0.477, 0.763},
                               {0.070, 0.079, 0.163, 0.363, 0.595}};
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 5; ++k)
            EXPECT_NEAR(specularAlbedoT(cosines[k], roughness[r], 0.028), spec[r][k], 0.0006)
                << "m = " << roughness[r] << ", c = " << cosines[k];
}

TEST(SpecularAlbedo, Limits) {
    // Normal incidence, smooth: T → π·F0 (technique §4.4: T/π ≈ F0).
    EXPECT_NEAR(specularAlbedoT(1.0, 0.02, kSkinF0) / std::numbers::pi, kSkinF0, 2e-4);
    EXPECT_NEAR(specularAlbedoT(1.0, 0.3, kSkinF0) / std::numbers::pi, 0.0255, 5e-4);
    // Grazing, smooth: F → 1 and the whole lobe stays above the horizon: T → π.
    EXPECT_NEAR(specularAlbedoT(0.2, 0.01, kSkinF0) / std::numbers::pi,
                fresnelSchlick(0.2, kSkinF0), 2e-3);
    // Rising towards grazing for every skin-like m.
    for (double m : {0.15, 0.3, 0.45, 0.8}) {
        double previous = specularAlbedoT(0.7, m, kSkinF0, 64, 64);
        for (double c : {0.5, 0.3, 0.2, 0.1, 0.05}) {
            const double t = specularAlbedoT(c, m, kSkinF0, 64, 64);
            EXPECT_GT(t, previous) << "c = " << c << ", m = " << m;
            previous = t;
        }
    }
    // f0 enters linearly through Schlick: T(f0) = T(0) + f0 (T(1) − T(0)).
    const double t0 = specularAlbedoT(0.5, 0.3, 0.0), t1 = specularAlbedoT(0.5, 0.3, 1.0);
    EXPECT_NEAR(specularAlbedoT(0.5, 0.3, 0.028), t0 + 0.028 * (t1 - t0), 1e-12);
}

TEST(RhoDtTable, RangeAndLayout) {
    const auto& table = rhoDtTable();
    ASSERT_EQ(table.size(), static_cast<size_t>(kTableSize * kTableSize));
    const auto [lo, hi] = std::minmax_element(table.begin(), table.end());
    std::cout << "[ rho_dt ] 64² table T range: " << *lo << " … " << *hi << "\n";
    // Smallest at normal incidence with m = 1 (T(0.992, 0.992) ≈ 0.0329); largest at the
    // grazing, smoothest corner (T(0.023, 0.0078) ≈ 2.61, ≤ π).
    EXPECT_NEAR(*lo, 0.0329, 5e-4);
    EXPECT_NEAR(*hi, 2.612, 5e-3);
    EXPECT_LT(*hi, std::numbers::pi);
    // Texel (i, j) = T((i + ½)/64, (j + ½)/64).
    EXPECT_NEAR(table[20 * kTableSize + 40],
                specularAlbedoT(40.5 / kTableSize, 20.5 / kTableSize, 0.02778), 5e-5);
}

TEST(RhoDtTable, BilinearLookupMatchesDirectEvaluation) {
    // Between texel centres, for c, m ≥ 0.1 (what lit skin uses): measured max 1.5e-3
    // absolute, 0.15 % relative (at c ≈ 0.11, m ≈ 0.13, where T curves fastest). Closer
    // to c = 0 the table is coarse (17 % at c = 0, m = 0.05), but there ρdt multiplies
    // N·L ≈ 0.
    const auto& table = rhoDtTable();
    double worst = 0.0;
    for (double m = 0.1; m <= 1.0; m += 0.0917) {
        for (double c = 0.1; c <= 1.0; c += 0.0613) {
            const double direct = specularAlbedoT(c, m, 0.02778);
            worst = std::max(worst, std::abs(sampleTable(table, kTableSize, c, m) - direct));
        }
    }
    EXPECT_LT(worst, 2e-3);
}

TEST(RhoDt, ClampedEnergyFactor) {
    const auto& table = rhoDtTable();
    // Normal incidence, ρs = 0.18, m = 0.3: 1 − 0.18·0.080 (technique §4.4: "under 2 %").
    const double normal = rhoDt(1.0, 0.3, 0.18, table, kTableSize);
    EXPECT_NEAR(normal, 1.0 - 0.18 * 0.0800, 2e-3);
    EXPECT_GT(normal, 0.98);
    // Grazing darkening of 10–15 % for ρs ≈ 0.18 (technique §4.4).
    EXPECT_NEAR(rhoDt(0.1, 0.3, 0.18, table, kTableSize), 1.0 - 0.18 * 0.762, 3e-3);
    // T > 1 at grazing for small m: the factor clamps at 0 instead of going negative.
    EXPECT_GT(specularAlbedoT(0.05, 0.05, kSkinF0), 1.0);
    EXPECT_EQ(rhoDt(0.05, 0.05, 1.0, table, kTableSize), 0.0);
    EXPECT_EQ(rhoDtExact(0.05, 0.05, 1.0, kSkinF0), 0.0);
    // Over the whole table with ρs = 1 the factor stays in [0, 1] and does clamp somewhere.
    int clamped = 0;
    for (int j = 0; j < kTableSize; ++j) {
        for (int i = 0; i < kTableSize; ++i) {
            const double f =
                rhoDt((i + 0.5) / kTableSize, (j + 0.5) / kTableSize, 1.0, table, kTableSize);
            EXPECT_GE(f, 0.0);
            EXPECT_LT(f, 1.0);
            clamped += f == 0.0;
        }
    }
    EXPECT_GT(clamped, 0);
    EXPECT_NEAR(rhoDtExact(0.7, 0.3, 0.18, kSkinF0),
                1.0 - 0.18 * specularAlbedoT(0.7, 0.3, kSkinF0), 1e-12);
}
