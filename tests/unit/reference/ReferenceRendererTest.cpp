// The reference renderer (dermis reference) on scenes whose radiance is known exactly:
// a white plane lit head-on reads its irradiance (the profile integrates to 1), a uniform
// environment gives π·L, the KSK peak reads E·ρs·f0/(4m²); the image does not depend on
// the thread count; a cancelled render returns nothing. And the environment sampler's
// density against the solid angle it covers.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>

#include "dermis/physics/Sampling.h"
#include "dermis/physics/Srgb.h"
#include "dermis/reference/EnvironmentSampler.h"
#include "dermis/reference/ReferenceRenderer.h"
#include "support/TestSupport.h"
#include "unit/reference/ImageMean.h"

using namespace dermis;
using namespace dermis::reference;

namespace {

constexpr double kPi = std::numbers::pi;

// A square of side `sideMm` in z = 0 facing +z, units mm, under an orthographic camera
// that sees its central `viewMm`, one head-on directional light of irradiance 1.
Scene planeScene(double viewMm) {
    Scene s;
    s.unitsMm = 1.0;
    s.camera.projection = Projection::Orthographic;
    s.camera.eye = {0.0f, 0.0f, 50.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.orthoHeight = float(viewMm);
    LightDesc light;
    light.toLight = {0.0f, 0.0f, 1.0f};
    s.lights.push_back(light);
    s.render.width = s.render.height = 8;
    return s;
}

ReferenceObject square(double sideMm, const ReferenceMaterial* material) {
    ReferenceObject o;
    o.name = "square";
    const float h = float(sideMm / 2);
    o.positionsWorld = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
    o.normalsWorld.assign(4, glm::vec3(0, 0, 1));
    o.tangentsWorld.assign(4, glm::vec4(1, 0, 0, 1));
    o.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    o.indices = {0, 1, 2, 0, 2, 3};
    o.material = material;
    return o;
}

ReferenceMaterial whiteMaterial() {
    ReferenceMaterial m;
    m.desc.albedo = glm::vec3(1.0f);
    m.desc.specular.model = SpecularModel::None;
    return m;
}

}  // namespace

// E = 1 head-on, albedo 1, the profile normalised to white over a square far wider than its
// reach: every channel reads 1 (the plane of dermis render, docs/reference.md).
TEST(ReferenceRenderer, WhitePlaneReadsItsIrradiance) {
    const Scene scene = planeScene(20.0);
    const ReferenceMaterial white = whiteMaterial();
    const ReferenceObject plane = square(200.0, &white);
    ReferenceOptions options;
    options.samplesPerPixel = 512;
    const ImageF image = *renderReference(scene, std::span(&plane, 1), options);
    ASSERT_EQ(image.channels, 4);
    const glm::dvec3 m = test::meanRgb(image);
    // 64 pixels × 512 samples of a weight whose relative σ is about 1.5: σ_mean ≈ 0.8 %.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c], 1.0, 0.03) << "channel " << c;
    EXPECT_EQ(image.pixels[3], 1.0f);
}

// The same plane near an edge loses what the profile would carry from beyond it: the
// pixels within a millimetre of the border read well below 1 (the estimator sees the
// geometry, it does not assume an infinite plane).
TEST(ReferenceRenderer, PlaneEdgeLosesTheLightBeyondIt) {
    Scene scene = planeScene(4.0);
    scene.camera.eye = {10.0f, 0.0f, 50.0f};
    scene.camera.target = {10.0f, 0.0f, 0.0f};
    const ReferenceMaterial white = whiteMaterial();
    const ReferenceObject plane = square(20.0, &white);  // its edge at x = 10
    ReferenceOptions options;
    options.samplesPerPixel = 256;
    const ImageF image = *renderReference(scene, std::span(&plane, 1), options);
    // Column 3 (x ≈ 9.75 mm) lies just inside the edge: about half the profile is lost.
    double inside = 0.0;
    for (int y = 0; y < 8; ++y) inside += image.pixels[(size_t(y) * 8 + 3) * 4];
    inside /= 8.0;
    EXPECT_GT(inside, 0.3);
    EXPECT_LT(inside, 0.8);
    // Beyond the edge the camera sees the background.
    EXPECT_EQ(image.pixels[(size_t(4) * 8 + 7) * 4], 0.0f);
}

TEST(ReferenceRenderer, SameImageWhateverTheThreadCount) {
    Scene scene = planeScene(20.0);
    scene.render.width = 20;
    scene.render.height = 12;
    const ReferenceMaterial white = whiteMaterial();
    const ReferenceObject plane = square(200.0, &white);
    ReferenceOptions options;
    options.samplesPerPixel = 4;
    options.tileSize = 8;
    options.threads = 1;
    const ImageF one = *renderReference(scene, std::span(&plane, 1), options);
    options.threads = 3;
    const ImageF three = *renderReference(scene, std::span(&plane, 1), options);
    EXPECT_EQ(one.pixels, three.pixels);
    options.seed = 2;
    const ImageF other = *renderReference(scene, std::span(&plane, 1), options);
    EXPECT_NE(one.pixels, other.pixels);
}

TEST(ReferenceRenderer, RefusesAnEmptySceneAsTheRendererDoes) {
    const Scene scene = planeScene(20.0);
    EXPECT_NE(test::thrownMessage([&] {
                  renderReference(scene, std::span<const ReferenceObject>(), ReferenceOptions{});
              }).find("no objects to render"),
              std::string::npos);
}

TEST(ReferenceRenderer, CancelledRenderReturnsNothing) {
    const Scene scene = planeScene(20.0);
    const ReferenceMaterial white = whiteMaterial();
    const ReferenceObject plane = square(200.0, &white);
    std::atomic<bool> cancel{true};
    ReferenceOptions options;
    options.cancel = &cancel;
    EXPECT_FALSE(renderReference(scene, std::span(&plane, 1), options).has_value());
}

// KSK with N = V = L: f = F(1)·P_H(1, m)/(h·h) = f0/(4m²), so L = E·ρs·f0/(4m²) exactly
// (albedo 0: no diffuse).
TEST(ReferenceRenderer, KskPeakReadsItsClosedForm) {
    Scene scene = planeScene(20.0);
    scene.lights[0].intensity = 2.0f;
    ReferenceMaterial m;
    m.desc.albedo = glm::vec3(0.0f);
    m.desc.profile.kind = ProfileKind::None;
    m.desc.specular.rhoS = 0.5f;
    m.desc.specular.lobes = {{1.0f, 0.3f}};
    const ReferenceObject plane = square(200.0, &m);
    ReferenceOptions options;
    options.samplesPerPixel = 2;
    const ImageF image = *renderReference(scene, std::span(&plane, 1), options);
    const double expected = 2.0 * 0.5 * double(m.desc.specular.f0) / (4.0 * 0.3 * 0.3);
    EXPECT_NEAR(image.pixels[0], expected, 1e-5 * expected);
    EXPECT_NEAR(image.pixels[(size_t(5) * 8 + 2) * 4 + 1], expected, 1e-5 * expected);
}

// A uniform environment of radiance L over a white plane (profile none, no light): the
// plane sees the upper hemisphere, E = π·L, and reads π·L.
TEST(ReferenceRenderer, UniformEnvironmentGivesPiL) {
    Scene scene = planeScene(20.0);
    scene.lights.clear();
    ReferenceMaterial m = whiteMaterial();
    m.desc.profile.kind = ProfileKind::None;
    const ReferenceObject plane = square(200.0, &m);
    const ImageF sky{16, 8, 3, std::vector<float>(16 * 8 * 3, 0.25f)};
    ReferenceOptions options;
    options.samplesPerPixel = 64;
    options.environment = &sky;
    const ImageF image = *renderReference(scene, std::span(&plane, 1), options);
    const glm::dvec3 got = test::meanRgb(image);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], kPi * 0.25, 0.01 * kPi * 0.25);
}

// The sampler's density is what it draws with: a histogram of sampled directions over the
// map's texels matches the texels' probabilities, and pdf(direction) equals the sample's.
TEST(EnvironmentSampler, DrawsEachTexelByItsRadianceAndSolidAngle) {
    ImageF map{8, 4, 3, std::vector<float>(8 * 4 * 3, 0.0f)};
    auto set = [&](int x, int y, float v) {
        for (int c = 0; c < 3; ++c) map.pixels[(size_t(y) * 8 + x) * 3 + c] = v;
    };
    set(1, 0, 1.0f);  // a polar texel: small solid angle
    set(5, 1, 4.0f);
    set(6, 2, 2.0f);
    const EnvironmentSampler s(map, 1.0, {30.0}, "test map");
    ASSERT_FALSE(s.black());
    double solid[4];
    for (int y = 0; y < 4; ++y)
        solid[y] = (2 * kPi / 8) * (std::cos(kPi * y / 4) - std::cos(kPi * (y + 1) / 4));
    const double total = 1.0 * solid[0] + 4.0 * solid[1] + 2.0 * solid[2];
    int hits[3] = {0, 0, 0};
    physics::Pcg32 rng = physics::streamFor(7, 0);
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const auto smp = s.sample(rng.uniform(), rng.uniform());
        ASSERT_GT(smp.pdf, 0.0);
        EXPECT_NEAR(s.pdf(smp.direction), smp.pdf, 1e-9 * smp.pdf);
        const double r = smp.radiance.r;
        hits[r == 1.0 ? 0 : r == 4.0 ? 1 : 2]++;
        EXPECT_TRUE(r == 1.0 || r == 4.0 || r == 2.0);
    }
    EXPECT_NEAR(hits[0] / double(n), 1.0 * solid[0] / total, 0.005);
    EXPECT_NEAR(hits[1] / double(n), 4.0 * solid[1] / total, 0.005);
    EXPECT_NEAR(hits[2] / double(n), 2.0 * solid[2] / total, 0.005);
    // An all-black map draws nothing.
    const EnvironmentSampler black(ImageF{4, 2, 3, std::vector<float>(24, 0.0f)}, 1.0, {}, "black");
    EXPECT_TRUE(black.black());
    EXPECT_EQ(black.sample(0.5, 0.5).pdf, 0.0);
    EXPECT_NE(test::thrownMessage([] {
                  EnvironmentSampler(ImageF{4, 2, 1, std::vector<float>(8, 1.0f)}, 1.0, {}, "grey");
              }).find("grey"),
              std::string::npos);
}

// The estimator's error falls as spp^(−½): on the white plane, whose exact value is 1, the
// pixels' RMS error at 128 spp is a quarter of that at 8 (16² pixels: each RMS is known to
// about 5 %, so the ratio to about 7 %).
TEST(ReferenceRenderer, ErrorFallsAsOneOverRootSpp) {
    Scene scene = planeScene(20.0);
    scene.render.width = scene.render.height = 16;
    const ReferenceMaterial white = whiteMaterial();
    const ReferenceObject plane = square(200.0, &white);
    auto rmsError = [&](int spp) {
        ReferenceOptions options;
        options.samplesPerPixel = spp;
        const ImageF image = *renderReference(scene, std::span(&plane, 1), options);
        double s = 0.0;
        for (size_t i = 0; i < 256; ++i)
            for (int c = 0; c < 3; ++c) s += std::pow(image.pixels[i * 4 + c] - 1.0, 2.0);
        return std::sqrt(s / (256 * 3));
    };
    const double ratio = rmsError(8) / rmsError(128);
    EXPECT_GT(ratio, 4.0 * 0.8);
    EXPECT_LT(ratio, 4.0 * 1.2);
}

// Maps are sampled as GL samples them: bilinear between texel centres, repeating past either
// edge (negative UVs and UVs above 1 included), at UVs that fall between texels.
TEST(ReferenceTexture, BilinearBetweenCentresAndRepeatingPastTheEdges) {
    const Image8 stripe{2, 1, 3, {0, 0, 0, 255, 255, 255}};  // black, white
    const ReferenceTexture t = ReferenceTexture::colour(stripe, false, "stripe");
    EXPECT_DOUBLE_EQ(t.sample({0.25, 0.5}).r, 0.0);  // texel 0's centre
    EXPECT_DOUBLE_EQ(t.sample({0.75, 0.3}).g, 1.0);  // texel 1's centre, any v
    EXPECT_DOUBLE_EQ(t.sample({0.5, 0.5}).b, 0.5);   // halfway between the centres
    EXPECT_DOUBLE_EQ(t.sample({0.0, 0.5}).r, 0.5);   // the edge: texel 1 wrapped in
    EXPECT_DOUBLE_EQ(t.sample({0.375, 0.5}).r, 0.25);
    EXPECT_DOUBLE_EQ(t.sample({-0.75, 0.5}).r, 0.0);  // ≡ 0.25
    EXPECT_DOUBLE_EQ(t.sample({1.75, -2.0}).r, 1.0);  // ≡ 0.75
    // sRGB decoding of colour maps; grey roles read luma as the renderer's upload does.
    const Image8 one{1, 1, 3, {100, 200, 50}};
    EXPECT_NEAR(ReferenceTexture::colour(one, true, "one").sample({0.3, 0.7}).g,
                physics::decodeSrgb8(200), 1e-7);
    EXPECT_DOUBLE_EQ(ReferenceTexture::grey(one, "one").sample({0.5, 0.5}).r,
                     double(float((100 * 77 + 200 * 150 + 50 * 29) >> 8) / 255.0f));
    const Image8 greyMap{1, 1, 1, {51}};
    EXPECT_DOUBLE_EQ(ReferenceTexture::colour(greyMap, false, "grey").sample({0.5, 0.5}).b,
                     double(51.0f / 255.0f));
    EXPECT_NE(test::thrownMessage([] {
                  ReferenceTexture::grey(Image8{2, 2, 3, std::vector<uint8_t>(5)}, "short.png");
              }).find("short.png"),
              std::string::npos);
}
