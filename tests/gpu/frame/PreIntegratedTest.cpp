// render.method "pre-integrated" (Penner & Borshukov 2011) on llvmpipe against what it must
// render: spheres of 2 to 50 mm lit from the side, whose terminator is the ring integral
// (computed here by brute force, not by the LUT's code), a 500 mm sphere that is N·L, a
// lit plane whose plateau is E·albedo as in texture space, the views it has not refused
// naming the method, and the camera-only rule.
#include <cmath>
#include <numbers>

#include "dermis/base/Error.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/physics/GaussianSum.h"
#include "dermis/render/PassTimer.h"
#include "gpu/GpuFixture.h"
#include "support/RingIntegral.h"

using namespace dermis;
using dermis::test::GpuTest;
using PreIntegrated = GpuTest;

namespace {

constexpr int kSizePx = 96;

// A white sphere of radius r mm (units_mm 1) seen along −Z by an orthographic camera that
// frames it with 10 % margin, lit along +X by one unshadowed directional light of
// irradiance 1: the equator's pixel at x reads E·D(x/r, r) per channel.
// With unitsMm ≠ 1 the same sphere is radiusMm/unitsMm scene units across: the curvature
// reaches the LUT in mm⁻¹ through units_mm.
nlohmann::json sideLitSphere(double radiusMm, double unitsMm = 1.0) {
    nlohmann::json doc = test::flatPlaneScene(kSizePx, 32);
    const double r = radiusMm / unitsMm;  // scene units
    doc["units_mm"] = unitsMm;
    doc["objects"][0]["mesh"] = "builtin:sphere";
    doc["objects"][0]["transform"]["scale"] = r;
    doc["objects"][0]["transform"]["translate"] = {300.0 * r, -200.0 * r, 100.0 * r};
    doc["camera"]["eye"] = {300.0 * r, -200.0 * r, 104.0 * r};
    doc["camera"]["target"] = {300.0 * r, -200.0 * r, 100.0 * r};
    doc["camera"]["ortho_height"] = 2.2 * r;
    doc["lights"][0]["to_light"] = {1.0, 0.0, 0.0};
    doc["materials"]["skin"]["albedo"] = {1.0, 1.0, 1.0};
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    doc["render"]["method"] = "pre-integrated";
    return doc;
}

struct EquatorSample {
    double cosTheta;  // N·L = x/r
    glm::dvec3 radiance;
};

// The row just below the image centre (y = −½ pixel: N·L = x/r whatever y), from
// |x/r| ≤ limit.
std::vector<EquatorSample> equator(gl::ShaderLibrary& lib, const nlohmann::json& doc,
                                   double limit) {
    Renderer r(parseScene(doc, {}), lib);
    r.render();
    const ImageF img = r.readRadiance();
    const double radius = doc["objects"][0]["transform"]["scale"].get<double>();  // scene units
    const double worldPerPixel = 2.2 * radius / kSizePx;
    std::vector<EquatorSample> out;
    const int row = kSizePx / 2;
    for (int px = 0; px < kSizePx; ++px) {
        const double x = (px + 0.5 - 0.5 * kSizePx) * worldPerPixel;
        if (std::abs(x / radius) > limit) continue;
        const float* p = &img.pixels[(size_t(row) * img.width + px) * 4];
        out.push_back({x / radius, {p[0], p[1], p[2]}});
    }
    return out;
}

}  // namespace

TEST_F(PreIntegrated, SideLitSpheresTerminatorIsTheRingIntegral) {
    const physics::GaussianSum profile = physics::gpuGems3SkinProfile();
    constexpr double kTolerance = 2e-3;
    // units_mm 1 and, for two radii, 0.25 and 18 (the head's): the same sphere in mm.
    for (const auto& [radiusMm, unitsMm] : std::vector<std::pair<double, double>>{
             {2.0, 1.0}, {5.0, 1.0}, {20.0, 1.0}, {50.0, 1.0}, {2.0, 0.25}, {20.0, 18.0}}) {
        double worst = 0.0, largestSpread = 0.0;
        for (const EquatorSample& s : equator(library(), sideLitSphere(radiusMm, unitsMm), 0.8)) {
            const glm::dvec3 want =
                test::ringIntegralBruteForce(profile, s.cosTheta, radiusMm, 20'000);
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(s.radiance[c] - want[c]));
                largestSpread =
                    std::max(largestSpread, std::abs(want[c] - std::max(s.cosTheta, 0.0)));
                // The LUT's bilinear steps (128 N·L × 64 curvatures), fp16 and the facets:
                // 7e-4 measured.
                EXPECT_NEAR(s.radiance[c], want[c], kTolerance)
                    << "r " << radiusMm << " mm, N·L " << s.cosTheta << ", channel " << c;
            }
        }
        std::printf(
            "[ measure  ] pre-integrated sphere r = %g mm (units_mm %g, away from the origin): "
            "terminator within %.4f of the ring integral; the ring moves up to %.4f from N·L\n",
            radiusMm, unitsMm, worst, largestSpread);
        // The test can fail: up to 20 mm the ring integral is further from N·L than
        // many times the tolerance (0.15 at 2 mm, 0.014 at 20 mm).
        if (radiusMm <= 20.0) {
            EXPECT_GT(largestSpread, 5.0 * kTolerance) << radiusMm;
        }
    }
}

TEST_F(PreIntegrated, A500MmSphereIsNDotL) {
    for (const EquatorSample& s : equator(library(), sideLitSphere(500.0), 0.9))
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(s.radiance[c], std::max(s.cosTheta, 0.0), 0.01)
                << "N·L " << s.cosTheta << ", channel " << c;
}

TEST_F(PreIntegrated, LitPlanePlateauIsIrradianceTimesAlbedoAsInTextureSpace) {
    auto doc = test::flatPlaneScene(16, 64);
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    doc["materials"]["skin"]["albedo"] = {0.6, 0.4, 0.3};
    doc["lights"][0]["intensity"] = 2.0;
    auto centre = [&](const char* method) {
        doc["render"]["method"] = method;
        Renderer r(parseScene(doc, {}), library());
        r.render();
        const ImageF img = r.readRadiance();
        const float* p = &img.pixels[(size_t(8) * img.width + 8) * 4];
        return glm::dvec3(p[0], p[1], p[2]);
    };
    const glm::dvec3 pre = centre("pre-integrated"), tsd = centre("texture-space");
    const glm::dvec3 want = 2.0 * glm::dvec3(0.6, 0.4, 0.3);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(pre[c], want[c], 3e-3 * want[c]) << c;
        EXPECT_NEAR(pre[c], tsd[c], 3e-3 * want[c]) << c;
    }
}

TEST_F(PreIntegrated, RefusesTheViewsOfTextureSpaceNamingTheMethod) {
    auto doc = sideLitSphere(10.0);
    doc["lights"][0]["shadow"] = true;
    for (const char* view : {"irradiance", "blur:1", "stretch", "transmission", "thickness"}) {
        doc["render"]["view"] = view;
        const std::string msg =
            test::thrownMessage([&] { Renderer r(parseScene(doc, {}), library()); });
        EXPECT_NE(msg.find("render.view: '" + std::string(view) + "'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("\"pre-integrated\""), std::string::npos) << msg;
    }
    // And a renderer switched to it keeps rendering what it rendered.
    doc["render"]["view"] = "blur:1";
    doc["render"]["method"] = "texture-space";
    Renderer r(parseScene(doc, {}), library());
    r.render();
    auto switched = doc;
    switched["render"]["method"] = "pre-integrated";
    EXPECT_THROW(r.setScene(parseScene(switched, {})), Error);
    EXPECT_EQ(r.scene().render.method, RenderMethod::TextureSpace);
}

TEST_F(PreIntegrated, CameraMovesAreViewOnlyMethodSwitchesAreNot) {
    const auto doc = sideLitSphere(10.0);
    auto moved = doc;
    moved["camera"]["eye"] = {1.0, 2.0, 40.0};
    auto texture = doc;
    texture["render"]["method"] = "texture-space";
    EXPECT_TRUE(Renderer::isViewOnlyChange(parseScene(doc, {}), parseScene(moved, {})));
    EXPECT_FALSE(Renderer::isViewOnlyChange(parseScene(doc, {}), parseScene(texture, {})));
    // No UV-space targets and no UV passes: the first frame runs shadow (there is a
    // shadowed light), composite and output; after a camera move only composite and output.
    auto shadowed = doc;
    shadowed["lights"][0]["shadow"] = true;
    auto shadowedMoved = shadowed;
    shadowedMoved["camera"]["eye"] = {1.0, 2.0, 40.0};
    Renderer r(parseScene(shadowed, {}), library());
    PassTimer timer;
    r.render(&timer);
    EXPECT_EQ(timer.ran(),
              (std::vector<PassId>{PassId::Shadow, PassId::Composite, PassId::Output}));
    EXPECT_EQ(r.uvTargets(0), nullptr);
    EXPECT_EQ(r.uvTargetBytes(), 0u);
    r.setScene(parseScene(shadowedMoved, {}));
    r.render(&timer);
    EXPECT_EQ(timer.ran(), (std::vector<PassId>{PassId::Composite, PassId::Output}));
}

namespace {

// Relative spread (σ/mean) of each channel over the centre of a plane whose normal map
// tilts up to ±20° about the tangent in a sine of period 7.3 texels (2.85 mm on the 100 mm
// plane; not a power of two, so no mip level averages it out exactly), lit at 45° across
// the stripes, one pixel per texel.
glm::dvec3 stripeContrast(gl::ShaderLibrary& lib, const char* method, const char* profile) {
    const auto dir = test::scratchDir(std::string("PreIntegrated.Stripes.") + method + profile);
    const int n = 256;
    Image8 normals{n, n, 3, {}};
    const double tilt = 20.0 * std::numbers::pi / 180.0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double s = std::sin(tilt * std::sin(2.0 * std::numbers::pi * x / 7.3));
            normals.pixels.push_back(uint8_t(std::lround(255 * (0.5 + 0.5 * s))));
            normals.pixels.push_back(128);
            normals.pixels.push_back(
                uint8_t(std::lround(255 * (0.5 + 0.5 * std::sqrt(1.0 - s * s)))));
        }
    io::writePng(dir / "stripes.png", normals);
    auto doc = test::flatPlaneScene(n, n);
    doc["materials"]["skin"]["normal_map"] = (dir / "stripes.png").string();
    doc["materials"]["skin"]["profile"] = profile;
    doc["lights"][0]["to_light"] = {std::sqrt(0.5), 0.0, std::sqrt(0.5)};
    doc["render"]["method"] = method;
    Renderer r(parseScene(doc, {}), lib);
    r.render();
    const ImageF img = r.readRadiance();
    glm::dvec3 sum(0.0), sum2(0.0);
    int count = 0;
    for (int y = 96; y < 160; ++y)
        for (int x = 32; x < 224; ++x) {
            const float* p = &img.pixels[(size_t(y) * img.width + x) * 4];
            const glm::dvec3 v(p[0], p[1], p[2]);
            sum += v;
            sum2 += v * v;
            ++count;
        }
    const glm::dvec3 mean = sum / double(count);
    return glm::sqrt(glm::max(sum2 / double(count) - mean * mean, glm::dvec3(0.0))) / mean;
}

}  // namespace

TEST_F(PreIntegrated, RedSeesTheNormalMapBlurredMoreThanBlue) {
    // Dry skin shows the stripes alike in every channel. Pre-integrated skin reads each
    // channel's normal as the profile's weights over per-term mip levels: red, most of whose
    // weight is in wide terms, loses most of the stripes; blue, nearly all in terms narrower
    // than a texel, keeps them; as texture-space diffusion blurs red's irradiance more than
    // blue's. The profile's own transfer at this period, Σ w_i exp(−2π² v_i/λ²), keeps 0.424
    // of red and 0.947 of blue (ratio 0.45); llvmpipe measured red / blue 0.45 for
    // pre-integrated and 0.44 for texture space, each channel within 5 % of the other
    // method's. (Dry reads the map through the composite's anisotropic sampler, which on
    // llvmpipe softens even a one-texel footprint a little: 0.213 against 0.245 for blue.)
    const glm::dvec3 dry = stripeContrast(library(), "pre-integrated", "none");
    const glm::dvec3 pre = stripeContrast(library(), "pre-integrated", "gpu-gems-3");
    const glm::dvec3 tsd = stripeContrast(library(), "texture-space", "gpu-gems-3");
    std::printf(
        "[ measure  ] stripe contrast R / G / B: dry %.3f / %.3f / %.3f, pre-integrated "
        "%.3f / %.3f / %.3f, texture-space %.3f / %.3f / %.3f\n",
        dry.r, dry.g, dry.b, pre.r, pre.g, pre.b, tsd.r, tsd.g, tsd.b);
    EXPECT_NEAR(dry.r, dry.b, 0.01);
    EXPECT_GT(dry.b, 0.1);
    EXPECT_LT(pre.r, 0.55 * pre.b);
    EXPECT_LT(pre.g, pre.b);
    EXPECT_GT(pre.b, 0.9 * dry.b);
    EXPECT_LT(tsd.r, 0.55 * tsd.b);  // the physics the method imitates
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(pre[c], tsd[c], 0.15 * tsd[c]) << c;
}
