#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "dermis/physics/Brdf.h"
#include "dermis/physics/Luts.h"

using namespace dermis::physics;

namespace {

const glm::dvec3 kNormal{0.0, 0.0, 1.0};

// Unit direction at polar angle thetaRad from +z, azimuth phiRad from +x.
glm::dvec3 direction(double thetaRad, double phiRad) {
    return {std::sin(thetaRad) * std::cos(phiRad), std::sin(thetaRad) * std::sin(phiRad),
            std::cos(thetaRad)};
}

double deg(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}

}  // namespace

TEST(Beckmann, PeakIsOneOverMSquared) {
    // c = 1: tan α = 0, P_H = 1/m² (technique §5.1, no 1/π).
    for (double m : {0.05, 0.15, 0.3, 1.0}) EXPECT_NEAR(beckmannPH(1.0, m), 1.0 / (m * m), 1e-9);
}

TEST(Beckmann, MatchesClosedFormOffPeak) {
    // α = 30°, m = 0.3: tan²α = 1/3, c⁴ = 9/16 → P_H = exp(−(1/3)/0.09)/(0.09·9/16).
    EXPECT_NEAR(beckmannPH(std::cos(deg(30)), 0.3), std::exp(-1.0 / 0.27) / (0.09 * 0.5625), 1e-12);
    // α = 60°, m = 0.5: tan²α = 3, c⁴ = 1/16 → exp(−12)/(0.25/16).
    EXPECT_NEAR(beckmannPH(0.5, 0.5), std::exp(-12.0) * 64.0, 1e-12);
}

TEST(Beckmann, ZeroForHalfVectorsBelowTheSurface) {
    EXPECT_EQ(beckmannPH(0.0, 0.3), 0.0);
    EXPECT_EQ(beckmannPH(-0.5, 0.3), 0.0);
    EXPECT_NEAR(beckmannPH(1.0 + 1e-12, 0.3), 1.0 / 0.09, 1e-6);  // rounding above 1
}

TEST(Beckmann, NormalisedNdfIntegratesToOne) {
    // ∫ (P_H/π) cosα dω = 1: checks that P_H is exactly π × the normalised Beckmann NDF.
    for (double m : {0.1, 0.3, 0.7}) {
        const int n = 20000;
        const double dTheta = (std::numbers::pi / 2) / n;
        double sum = 0.0;
        for (int i = 0; i < n; ++i) {
            const double theta = (i + 0.5) * dTheta;
            sum += beckmannPH(std::cos(theta), m) * std::cos(theta) * std::sin(theta);
        }
        EXPECT_NEAR(2.0 * sum * dTheta, 1.0, 1e-6) << "m = " << m;  // 2π/π
    }
}

TEST(Fresnel, SchlickEndPoints) {
    EXPECT_DOUBLE_EQ(fresnelSchlick(1.0, 0.028), 0.028);
    EXPECT_DOUBLE_EQ(fresnelSchlick(0.0, 0.028), 1.0);
    // cos = 0.5: 0.028 + 0.972 · 0.5⁵.
    EXPECT_NEAR(fresnelSchlick(0.5, 0.028), 0.028 + 0.972 / 32.0, 1e-15);
}

TEST(Fresnel, F0OfSkin) {
    EXPECT_NEAR(f0FromIor(1.4), 0.0277777777777778, 1e-15);
    EXPECT_NEAR(kSkinF0, f0FromIor(1.4), 1e-15);
    EXPECT_NEAR(f0FromIor(1.5), 0.04, 1e-15);
}

TEST(Ksk, NormalIncidence) {
    // N = V = L: h = 2N, h·h = 4, P_H = 1/m², F = f0 → f = f0/(4m²).
    EXPECT_NEAR(kskSpecular(kNormal, kNormal, kNormal, 0.3, 0.028), 0.028 / (4 * 0.09), 1e-12);
}

TEST(Ksk, HandComputedOffSpecular) {
    // V at 40°, L at 20° on the other side in the same plane: H at 10° from N,
    // V·H = cos 30°, h·h = 2(1 + L·V) = 2(1 + cos 60°) = 3.
    const glm::dvec3 V = direction(deg(40), 0.0), L = direction(deg(20), std::numbers::pi);
    const double m = 0.3, f0 = 0.028;
    const double c = std::cos(deg(10)), t2 = std::pow(std::tan(deg(10)), 2.0);
    const double ph = std::exp(-t2 / (m * m)) / (m * m * std::pow(c, 4.0));
    const double f = f0 + (1 - f0) * std::pow(1 - std::cos(deg(30)), 5.0);
    EXPECT_NEAR(kskSpecular(kNormal, V, L, m, f0), ph * f / 3.0, 1e-12);
}

TEST(Ksk, ZeroBelowTheHorizonAndSymmetric) {
    const glm::dvec3 V = direction(deg(60), 0.0);
    EXPECT_EQ(kskSpecular(kNormal, V, direction(deg(95), std::numbers::pi), 0.3, 0.028), 0.0);
    EXPECT_EQ(kskSpecular(kNormal, V, -V, 0.3, 0.028), 0.0);
    // Reciprocity, which the ρdt table relies on (Luts.h).
    const glm::dvec3 L = direction(deg(35), 2.0);
    EXPECT_NEAR(kskSpecular(kNormal, V, L, 0.3, 0.028), kskSpecular(kNormal, L, V, 0.3, 0.028),
                1e-15);
}

TEST(Ksk, FresnelRiseAtGrazingMirror) {
    // In the mirror configuration the half vector is N, so P_H = 1/m² at every angle and
    // the change is F(V·H)/(h·h): the grazing rise that Blinn-Phong lacks (technique §5.1).
    const double m = 0.3, f0 = kSkinF0;
    const double at0 = kskSpecular(kNormal, kNormal, kNormal, m, f0);
    const glm::dvec3 V = direction(deg(80), 0.0), L = direction(deg(80), std::numbers::pi);
    const double cosVH = std::cos(deg(80));
    const double expected = fresnelSchlick(cosVH, f0) / (m * m) / (4 * cosVH * cosVH);
    EXPECT_NEAR(kskSpecular(kNormal, V, L, m, f0), expected, 1e-9);
    EXPECT_GT(kskSpecular(kNormal, V, L, m, f0), 50 * at0);
}

TEST(Ksk, LobesAreTheWeightedSum) {
    const glm::dvec3 V = direction(deg(30), 0.3), L = direction(deg(50), 3.0);
    double expected = 0.0;
    for (const Lobe& lobe : kAdrianneLobes)
        expected += lobe.weight * kskSpecular(kNormal, V, L, lobe.roughnessM, 0.028);
    EXPECT_NEAR(kskSpecularLobes(kNormal, V, L, kAdrianneLobes, 0.028), expected, 1e-12);
    double weightSum = 0.0;
    for (const Lobe& lobe : kAdrianneLobes) weightSum += lobe.weight;
    EXPECT_NEAR(weightSum, 1.1, 1e-12);  // technique §5.4
}

TEST(BlinnPhong, ExponentMatch) {
    EXPECT_NEAR(blinnPhongExponentForRoughness(0.3), 2.0 / 0.09 - 2.0, 1e-12);
    EXPECT_NEAR(blinnPhongExponentForRoughness(1.0), 0.0, 1e-12);
    EXPECT_NEAR(phongExponentForBlinnPhong(20.0), 5.0, 1e-12);
}

TEST(BlinnPhong, PeakMatchesKskWithoutFresnel) {
    // The normalisation chosen in Brdf.h: f_BP(N, N, N) = (n + 2)/8 = 1/(4m²) = f_KSK/f0.
    for (double m : {0.15, 0.3, 0.5}) {
        const double n = blinnPhongExponentForRoughness(m);
        EXPECT_NEAR(blinnPhongSpecular(kNormal, kNormal, kNormal, n),
                    kskSpecular(kNormal, kNormal, kNormal, m, 0.028) / 0.028, 1e-9);
    }
}

TEST(BlinnPhong, LobeShapeAndAlbedoCloseToBeckmannAtNormalIncidence) {
    // Integrate f·cosθ over the hemisphere with V = N for f0·BP and for KSK: the
    // normalisation gives comparable energy. KSK has F(V·H) > f0 off the peak, so it is
    // a little above (measured: BP/KSK = 0.978 at m = 0.15, 0.917 at 0.3).
    for (double m : {0.15, 0.3}) {
        const double n = blinnPhongExponentForRoughness(m);
        const int steps = 2000;
        const double dTheta = (std::numbers::pi / 2) / steps;
        double bp = 0.0, ksk = 0.0;
        for (int i = 0; i < steps; ++i) {
            const double theta = (i + 0.5) * dTheta;
            const glm::dvec3 L = direction(theta, 0.0);
            const double w = std::cos(theta) * std::sin(theta);
            bp += kSkinF0 * blinnPhongSpecular(kNormal, kNormal, L, n) * w;
            ksk += kskSpecular(kNormal, kNormal, L, m, kSkinF0) * w;
        }
        EXPECT_NEAR(bp / ksk, 1.0, 0.1) << "m = " << m;
        EXPECT_NEAR(ksk * 2 * std::numbers::pi * dTheta, specularAlbedoT(1.0, m, kSkinF0), 1e-5);
    }
}

TEST(BlinnPhong, NoGrazingRise) {
    // Mirror configuration at 80°: N·H = 1, so Blinn-Phong stays at its peak while KSK
    // rises with Fresnel (technique §5.1 "why not Phong or Blinn-Phong").
    const double n = blinnPhongExponentForRoughness(0.3);
    const glm::dvec3 V = direction(deg(80), 0.0), L = direction(deg(80), std::numbers::pi);
    EXPECT_NEAR(blinnPhongSpecular(kNormal, V, L, n), (n + 2) / 8, 1e-9);
    EXPECT_EQ(blinnPhongSpecular(kNormal, V, direction(deg(100), 0.0), n), 0.0);
}

TEST(Phong, PeakAndShape) {
    const double n = 5.0;
    // R = mirror of L; with V = R: (n + 2)/2.
    const glm::dvec3 L = direction(deg(30), 0.0), V = direction(deg(30), std::numbers::pi);
    EXPECT_NEAR(phongSpecular(kNormal, V, L, n), 3.5, 1e-12);
    // V 20° away from R: (n + 2)/2 · cos⁵ 20°.
    const glm::dvec3 V2 = direction(deg(50), std::numbers::pi);
    EXPECT_NEAR(phongSpecular(kNormal, V2, L, n), 3.5 * std::pow(std::cos(deg(20)), 5.0), 1e-12);
    EXPECT_EQ(phongSpecular(kNormal, V, direction(deg(91), 0.0), n), 0.0);
}

// The eye below the surface the shading normal describes (a silhouette's interpolated
// normal): no model reflects, however close L is to −V (h·h → 0 made KSK blow up).
TEST(Specular, NothingWhenTheEyeIsBelowTheSurface) {
    const glm::dvec3 N{0, 0, 1};
    const glm::dvec3 V = glm::normalize(glm::dvec3{-1.0, 0.0, -0.05});  // N·V < 0
    const glm::dvec3 L = glm::normalize(glm::dvec3{1.0, 0.0, 0.1});     // N·L > 0, L ≈ −V
    EXPECT_EQ(kskSpecular(N, V, L, 0.3, kSkinF0), 0.0);
    EXPECT_EQ(kskSpecularLobes(N, V, L, kAdrianneLobes, kSkinF0), 0.0);
    EXPECT_EQ(blinnPhongSpecular(N, V, L, 20.0), 0.0);
    EXPECT_EQ(phongSpecular(N, V, L, 20.0), 0.0);
    // Just above the surface it is finite and positive.
    const glm::dvec3 Vup = glm::normalize(glm::dvec3{-1.0, 0.0, 0.05});
    EXPECT_GT(kskSpecular(N, Vup, L, 0.3, kSkinF0), 0.0);
}
