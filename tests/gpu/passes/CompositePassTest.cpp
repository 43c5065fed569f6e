// Surface reflection (CompositePass) on llvmpipe against the CPU formulas: KSK specular of
// a flat plane at several light/view angles, the Beckmann LUT path against the analytic
// one, energy conservation darkening the diffuse at grazing angles, the environment's
// irradiance against the CPU projection, the rim light, and every specular lobe the keys
// accept contributing.

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <tuple>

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

// The same map as OpenEXR lights the same (the key accepts .exr); a grey EXR (one Y
// channel) lights in grey, as its channel replicated into R, G and B.
TEST_F(Composite, EnvironmentFromExrLightsAsTheSameHdr) {
    const auto assets = test::findAssetDir("hdri/venice_sunset_1k.hdr");
    if (!assets) GTEST_SKIP() << "HDR environments not found on DERMIS_ASSET_PATH";
    const auto hdr = *assets / "hdri/venice_sunset_1k.hdr";
    const ImageF map = io::loadImageF(hdr);
    const auto dir = test::scratchDir("EnvironmentFromExr");
    io::writeExr(dir / "venice.exr", map);
    ImageF grey;
    grey.width = map.width;
    grey.height = map.height;
    grey.channels = 1;
    grey.pixels.resize(size_t(map.width) * map.height);
    for (size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = map.pixels[i * 3 + 1];
    io::writeExr(dir / "venice-grey.EXR", grey);  // the extension in any case
    auto centre = [&](const std::string& environment) {
        auto doc = test::flatPlaneScene(8, 32);
        doc["lights"] = nlohmann::json::array();
        doc["environment"] = environment;
        doc["materials"]["skin"]["albedo"] = {1, 1, 1};
        Renderer r(parseScene(doc, {}), library());
        r.render();
        const ImageF img = r.readRadiance();
        const size_t i = (size_t(img.height / 2) * img.width + img.width / 2) * 4;
        return glm::vec3(img.pixels[i], img.pixels[i + 1], img.pixels[i + 2]);
    };
    const glm::vec3 fromHdr = centre(hdr.string());
    const glm::vec3 fromExr = centre((dir / "venice.exr").string());
    const glm::vec3 fromGrey = centre((dir / "venice-grey.EXR").string());
    std::printf(
        "[ measure  ] venice_sunset E(+Z): .hdr %.4f %.4f %.4f, .exr %.4f %.4f %.4f, "
        "grey .exr %.4f %.4f %.4f\n",
        fromHdr.x, fromHdr.y, fromHdr.z, fromExr.x, fromExr.y, fromExr.z, fromGrey.x, fromGrey.y,
        fromGrey.z);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(fromExr[c], fromHdr[c], 1e-3f * fromHdr[c]) << c;
        EXPECT_NEAR(fromGrey[c], fromHdr.y, 1e-3f * fromHdr.y) << c;
    }
    EXPECT_GT(std::abs(fromHdr.x - fromHdr.z), 0.05f * fromHdr.y) << "the map is not grey";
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

// The N·V guard on its own: a plane seen at 85° from its normal, its normal map tilting the
// shading normal 10° away from the eye (N·V = −0.09; the geometric normal still faces the
// eye), lit from behind at 80° (N·L = 0.34, h·h = 0.07). KSK there used to give 3.3, a
// white pixel from a light of intensity 1; a normal that faces away reflects nothing.
TEST_F(Composite, ShadingNormalFacingAwayReflectsNothing) {
    const auto dir = test::scratchDir("Composite.NormalFacingAway");
    const double tilt = 10.0 * std::numbers::pi / 180.0;
    Image8 normals{4, 4, 3, {}};
    for (int k = 0; k < 16; ++k) {  // tangent space (+x: the plane's tangent, +X in world)
        normals.pixels.push_back(uint8_t(std::lround(255 * (0.5 + 0.5 * std::sin(tilt)))));
        normals.pixels.push_back(128);
        normals.pixels.push_back(uint8_t(std::lround(255 * (0.5 + 0.5 * std::cos(tilt)))));
    }
    io::writePng(dir / "tilted.png", normals);
    for (const char* model : {"ksk", "blinn-phong", "phong"}) {
        auto doc = test::flatPlaneScene(32, 32);
        const glm::dvec3 L = dirInXz(80.0), V = dirInXz(-85.0);
        doc["lights"][0]["to_light"] = {L.x, L.y, L.z};
        doc["camera"]["eye"] = {100 * V.x, 100 * V.y, 100 * V.z};
        doc["materials"]["skin"]["albedo"] = {0.0, 0.0, 0.0};
        doc["materials"]["skin"]["normal_map"] = (dir / "tilted.png").string();
        doc["materials"]["skin"]["specular"] = {{"model", model}, {"lut", false}};
        doc["render"]["view"] = "specular";
        Renderer r(parseScene(doc, {}), library());
        r.render();
        const ImageF img = r.readRadiance();
        const size_t centre = (size_t(img.height / 2) * img.width + img.width / 2) * 4;
        EXPECT_EQ(img.pixels[centre], 0.0f) << model;
    }
}

// A UV sphere of radius 1 with few facets (segments × rings) and the true sphere's normal
// at every vertex, written as OBJ: its silhouette shows interpolated normals that face
// away from the eye (builtin:sphere's 128 × 64 hardly does).
static std::filesystem::path coarseSphereObj(const std::string& testName, int segments, int rings) {
    const auto path = test::scratchDir(testName) / "coarse-sphere.obj";
    std::ofstream out(path);
    for (int r = 0; r <= rings; ++r) {
        for (int s = 0; s <= segments; ++s) {
            const double theta = std::numbers::pi * r / rings,
                         phi = 2 * std::numbers::pi * s / segments;
            const double x = std::sin(theta) * std::cos(phi), y = std::cos(theta),
                         z = std::sin(theta) * std::sin(phi);
            out << fmt::format("v {} {} {}\nvn {} {} {}\nvt {} {}\n", x, y, z, x, y, z,
                               double(s) / segments, 1.0 - double(r) / rings);
        }
    }
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            const int a = r * (segments + 1) + s + 1, b = a + segments + 1;
            for (const auto& [i, j, k] : {std::tuple{a, b, a + 1}, std::tuple{a + 1, b, b + 1}})
                out << fmt::format("f {0}/{0}/{0} {1}/{1}/{1} {2}/{2}/{2}\n", i, j, k);
        }
    }
    return path;
}

// Fireflies: a coarse sphere (24 × 12 facets, smooth normals) seen against a light just
// behind it (3° off the view axis). At the silhouette the interpolated normal turns away
// from the eye (N·V < 0) while still facing the light, and there KSK's P_H·F/h·h
// (h·h ≈ 0.003 here) used to reach several times what any normal of the true sphere that
// both the eye and the light see can reflect. Every specular model must stay under that
// bound, taken over a dense set of the sphere's normals with N·V > 0 and N·L > 0.
TEST_F(Composite, BackLitSilhouetteStaysUnderTheBrightestVisibleNormal) {
    const double rhoS = 0.18, m = 0.3, f0 = 0.02778, offAxisDeg = 3.0;
    const glm::dvec3 V{0, 0, 1};
    const glm::dvec3 L = -dirInXz(offAxisDeg);  // behind the sphere, toward the camera
    double bound = 0.0;                         // max over visible, lit normals of ρs·N·L·f
    for (int i = 0; i <= 2000; ++i) {
        for (int j = 0; j <= 400; ++j) {
            const double theta = std::numbers::pi * i / 2000.0,
                         phi = 2 * std::numbers::pi * j / 400;
            const glm::dvec3 N{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                               std::cos(theta)};
            bound = std::max(
                bound, rhoS * std::max(glm::dot(N, L), 0.0) * physics::kskSpecular(N, V, L, m, f0));
        }
    }
    const auto sphere = coarseSphereObj("Composite.BackLitSilhouette", 24, 12);
    auto brightest = [&](const char* model, bool specularAa) {
        auto doc = test::flatPlaneScene(96, 32);
        doc["objects"][0]["mesh"] = sphere.string();
        doc["objects"][0]["transform"] = {{"scale", 30.0}};
        doc["lights"][0]["to_light"] = {L.x, L.y, L.z};
        doc["materials"]["skin"]["albedo"] = {0.0, 0.0, 0.0};
        doc["materials"]["skin"]["specular"] = {{"model", model},
                                                {"rho_s", rhoS},
                                                {"f0", f0},
                                                {"lut", false},
                                                {"lobes", {{{"weight", 1.0}, {"roughness", m}}}}};
        doc["render"]["view"] = "specular";
        doc["render"]["specular_aa"] = specularAa;
        Renderer r(parseScene(doc, {}), library());
        r.render();
        const ImageF img = r.readRadiance();
        float most = 0.0f;
        for (size_t k = 0; k < img.pixels.size(); k += 4) most = std::max(most, img.pixels[k]);
        return double(most);
    };
    for (const char* model : {"ksk", "blinn-phong", "phong"}) {
        const double on = brightest(model, true), off = brightest(model, false);
        std::printf(
            "[ measure  ] %s, back light %.0f° off axis: brightest silhouette pixel %.4f "
            "(specular_aa false: %.4f); KSK bound over visible lit normals %.4f\n",
            model, offAxisDeg, on, off, bound);
        EXPECT_LE(on, 1.02 * bound + 1e-3) << model;
        EXPECT_LE(off, 1.02 * bound + 1e-3) << model;
        // The silhouette's normals turn fast across a pixel: the filtered lobe is wider
        // and its sub-pixel peak lower.
        if (std::string(model) == "ksk") {
            EXPECT_LT(on, 0.8 * off);
        }
    }
}
