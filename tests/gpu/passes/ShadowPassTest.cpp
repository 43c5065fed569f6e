// Shadow maps (technique §7) against the geometry they stand for, on llvmpipe:
//  - a thin fin (a slab one or two shadow texels thick) lit at grazing angles shows no
//    acne on its lit face: with the shadow on it is as bright as with the shadow off;
//  - a sphere is unshadowed wherever its true normal faces the light, up to the terminator;
//  - a floating occluder's shadow edge falls where the light's rays put it (the bias does not
//    detach shadows from their casters), and lights[].shadow_pcf_radius_texels widens it;
//  - lights[].shadow_bias_texels moves that edge by the normal offset it names;
//  - a receiver lit at a grazing angle under an occluder two texels above it stays dark.
// Every scene is lit by one directional light with no ambient, no specular and
// "profile: none", so each pixel is the irradiance at its own point, times the albedo.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using Shadow = GpuTest;

namespace {

constexpr double kPi = std::numbers::pi;

nlohmann::json litScene(int sizePx, int shadowSize) {
    nlohmann::json doc = nlohmann::json::parse(R"({
      "units_mm": 1.0,
      "camera": {"projection": "orthographic", "eye": [0, 0, 200], "target": [0, 0, 0], "ortho_height": 60},
      "lights": [{"type": "directional", "to_light": [0, 0, 1], "intensity": 1.0, "shadow": true}],
      "objects": [],
      "materials": {"skin": {"albedo": [1, 1, 1], "mix": 0.5, "profile": "none",
                              "specular": {"model": "none"}}},
      "render": {"energy_conservation": false, "seams": "mask", "culling": false, "lod": false,
                 "msaa": 1, "transmission": false, "irradiance_size": 256}
    })");
    doc["render"]["width"] = sizePx;
    doc["render"]["height"] = sizePx;
    doc["render"]["shadow_size"] = shadowSize;
    return doc;
}

nlohmann::json box(glm::dvec3 sizeMm, glm::dvec3 centreMm) {
    return {{"mesh", "builtin:cube"},
            {"material", "skin"},
            {"transform",
             {{"scale", {sizeMm.x, sizeMm.y, sizeMm.z}},
              {"translate", {centreMm.x, centreMm.y, centreMm.z}}}}};
}

// Red channel of the radiance with the light's shadow on and off.
std::pair<ImageF, ImageF> renderOnOff(nlohmann::json doc, const gl::ShaderLibrary& lib) {
    doc["lights"][0]["shadow"] = true;
    Renderer on(parseScene(doc, {}), lib);
    on.render();
    doc["lights"][0]["shadow"] = false;
    Renderer off(parseScene(doc, {}), lib);
    off.render();
    return {on.readRadiance(), off.readRadiance()};
}

float red(const ImageF& img, int x, int y) {
    return img.pixels[(size_t(y) * img.width + x) * img.channels];
}

struct Ratio {
    double worst = 1.0, mean = 0.0;
    int below95 = 0, count = 0;
};

}  // namespace

class ThinFin : public GpuTest, public ::testing::WithParamInterface<double> {};

// A 60 × 60 mm fin 0.25 mm thick (about 1.5 texels of a 256² shadow map over the fin's
// bounding sphere, as an ear's helix is at the head's default shadow_size), seen head-on,
// lit from θ off its normal. Nothing stands between its front face and the light.
TEST_P(ThinFin, LitFaceHasNoAcneAtGrazingLight) {
    const double thetaDeg = GetParam(), theta = thetaDeg * kPi / 180.0;
    auto doc = litScene(96, 256);
    doc["objects"].push_back(box({60, 60, 0.25}, {0, 0, 0}));
    doc["lights"][0]["to_light"] = {std::sin(theta), 0.0, std::cos(theta)};
    const auto [on, off] = renderOnOff(doc, library());
    Ratio r;
    // The face's interior, clear of its edges by 6 mm (many shadow texels).
    for (int y = 10; y < on.height - 10; ++y)
        for (int x = 10; x < on.width - 10; ++x) {
            const double lit = red(off, x, y);
            if (lit <= 1e-4) continue;
            const double q = red(on, x, y) / lit;
            r.worst = std::min(r.worst, q);
            r.mean += q;
            r.below95 += q < 0.95;
            ++r.count;
        }
    ASSERT_GT(r.count, 5000);
    r.mean /= r.count;
    std::printf(
        "[ measure  ] fin 0.25 mm, light %.0f° off its normal: shadowed/unshadowed worst %.4f, "
        "mean %.4f, %d of %d pixels below 0.95\n",
        thetaDeg, r.worst, r.mean, r.below95, r.count);
    EXPECT_GE(r.worst, 0.97);
    EXPECT_EQ(r.below95, 0);
}

INSTANTIATE_TEST_SUITE_P(Grazing, ThinFin, ::testing::Values(0.0, 60.0, 75.0, 82.0, 86.0),
                         [](const auto& tp) { return std::to_string(int(tp.param)) + "deg"; });

// A sphere of radius 25 mm lit from 70° off the view axis: every pixel whose true normal
// has N·L >= 0.05 (and that lies inside 0.97 of the silhouette, clear of the facets'
// outline) sees the light, so the shadow must leave it as bright as it was.
TEST_F(Shadow, SphereIsUnshadowedUpToItsTerminator) {
    const double R = 25.0, theta = 70.0 * kPi / 180.0;
    const glm::dvec3 L{std::sin(theta), 0.0, std::cos(theta)};
    auto doc = litScene(128, 256);
    doc["objects"].push_back(
        {{"mesh", "builtin:sphere"}, {"material", "skin"}, {"transform", {{"scale", R}}}});
    doc["lights"][0]["to_light"] = {L.x, L.y, L.z};
    const auto [on, off] = renderOnOff(doc, library());
    Ratio r;
    const double mmPerPx = 60.0 / on.width;
    double worstNdotL = 1.0;
    for (int y = 0; y < on.height; ++y)
        for (int x = 0; x < on.width; ++x) {
            const double px = (x + 0.5) * mmPerPx - 30.0, py = 30.0 - (y + 0.5) * mmPerPx;
            const double rr = std::hypot(px, py) / R;
            if (rr > 0.97) continue;
            const glm::dvec3 N{px / R, py / R, std::sqrt(1.0 - rr * rr)};
            const double NdotL = glm::dot(N, L);
            if (NdotL < 0.05) continue;
            const double q = red(on, x, y) / std::max<double>(red(off, x, y), 1e-6);
            if (q < r.worst) {
                r.worst = q;
                worstNdotL = NdotL;
            }
            r.below95 += q < 0.95;
            ++r.count;
        }
    std::printf(
        "[ measure  ] sphere lit 70° off axis, N·L >= 0.05: shadowed/unshadowed worst %.4f "
        "(at N·L %.3f), %d of %d pixels below 0.95\n",
        r.worst, worstNdotL, r.below95, r.count);
    ASSERT_GT(r.count, 3000);
    // Before the receiver plane (3 × 3 taps against the centre's depth, offset 1.5 texels ×
    // (1 − N·L/2)) the worst pixel was 0.9815, at N·L 0.061.
    EXPECT_GE(r.worst, 0.99);
    EXPECT_EQ(r.below95, 0);
}

namespace {

// A 60 × 60 × 2 mm floor at z = 0 (front face at z = 1) and a 60 × 20 × 2 mm occluder
// above the image (y from 35 to 55 mm, z from 9 to 11), lit from 45° above: rays from the
// floor's front face at height y meet the occluder when y + 8 (or y + 10) lies in [35, 55],
// so the shadow's lower edge is at y = 25 mm, inside the image (which ends at y = 30).
// Returns the edge as the height where the shadow factor crosses one half, along the
// middle columns.
nlohmann::json occluderScene(const nlohmann::json& lightOverrides) {
    auto doc = litScene(240, 512);
    doc["objects"].push_back(box({60, 60, 2}, {0, 0, 0}));
    doc["objects"].push_back(box({60, 20, 2}, {0, 45, 10}));
    doc["lights"][0]["to_light"] = {0.0, std::sqrt(0.5), std::sqrt(0.5)};
    doc["lights"][0].update(lightOverrides);
    return doc;
}

double shadowEdgeYmm(const nlohmann::json& lightOverrides, const gl::ShaderLibrary& lib) {
    const auto [on, off] = renderOnOff(occluderScene(lightOverrides), lib);
    const double mmPerPx = 60.0 / on.width;
    double sum = 0.0;
    int n = 0;
    for (int x = on.width / 4; x < 3 * on.width / 4; ++x) {
        // Scan down from the top: the first row (from the bottom up) still lit.
        for (int y = on.height - 1; y > 0; --y) {
            const double a = red(on, x, y) / red(off, x, y),
                         b = red(on, x, y - 1) / red(off, x, y - 1);
            if (a >= 0.5 && b < 0.5) {  // row y lit, the row above it shadowed
                const double t = (a - 0.5) / (a - b);
                const double yPx = y + 0.5 - t;  // image rows grow downward
                sum += 30.0 - yPx * mmPerPx;
                ++n;
                break;
            }
        }
    }
    EXPECT_GT(n, on.width / 4);
    return n ? sum / n : 0.0;
}

// The penumbra's width in mm: rows of the middle column whose shadow factor lies strictly
// between 0.05 and 0.95.
double penumbraWidthMm(double radius, const gl::ShaderLibrary& lib) {
    const auto [on, off] = renderOnOff(occluderScene({{"shadow_pcf_radius_texels", radius}}), lib);
    int rows = 0;
    const int x = on.width / 2;
    for (int y = 0; y < on.height; ++y) {
        const double q = red(on, x, y) / red(off, x, y);
        rows += q > 0.05 && q < 0.95;
    }
    return rows * 60.0 / on.width;
}

// The shadow map spans the scene's bounding sphere (x -30..30, y -30..55, z -1..11 mm):
// one texel is its diameter over shadow_size.
double occluderSceneTexelMm() {
    return std::sqrt(60.0 * 60.0 + 85.0 * 85.0 + 12.0 * 12.0) / 512.0;
}

}  // namespace

TEST_F(Shadow, OccluderShadowEdgeFallsWhereTheRaysPutIt) {
    const double texelMm = occluderSceneTexelMm();
    const double edge = shadowEdgeYmm(nlohmann::json::object(), library());
    std::printf(
        "[ measure  ] occluder 8 mm above the floor, light at 45°: shadow edge at y = %.3f mm, "
        "rays put it at 25 mm (shadow texel %.3f mm)\n",
        edge, texelMm);
    EXPECT_NEAR(edge, 25.0, 1.5 * texelMm);
}

// The normal offset moves the receiver's lookup toward the light by shadow_bias_texels
// texels along its normal; at 45° that raises the edge by the same distance.
TEST_F(Shadow, BiasKeyMovesTheEdgeByItsNormalOffset) {
    const double texelMm = occluderSceneTexelMm();
    const double lo = shadowEdgeYmm({{"shadow_bias_texels", 0.0}}, library()),
                 hi = shadowEdgeYmm({{"shadow_bias_texels", 6.0}}, library());
    // The offset is along the normal scaled by sin θ of the light's angle (here sin 45°):
    // the lookup rises by 6·texel·sin45 along z, and along the ray that is the same height.
    const double want = 6.0 * texelMm * std::sqrt(0.5);
    std::printf(
        "[ measure  ] shadow_bias_texels 0 → 6: edge %.3f → %.3f mm (moved %.3f, want %.3f)\n", lo,
        hi, hi - lo, want);
    EXPECT_NEAR(hi - lo, want, 0.5 * texelMm);
}

// shadow_pcf_radius_texels: 0 is a hard edge (one bilinear tap), 3 a penumbra about six
// texels wide; the edge itself stays put.
TEST_F(Shadow, PcfRadiusWidensThePenumbraAroundTheSameEdge) {
    const double texelMm = occluderSceneTexelMm();
    const double hard = penumbraWidthMm(0.0, library()), soft = penumbraWidthMm(3.0, library());
    std::printf(
        "[ measure  ] penumbra width: pcf radius 0 → %.3f mm, radius 3 → %.3f mm "
        "(texel %.3f mm)\n",
        hard, soft, texelMm);
    EXPECT_LE(hard, 2.0 * texelMm);
    EXPECT_GE(soft, 3.5 * texelMm);
    EXPECT_NEAR(shadowEdgeYmm({{"shadow_pcf_radius_texels", 3.0}}, library()), 25.0, 1.5 * texelMm);
}

// The keys' range ends and a fractional value: PCF radius 4 (the 9 × 9 grid, the most) is
// wider than 3 and 1.5 lies between 1 and 2 (the taps spread over the radius, so the
// width follows it without steps); the largest bias, 16 texels, still moves the edge by
// its normal offset, and the edge stays put at radius 4.
TEST_F(Shadow, ShadowKeysHoldAtTheirRangeEnds) {
    const double texelMm = occluderSceneTexelMm();
    const double w1 = penumbraWidthMm(1.0, library()), w15 = penumbraWidthMm(1.5, library()),
                 w2 = penumbraWidthMm(2.0, library()), w3 = penumbraWidthMm(3.0, library()),
                 w4 = penumbraWidthMm(4.0, library());
    const double lo = shadowEdgeYmm({{"shadow_bias_texels", 0.0}}, library()),
                 hi = shadowEdgeYmm({{"shadow_bias_texels", 16.0}}, library());
    const double want = 16.0 * texelMm * std::sqrt(0.5);
    std::printf(
        "[ measure  ] penumbra width at pcf radius 1, 1.5, 2, 3, 4: %.3f %.3f %.3f %.3f %.3f mm; "
        "shadow_bias_texels 0 → 16: edge moved %.3f mm (want %.3f)\n",
        w1, w15, w2, w3, w4, hi - lo, want);
    EXPECT_LE(w1, w15);
    EXPECT_LE(w15, w2);
    EXPECT_GT(w4, w3);
    EXPECT_NEAR(hi - lo, want, 0.5 * texelMm);
    EXPECT_NEAR(shadowEdgeYmm({{"shadow_pcf_radius_texels", 4.0}}, library()), 25.0, 1.5 * texelMm);
}

// The floor lit 80° off its normal, an occluder 0.4 mm (two shadow texels) above it and
// 1 mm thick, from y = 26 mm up: rays from the floor at height y cross the occluder's
// underside at y + 0.4 tan 80° and its top at y + 1.4 tan 80°, so the floor is in shadow
// from y = 26 − 1.4 tan 80° = 18.06 mm up. Rows from 21 to 25 mm (clear of the penumbra,
// stretched 1/cos 80° along the floor, and of the occluder's own face, seen from y = 26)
// must stay dark: the normal offset (one texel at grazing light) must not lift the lookup
// past a caster this close.
TEST_F(Shadow, GrazingReceiverUnderACloseOccluderStaysDark) {
    const double theta = 80.0 * kPi / 180.0;
    auto doc = litScene(240, 512);
    doc["objects"].push_back(box({60, 60, 2}, {0, 0, 0}));
    doc["objects"].push_back(box({60, 29, 1}, {0, 40.5, 1.9}));
    doc["lights"][0]["to_light"] = {0.0, std::sin(theta), std::cos(theta)};
    const auto [on, off] = renderOnOff(doc, library());
    const double mmPerPx = 60.0 / on.width;
    double worst = 0.0;
    int count = 0;
    for (int y = 0; y < on.height; ++y) {
        const double ymm = 30.0 - (y + 0.5) * mmPerPx;
        if (ymm < 21.0 || ymm > 25.0) continue;
        for (int x = on.width / 8; x < 7 * on.width / 8; ++x) {
            worst = std::max<double>(worst, red(on, x, y) / red(off, x, y));
            ++count;
        }
    }
    std::printf(
        "[ measure  ] floor lit 80° off its normal under an occluder 0.4 mm above it: "
        "brightest shadowed pixel %.4f of its unshadowed value (%d pixels)\n",
        worst, count);
    ASSERT_GT(count, 2000);
    EXPECT_LT(worst, 0.05);
}
