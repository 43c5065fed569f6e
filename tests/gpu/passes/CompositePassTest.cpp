// Surface reflection (CompositePass) on llvmpipe against the CPU formulas: KSK specular of
// a flat plane at several light/view angles, the Beckmann LUT path against the analytic
// one, energy conservation darkening the diffuse at grazing angles, the environment's
// irradiance against the CPU projection, the rim light, and every specular lobe the keys
// accept contributing.

#include <cmath>
#include <numbers>

#include "dermis/physics/Brdf.h"
#include "dermis/physics/Luts.h"
#include "dermis/physics/SphericalHarmonics.h"
#include "dermis/shaders/limits.h"
#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using Composite = GpuTest;

namespace {

glm::dvec3 dirInXz(double angleDeg) {
    const double a = angleDeg * std::numbers::pi / 180.0;
    return {std::sin(a), 0.0, std::cos(a)};
}

// Black plane (only specular reaches the image), one directional light of intensity 1
// at lightDeg from the normal (toward +x), orthographic view from viewDeg (toward −x).
glm::vec3 centreRadiance(gl::ShaderLibrary& lib, double lightDeg, double viewDeg,
                         const nlohmann::json& specular, const char* view = "final",
                         bool energy = false, glm::vec3 albedo = glm::vec3(0.0f)) {
    auto doc = test::flatPlaneScene(8, 32);
    const glm::dvec3 L = dirInXz(lightDeg), V = dirInXz(-viewDeg);
    doc["lights"][0]["to_light"] = {L.x, L.y, L.z};
    doc["camera"]["eye"] = {100 * V.x, 100 * V.y, 100 * V.z};
    doc["materials"]["skin"]["albedo"] = {albedo.r, albedo.g, albedo.b};
    doc["materials"]["skin"]["specular"] = specular;
    doc["render"]["energy_conservation"] = energy;
    doc["render"]["view"] = view;
    Renderer r(parseScene(doc, {}), lib);
    r.render();
    const ImageF img = r.readRadiance();
    const size_t i = (size_t(img.height / 2) * img.width + img.width / 2) * 4;
    return {img.pixels[i], img.pixels[i + 1], img.pixels[i + 2]};
}

}  // namespace

TEST_F(Composite, KskSpecularMatchesTheFormula) {
    const double rhoS = 0.18, m = 0.3, f0 = 0.02778;
    const nlohmann::json spec = {{"model", "ksk"},
                                 {"rho_s", rhoS},
                                 {"f0", f0},
                                 {"lut", false},
                                 {"lobes", {{{"weight", 1.0}, {"roughness", m}}}}};
    double worst = 0.0;
    for (const auto& [lightDeg, viewDeg] : std::vector<std::pair<double, double>>{
             {0, 0}, {30, 30}, {45, 10}, {60, 60}, {75, 80}, {20, 70}}) {
        const glm::dvec3 N{0, 0, 1}, L = dirInXz(lightDeg), V = dirInXz(-viewDeg);
        // Radiance = E·ρs·max(N·L, 0)·P_H(N·H)·F(V·H)/|L+V|² (technique §5.1), E = 1.
        const double expected =
            rhoS * std::max(glm::dot(N, L), 0.0) * physics::kskSpecular(N, V, L, m, f0);
        const glm::vec3 got = centreRadiance(library(), lightDeg, viewDeg, spec);
        const double rel = std::abs(got.x - expected) / std::max(expected, 1e-6);
        worst = std::max(worst, rel);
        // fp16 target (2^-11) plus float arithmetic: 0.3 % relative.
        EXPECT_NEAR(got.x, expected, 3e-3 * expected + 1e-6)
            << "light " << lightDeg << "°, view " << viewDeg << "°";
        EXPECT_FLOAT_EQ(got.x, got.z);  // white
    }
    std::printf("[ measure  ] KSK on llvmpipe vs CPU: max relative error %.5f\n", worst);
}

TEST_F(Composite, BeckmannLutAgreesWithAnalyticAwayFromThePeak) {
    // Off the peak (N·H < 1 − 1/512) the 512² table's bilinear error is ≤ 3 % (LutsTest).
    double worst = 0.0;
    for (double m : {0.15, 0.3}) {
        for (const auto& [lightDeg, viewDeg] :
             std::vector<std::pair<double, double>>{{40, 0}, {60, 20}, {10, 50}}) {
            nlohmann::json spec = {
                {"model", "ksk"}, {"rho_s", 1.0}, {"lobes", {{{"weight", 1.0}, {"roughness", m}}}}};
            spec["lut"] = false;
            const float analytic = centreRadiance(library(), lightDeg, viewDeg, spec).x;
            spec["lut"] = true;
            const float lut = centreRadiance(library(), lightDeg, viewDeg, spec).x;
            const double rel = std::abs(lut - analytic) / analytic;
            worst = std::max(worst, rel);
            EXPECT_LE(rel, 0.03) << "m " << m << ", light " << lightDeg << "°, view " << viewDeg
                                 << "°";
        }
    }
    std::printf("[ measure  ] Beckmann LUT vs analytic (off-peak): max relative error %.4f\n",
                worst);
}

TEST_F(Composite, EnergyConservationDarkensGrazingDiffuse) {
    const double rhoS = 0.3, m = 0.3, f0 = 0.02778;
    const nlohmann::json spec = {{"model", "ksk"},
                                 {"rho_s", rhoS},
                                 {"f0", f0},
                                 {"lut", false},
                                 {"lobes", {{{"weight", 1.0}, {"roughness", m}}}}};
    for (const auto& [lightDeg, viewDeg] :
         std::vector<std::pair<double, double>>{{0, 0}, {60, 30}, {80, 75}}) {
        const glm::vec3 white(1.0f);
        const float off =
            centreRadiance(library(), lightDeg, viewDeg, spec, "diffuse", false, white).x;
        const float on =
            centreRadiance(library(), lightDeg, viewDeg, spec, "diffuse", true, white).x;
        // In: ρdt(N·L); out: ρdt(N·V) (technique §4.4), T from the 64² table (≤ 0.15 % off).
        const double expected =
            physics::rhoDtExact(std::cos(lightDeg * std::numbers::pi / 180), m, rhoS, f0) *
            physics::rhoDtExact(std::cos(viewDeg * std::numbers::pi / 180), m, rhoS, f0);
        std::printf(
            "[ measure  ] light %2.0f° view %2.0f°: diffuse on/off = %.4f (expected %.4f)\n",
            lightDeg, viewDeg, on / off, expected);
        EXPECT_NEAR(on / off, expected, 4e-3);
        EXPECT_LT(on, off);
    }
}

TEST_F(Composite, EnvironmentIrradianceMatchesTheCpuProjection) {
    const auto assets = test::findAssetDir("hdri/venice_sunset_1k.hdr");
    if (!assets) GTEST_SKIP() << "HDR environments not found on DERMIS_ASSET_PATH";
    const auto hdr = *assets / "hdri/venice_sunset_1k.hdr";
    auto doc = test::flatPlaneScene(8, 32);
    doc["lights"] = nlohmann::json::array();
    doc["environment"] = hdr.string();
    doc["environment_rotation_deg"] = 30;
    doc["materials"]["skin"]["albedo"] = {1, 1, 1};
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const ImageF img = r.readRadiance();
    const size_t i = (size_t(img.height / 2) * img.width + img.width / 2) * 4;
    // CPU: the same map projected onto SH, evaluated at the plane's normal (+Z).
    const ImageF map = io::loadImageF(hdr);
    const auto sh =
        physics::projectEquirect(map.pixels, map.width, map.height, {.rotationYDeg = 30});
    const glm::vec3 expected = physics::evaluate(sh, {0, 0, 1});
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(img.pixels[i + c], expected[c], 2e-3f * expected[c] + 1e-5f) << c;
    std::printf("[ measure  ] venice_sunset E(+Z): GPU %.4f %.4f %.4f, CPU %.4f %.4f %.4f\n",
                img.pixels[i], img.pixels[i + 1], img.pixels[i + 2], expected.x, expected.y,
                expected.z);
}

TEST_F(Composite, RimLightFollowsOneMinusNdotVToThePower) {
    for (double viewDeg : {0.0, 45.0, 70.0}) {
        auto doc = test::flatPlaneScene(8, 32);
        doc["lights"] = nlohmann::json::array();
        const glm::dvec3 V = dirInXz(-viewDeg);
        doc["camera"]["eye"] = {100 * V.x, 100 * V.y, 100 * V.z};
        doc["materials"]["skin"]["albedo"] = {0, 0, 0};
        doc["materials"]["skin"]["rim"] = {{"intensity", 2.0}, {"power", 2.0}};
        Renderer r(parseScene(doc, {}), library());
        r.render();
        const ImageF img = r.readRadiance();
        const size_t i = (size_t(img.height / 2) * img.width + img.width / 2) * 4;
        const double expected =
            2.0 * std::pow(1.0 - std::cos(viewDeg * std::numbers::pi / 180), 2.0);
        EXPECT_NEAR(img.pixels[i], expected, 2e-3 * expected + 1e-5) << viewDeg;
    }
}

// Lobes beyond the fourth used to be dropped: with all the weight in lobes
// kMaxSpecularLobes − 3 … kMaxSpecularLobes, the specular equals that of the same lobes
// listed first.
TEST_F(Composite, AllSpecularLobesContribute) {
    auto render = [&](bool weightInLastLobes) {
        auto doc = test::flatPlaneScene(32, 64);
        doc["lights"][0]["to_light"] = {0.3, 0.2, 1.0};
        nlohmann::json lobes = nlohmann::json::array();
        for (int j = 0; j < kMaxSpecularLobes; ++j) {
            const bool carries = weightInLastLobes ? j >= kMaxSpecularLobes - 4 : j < 4;
            const int k = weightInLastLobes ? j - (kMaxSpecularLobes - 4) : j;
            lobes.push_back(
                {{"weight", carries ? 0.25 : 0.0}, {"roughness", carries ? 0.2 + 0.1 * k : 0.5}});
        }
        doc["materials"]["skin"]["specular"] = {{"model", "ksk"}, {"lobes", lobes}};
        doc["render"]["view"] = "specular";
        Renderer r(parseScene(doc, {}), library());
        r.render();
        return r.readRadiance();
    };
    const ImageF last = render(true), first = render(false);
    const size_t centre = (size_t(16) * last.width + 16) * 4;
    EXPECT_GT(first.pixels[centre], 1e-3f);
    EXPECT_NEAR(last.pixels[centre], first.pixels[centre], 1e-4f);
}
