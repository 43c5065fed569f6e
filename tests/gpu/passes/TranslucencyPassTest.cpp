// Light through thin parts: modified translucent shadow maps (technique §6), on llvmpipe.
//  - a slab of known thickness d lit only from behind transmits, on its front face,
//    I·a·Σ_i ŵ_i·exp(−d²/(2v_i)) over the terms that carry transmission, per channel;
//  - lit from the front, turning transmission on changes nothing (no double counting);
//  - a 40 mm box lit from behind stays dark;
//  - the thickness of the backlit head has no acne speckle, and its transmitted light is red.
#include <algorithm>
#include <cmath>

#include "dermis/physics/Transmission.h"
#include "dermis/scene/Limits.h"
#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using Translucency = GpuTest;

namespace {

constexpr float kSlabSideMm = 60.0f;
// Bright enough that every channel's transmitted light through 3 mm lies in fp16's normal
// range (the HDR target): blue through 3 mm is 7.5e−7·I.
constexpr float kIntensity = 1000.0f;
const glm::vec3 kAlbedo{0.8f, 0.5f, 0.3f};

// builtin:cube scaled to a kSlabSideMm × kSlabSideMm × d slab (its front and back faces are
// separate UV islands), seen head-on from +Z by an orthographic camera that frames the front
// face, one directional light from behind (or from the front), nothing else: no ambient,
// no specular, no energy conservation, so the front face shows only what crosses the slab.
nlohmann::json slabScene(double thicknessMm, bool fromBehind, int sizePx) {
    nlohmann::json doc = nlohmann::json::parse(R"({
      "units_mm": 1.0,
      "camera": {"projection": "orthographic", "eye": [0, 0, 200], "target": [0, 0, 0]},
      "lights": [{"type": "directional", "shadow": true}],
      "objects": [{"mesh": "builtin:cube", "material": "skin"}],
      "materials": {"skin": {"mix": 0.5, "profile": "gpu-gems-3", "specular": {"model": "none"}}},
      "render": {"energy_conservation": false, "seams": "mask", "irradiance_size": 512,
                 "shadow_size": 1024}
    })");
    doc["camera"]["ortho_height"] = kSlabSideMm;
    doc["lights"][0]["intensity"] = kIntensity;
    doc["lights"][0]["to_light"] = {0, 0, fromBehind ? -1 : 1};
    doc["objects"][0]["transform"]["scale"] = {kSlabSideMm, kSlabSideMm, thicknessMm};
    doc["materials"]["skin"]["albedo"] = {kAlbedo.r, kAlbedo.g, kAlbedo.b};
    doc["render"]["width"] = sizePx;
    doc["render"]["height"] = sizePx;
    return doc;
}

// Mean radiance of the central `fraction` of the image (the front face's interior, clear
// of the island borders by more than the widest kernel's reach).
glm::dvec3 centreMean(const ImageF& img, double fraction) {
    const int x0 = int(img.width * (0.5 - fraction / 2)),
              x1 = int(img.width * (0.5 + fraction / 2));
    const int y0 = int(img.height * (0.5 - fraction / 2)),
              y1 = int(img.height * (0.5 + fraction / 2));
    glm::dvec3 sum(0.0);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c)
                sum[c] += img.pixels[(size_t(y) * img.width + x) * img.channels + c];
    return sum / double((x1 - x0) * (y1 - y0));
}

glm::dvec3 centreMax(const ImageF& img, double fraction) {
    const int x0 = int(img.width * (0.5 - fraction / 2)),
              x1 = int(img.width * (0.5 + fraction / 2));
    const int y0 = int(img.height * (0.5 - fraction / 2)),
              y1 = int(img.height * (0.5 + fraction / 2));
    glm::dvec3 m(0.0);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c)
                m[c] = std::max<double>(m[c],
                                        img.pixels[(size_t(y) * img.width + x) * img.channels + c]);
    return m;
}

// What the front face must show: I·a·Σ_i ŵ_i·exp(−d²/(2v_i)) over the transmitting terms
// (technique §6.2; albedo^mix before the blurs times albedo^(1−mix) after is a).
glm::dvec3 expectedSlab(double thicknessMm) {
    const auto white = physics::gpuGems3SkinProfile().normalizedToWhite();
    glm::dvec3 sum(0.0);
    for (int i : physics::transmittingTerms(white))
        sum += white.terms[i].weightsRgb *
               physics::transmittedFactor(thicknessMm, white.terms[i].varianceMm2);
    return sum * glm::dvec3(kAlbedo) * double(kIntensity);
}

}  // namespace

class SlabTransmission : public GpuTest, public ::testing::WithParamInterface<double> {};

TEST_P(SlabTransmission, MatchesTheFactorisedProfile) {
    const double d = GetParam();
    Renderer r(parseScene(slabScene(d, true, 64), {}), library());
    r.render();
    const glm::dvec3 got = centreMean(r.readRadiance(), 0.3);
    const glm::dvec3 want = expectedSlab(d);
    // Channels whose formula value lies below 1e−4 (fp16's normal range starts at 6.1e−5;
    // blue through 5 mm is 5e−10 of I) are below what the HDR target resolves: they must
    // read below that floor instead.
    constexpr double kFloor = 1e-4;
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
        if (want[c] >= kFloor)
            worst = std::max(worst, std::abs(got[c] / want[c] - 1.0));
        else
            EXPECT_LT(got[c], kFloor) << "channel " << c;
    }
    std::printf(
        "[ measure  ] slab %.0f mm lit from behind by I = %.0f: front face (%.4g, %.4g, %.4g), "
        "formula (%.4g, %.4g, %.4g), worst channel above %.0e: %.2f %%\n",
        d, double(kIntensity), got.r, got.g, got.b, want.r, want.g, want.b, kFloor, 100.0 * worst);
    EXPECT_LE(worst, 0.02);
    // Red dominates: the red profile is the widest.
    EXPECT_GT(got.r, 10.0 * got.g);
    EXPECT_GE(got.g, got.b);
}

INSTANTIATE_TEST_SUITE_P(Thickness, SlabTransmission, ::testing::Values(1.0, 2.0, 3.0, 5.0),
                         [](const auto& param) { return std::to_string(int(param.param)) + "mm"; });

// Lit from the front, the front face faces the light: its thickness is infinite
// (technique §6.3 step 6) and transmission adds nothing to what diffusion already carries.
TEST_F(Translucency, SlabLitFromTheFrontIsUnchangedByTransmission) {
    auto doc = slabScene(2.0, false, 64);
    Renderer on(parseScene(doc, {}), library());
    on.render();
    doc["render"]["transmission"] = false;
    Renderer off(parseScene(doc, {}), library());
    off.render();
    const ImageF a = on.readRadiance(), b = off.readRadiance();
    double worst = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
        if (b.pixels[i] > 1e-3) worst = std::max(worst, std::abs(a.pixels[i] / b.pixels[i] - 1.0));
    std::printf(
        "[ measure  ] slab lit from the front: transmission on vs off, worst pixel %.3f %%\n",
        100.0 * worst);
    EXPECT_LT(worst, 0.005);
}

// Through 40 mm even the widest term keeps exp(−40²/(2·7.41)) ≈ 1e−47 of its light.
TEST_F(Translucency, ThickBoxLitFromBehindStaysDark) {
    auto doc = slabScene(40.0, true, 64);
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const glm::dvec3 m = centreMax(r.readRadiance(), 0.8);
    const double worst = std::max({m.r / kAlbedo.r, m.g / kAlbedo.g, m.b / kAlbedo.b}) / kIntensity;
    std::printf("[ measure  ] 40 mm box lit from behind: brightest front pixel %.2e of I·a\n",
                worst);
    EXPECT_LT(worst, 1e-3);
}

// The most lights a scene accepts, all shadowed, all behind the slab with an eighth of the
// intensity each: one path per point (the thinnest), whose light-facing irradiance already
// holds all eight, so the front face shows what one light of the full intensity gives —
// not eight times it (each light's TSM fetching the same, already summed, irradiance).
TEST_F(Translucency, EightShadowedLightsTransmitOnce) {
    auto doc = slabScene(2.0, true, 32);
    doc["render"]["shadow_size"] = 512;  // eight layers of TSM and exits
    Renderer one(parseScene(doc, {}), library());
    one.render();
    nlohmann::json light = doc["lights"][0];
    light["intensity"] = kIntensity / kMaxSceneLights;
    doc["lights"] = nlohmann::json::array();
    for (int i = 0; i < kMaxSceneLights; ++i) doc["lights"].push_back(light);
    Renderer eight(parseScene(doc, {}), library());
    eight.render();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    const glm::dvec3 a = centreMean(one.readRadiance(), 0.3),
                     b = centreMean(eight.readRadiance(), 0.3);
    std::printf("[ measure  ] slab 2 mm: one light r %.3f, %d lights of 1/%d each r %.3f\n", a.r,
                kMaxSceneLights, kMaxSceneLights, b.r);
    EXPECT_NEAR(b.r / a.r, 1.0, 0.005);
}

// The transmission and thickness views exist only with transmission and a shadowed light.
TEST_F(Translucency, TransmissionViewsNeedTheirInputs) {
    auto doc = slabScene(2.0, true, 16);
    doc["render"]["view"] = "transmission";
    Renderer r(parseScene(doc, {}), library());
    r.render();
    EXPECT_GT(centreMean(r.readRadiance(), 0.3).r, 0.01 * kIntensity);
    doc["render"]["view"] = "thickness";
    r.setScene(parseScene(doc, {}));
    r.render();
    // exp(−0.2/mm · 2 mm) = 0.670.
    EXPECT_NEAR(centreMean(r.readRadiance(), 0.3).r, std::exp(-kThicknessPerMm * 2.0), 0.01);
    doc["render"]["transmission"] = false;
    EXPECT_NE(test::thrownMessage([&] {
                  r.setScene(parseScene(doc, {}));
              }).find("'thickness' needs render.transmission true"),
              std::string::npos);
    doc["render"]["transmission"] = true;
    doc["lights"][0]["shadow"] = false;
    EXPECT_NE(test::thrownMessage([&] { r.setScene(parseScene(doc, {})); }).find("shadow true"),
              std::string::npos);
}

// A material's transmission scales its transmitted light; 0 switches it off.
TEST_F(Translucency, MaterialTransmissionScalesTheTransmittedLight) {
    auto doc = slabScene(2.0, true, 32);
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const double full = centreMean(r.readRadiance(), 0.3).r;
    doc["materials"]["skin"]["transmission"] = 0.5;
    r.setScene(parseScene(doc, {}));
    r.render();
    EXPECT_NEAR(centreMean(r.readRadiance(), 0.3).r / full, 0.5, 0.005);
    doc["materials"]["skin"]["transmission"] = 0.0;
    r.setScene(parseScene(doc, {}));
    r.render();
    EXPECT_EQ(centreMax(r.readRadiance(), 0.8).r, 0.0);
}

// Acne in the thickness: texels that read a thickness unlike all their neighbours' — covered
// texels that differ from the median of their covered 3 × 3 neighbours by more than 0.2 in
// the encoding exp(−k·t) while those neighbours agree within 0.05 (isolated specks, not
// edges). Scanned in the backlit head's UV-space estimate itself (irradiance level 0's
// alpha, before any blur) and in the level that fades the narrowest transmitting term.
// What keeps them out (common/tsm.glsl): a tolerance of 2 shadow texels / max(|N·L|, 0.1)
// below which a thickness counts as C reading its own surface, the self-hit test in UV
// space, the air-gap test on the nearest of 3 × 3 exits, and four bilinearly weighted TSM
// texels per thickness. Without the last, level 0 held 12 specks in 10681 transmitting
// texels here; with it, 4 in 11538, on texels at the ear's rim that the light sees edge-on.
struct SpeckCount {
    int specks = 0, transmitting = 0;
};
SpeckCount countSpecks(const std::vector<float>& rgba, const std::vector<float>& coverage, int n,
                       Image8* map) {
    auto covered = [&](int x, int y) { return coverage[size_t(y) * n + x] > 0.5f; };
    auto alpha = [&](int x, int y) { return rgba[(size_t(y) * n + x) * 4 + 3]; };
    SpeckCount c;
    if (map) {  // the encoding as grey, specks in red (top row first)
        *map = Image8{n, n, 3, std::vector<uint8_t>(size_t(n) * n * 3)};
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                for (int k = 0; k < 3; ++k)
                    map->pixels[(size_t(n - 1 - y) * n + x) * 3 + k] =
                        uint8_t(std::clamp(alpha(x, y), 0.0f, 1.0f) * 255.0f + 0.5f);
    }
    for (int y = 1; y + 1 < n; ++y)
        for (int x = 1; x + 1 < n; ++x) {
            if (!covered(x, y)) continue;
            std::vector<float> around;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if ((dx || dy) && covered(x + dx, y + dy))
                        around.push_back(alpha(x + dx, y + dy));
            if (alpha(x, y) > 0.05f) ++c.transmitting;
            if (around.size() < 5) continue;  // chart borders: too few neighbours to judge
            std::sort(around.begin(), around.end());
            const size_t m = around.size();
            const float median = m % 2 ? around[m / 2] : 0.5f * (around[m / 2 - 1] + around[m / 2]);
            if (std::abs(alpha(x, y) - median) > 0.2f && around.back() - around.front() < 0.05f) {
                ++c.specks;
                if (map) {
                    uint8_t* px = &map->pixels[(size_t(n - 1 - y) * n + x) * 3];
                    px[0] = 255, px[1] = 0, px[2] = 0;
                }
            }
        }
    return c;
}

TEST_F(Translucency, BacklitHeadThicknessHasNoSpeckleAndTransmitsRed) {
    if (!test::findAssetDir("lee-perry-smith/LeePerrySmith.glb"))
        GTEST_SKIP() << "needs the Lee Perry-Smith head (DERMIS_ASSET_PATH)";
    const auto file = std::filesystem::path(DERMIS_SOURCE_DIR) / "scenes/head-backlit.json";
    const std::vector<std::string> small = {"render.width=256", "render.height=256",
                                            "render.irradiance_size=512", "render.shadow_size=1024",
                                            "render.view=transmission"};
    Renderer r(loadScene(file, small), library());
    r.render();
    const UvTargets& uv = *r.uvTargets(0);
    const int n = uv.sizeTexels;
    const std::vector<float> coverage = uv.layout.coverage.readFloat(1);
    Image8 map;
    const SpeckCount raw = countSpecks(uv.levels.irradiance[0].readFloat(4), coverage, n, &map);
    const auto out = test::scratchDir("BacklitHeadThickness") / "thickness-uv.png";
    io::writePng(out, map);
    ASSERT_FALSE(uv.plan.transmitTerms.empty());
    const int faded = uv.plan.transmitTerms.front().thicknessLevel;
    const SpeckCount blurred =
        countSpecks(uv.levels.irradiance[faded].readFloat(4), coverage, n, nullptr);
    std::printf(
        "[ measure  ] backlit head thickness, UV %d²: level 0 (raw) %d isolated specks among %d "
        "transmitting texels; level %d (fades the narrowest transmitting term) %d among %d "
        "(map: %s)\n",
        n, raw.specks, raw.transmitting, faded, blurred.specks, blurred.transmitting,
        out.string().c_str());
    EXPECT_GT(raw.transmitting, 500);  // the ears and the thin edges do transmit
    EXPECT_LE(raw.specks, raw.transmitting / 1000);
    EXPECT_EQ(blurred.specks, 0);

    const ImageF tr = r.readRadiance();
    glm::dvec3 sum(0.0);
    for (size_t i = 0; i < tr.pixels.size(); i += tr.channels)
        sum += glm::dvec3(tr.pixels[i], tr.pixels[i + 1], tr.pixels[i + 2]);
    std::printf("[ measure  ] backlit head transmission: total r %.3f g %.3f b %.3f\n", sum.r,
                sum.g, sum.b);
    EXPECT_GT(sum.r, 3.0 * sum.g);
    EXPECT_GT(sum.g, sum.b);
}
