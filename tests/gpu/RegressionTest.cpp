// Defects found on real scenes (issue 8), each pinned by a test that failed before its fix:
//  1. albedo texels of exactly 0 at mix 0 and 1 (GLSL's pow(0, 0) is undefined);
//  2. a dark line along UV borders that cross the texel grid diagonally;
//  3. profiles of up to kMaxProfileGaussians terms and kMaxSpecularLobes lobes render;
//  4. the stretch chain never samples the texture it draws into;
//  5. views and UV coverage are checked when a scene is set, never mid-frame.
#include <cmath>
#include <fstream>
#include <numbers>

#include "GpuFixture.h"
#include "dermis/base/Error.h"
#include "dermis/shaders/limits.h"

using namespace dermis;
using dermis::test::GpuTest;

namespace {

double phi(double x) {
    return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

// Albedo 1 for texel columns x < size/2, exactly 0 beyond.
std::filesystem::path writeBlackWhiteStep(const std::filesystem::path& dir, int size) {
    Image8 img{size, size, 3, std::vector<uint8_t>(size_t(size) * size * 3, 0)};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size / 2; ++x)
            for (int c = 0; c < 3; ++c) img.pixels[(size_t(y) * size + x) * 3 + c] = 255;
    auto p = dir / "step.png";
    io::writePng(p, img);
    return p;
}

nlohmann::json profileJson(const physics::GaussianSum& profile) {
    nlohmann::json gaussians = nlohmann::json::array();
    for (const auto& t : profile.terms)
        gaussians.push_back({{"variance_mm2", t.varianceMm2},
                             {"weights", {t.weightsRgb.x, t.weightsRgb.y, t.weightsRgb.z}}});
    return {{"gaussians", gaussians}};
}

}  // namespace

// ---- 1. albedo^0 = 1 for albedo 0 -------------------------------------------------

class BlackAlbedoStep : public GpuTest, public ::testing::WithParamInterface<double> {};

// A uniformly lit plane whose albedo steps from 1 to exactly 0. The final diffuse is
// [Σ w Φ ⊛ (albedo^mix · E)] · albedo^(1−mix): for mix 1 the profile's step response on
// both sides, for mix 0 the sharp step albedo·E, for mix 0.5 the step response on the
// white side and 0 on the black side. Read on screen (the composite's output).
TEST_P(BlackAlbedoStep, MatchesStepResponse) {
    const double mix = GetParam();
    // One pixel per texel: the composite's albedo fetch lands on texel centres, so the
    // expected post-scatter albedo is the step itself (no texture filtering to model).
    const int irradianceSize = 256, pixels = 256;
    const auto dir = test::scratchDir("BlackAlbedoStep_" + std::to_string(int(mix * 100)));
    auto doc = test::flatPlaneScene(pixels, irradianceSize);
    doc["materials"]["skin"]["albedo"] = writeBlackWhiteStep(dir, irradianceSize).string();
    doc["materials"]["skin"]["mix"] = mix;
    const physics::GaussianSum profile = physics::gpuGems3SkinProfile();
    doc["materials"]["skin"]["profile"] = profileJson(profile);
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const ImageF img = r.readRadiance();
    const auto white = profile.normalizedToWhite();
    const double mmPerPixel = 100.0 / pixels, mmPerTexel = 100.0 / irradianceSize;
    const int y = pixels / 2;
    double maxErr = 0.0;
    for (int x = 1; x < pixels - 1; ++x) {
        const double xMm = (x + 0.5 - pixels / 2) * mmPerPixel;
        // The composite fetches the post-scatter albedo filtered over the pixel footprint
        // (trilinear, anisotropic): the pixel pair at the edge sees both sides of the
        // step. That is texture filtering, one pixel wide, not diffusion: skip it.
        if (mix < 1.0 && std::abs(xMm) < mmPerPixel) continue;
        const double albedo = xMm < 0.0 ? 1.0 : 0.0;
        for (int ch = 0; ch < 3; ++ch) {
            double scattered = 0.0;  // Σ w Φ(−x/σ): the step response of the profile
            for (const auto& t : white.terms) {
                const double sigma = std::sqrt(t.varianceMm2);
                scattered +=
                    t.weightsRgb[ch] * (sigma < 0.5 * mmPerTexel ? albedo : phi(-xMm / sigma));
            }
            const double expected = mix == 0.0   ? albedo
                                    : mix == 1.0 ? scattered
                                                 : scattered * std::pow(albedo, 1.0 - mix);
            const double got = img.pixels[(size_t(y) * img.width + x) * 4 + ch];
            if (std::getenv("DERMIS_DEBUG_STEP") && ch == 0)
                std::printf("%d %.4f %.4f\n", x, got, expected);
            maxErr = std::max(maxErr, std::abs(got - expected));
        }
    }
    std::printf("[ measure  ] mix %.1f: max |L − expected| = %.4f of the step\n", mix, maxErr);
    EXPECT_LE(maxErr, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Mix, BlackAlbedoStep, ::testing::Values(0.0, 0.5, 1.0),
                         [](const auto& param) {
                             return "mix_" + std::to_string(int(std::lround(param.param * 100)));
                         });

// ---- 2. seams diagonal to the texel grid ------------------------------------------

namespace {

// The plane x ∈ [−50, 50] (scene units), split at x = 0 into two islands. Each half is
// mapped to a square of 0.32 × 0.32 in UV rotated by `degrees` about its own centre, so
// every chart border crosses the texel grid diagonally.
std::filesystem::path writeRotatedIslands(const std::filesystem::path& dir, double degrees) {
    auto p = dir / "rotated_islands.obj";
    std::ofstream out(p);
    out << "v -50 -50 0\nv 0 -50 0\nv 0 50 0\nv -50 50 0\n";
    out << "v 0 -50 0\nv 50 -50 0\nv 50 50 0\nv 0 50 0\n";
    const double a = degrees * std::numbers::pi / 180.0, h = 0.16;
    const double corners[4][2] = {{-h, -2 * h}, {h, -2 * h}, {h, 2 * h}, {-h, 2 * h}};
    // Each half is 50 × 100 units: its UV rectangle is 0.16 × 0.32 wide (same scale).
    for (double cu : {0.27, 0.73})
        for (const auto& c : corners) {
            const double u = cu + (c[0] * std::cos(a) - c[1] * std::sin(a));
            const double v = 0.5 + (c[0] * std::sin(a) + c[1] * std::cos(a));
            out << "vt " << u << " " << v << "\n";
        }
    out << "vn 0 0 1\n";
    out << "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    out << "f 5/5/1 6/6/1 7/7/1\nf 5/5/1 7/7/1 8/8/1\n";
    return p;
}

struct SeamCase {
    const char* name;
    int pixels;
    double degrees;
};

}  // namespace

class DiagonalSeam : public GpuTest, public ::testing::WithParamInterface<SeamCase> {};

// Under uniform light a flat plane is flat after any diffusion: every pixel must hold the
// plateau. The default seam mode may not darken the chart borders (the seam at x = 0 and
// the plane's outline) by more than 0.5 %.
TEST_P(DiagonalSeam, DefaultModeShowsNoLine) {
    const SeamCase& c = GetParam();
    const auto dir = test::scratchDir(std::string("DiagonalSeam_") + c.name);
    auto doc = test::flatPlaneScene(c.pixels, 256);
    doc["objects"][0] = {{"mesh", writeRotatedIslands(dir, c.degrees).string()},
                         {"material", "skin"}};
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    doc["units_mm"] = 0.5;
    doc["render"].erase("seams");  // the default
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const ImageF img = r.readRadiance();
    const float plateau = img.pixels[(size_t(img.height / 2) * img.width + img.width / 4) * 4];
    float lo = plateau;
    int where = 0;
    for (int y = 1; y < img.height - 1; ++y)
        for (int x = 1; x < img.width - 1; ++x) {
            const float v = img.pixels[(size_t(y) * img.width + x) * 4];
            if (v < lo) {
                lo = v;
                where = y * img.width + x;
            }
        }
    const double dip = 1.0 - lo / plateau;
    if (std::getenv("DERMIS_DEBUG_SEAM")) {
        Image8 map{img.width, img.height, 3,
                   std::vector<uint8_t>(size_t(img.width) * img.height * 3)};
        for (size_t i = 0; i < size_t(img.width) * img.height; ++i) {
            const double d = 1.0 - img.pixels[i * 4] / plateau;
            map.pixels[i * 3] = static_cast<uint8_t>(std::clamp(d * 255.0 / 0.02, 0.0, 255.0));
            map.pixels[i * 3 + 1] = static_cast<uint8_t>(std::clamp(-d * 255.0 / 0.02, 0.0, 255.0));
        }
        io::writePng(dir / "dip.png", map);
        std::printf("[ debug    ] %s\n", (dir / "dip.png").c_str());
    }
    std::printf("[ measure  ] %s: dip %.4f at pixel (%d, %d)\n", c.name, dip, where % img.width,
                where / img.width);
    EXPECT_LE(dip, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Seams, DiagonalSeam,
                         ::testing::Values(SeamCase{"rotated_30deg_128px", 128, 30.0},
                                           SeamCase{"rotated_30deg_512px", 512, 30.0},
                                           SeamCase{"rotated_45deg_128px", 128, 45.0},
                                           SeamCase{"rotated_45deg_512px", 512, 45.0}),
                         [](const auto& param) { return std::string(param.param.name); });

// ---- 3. the largest counts the scene keys accept ----------------------------------

// kMaxProfileGaussians terms, widths spread so every term gets its own level: under
// uniform light the plateau is E·albedo, whatever the count.
TEST_F(GpuTest, ProfileOfMaximumTermCountRenders) {
    physics::GaussianSum profile;
    for (int i = 0; i < kMaxProfileGaussians; ++i)
        profile.terms.push_back({0.2 * std::pow(1.5, i), {1.0 / (i + 1), 1.0, 0.5 + 0.03 * i}});
    auto doc = test::flatPlaneScene(32, 128);
    doc["materials"]["skin"]["profile"] = profileJson(profile);
    doc["materials"]["skin"]["mix"] = 0.5;
    Renderer r(parseScene(doc, {}), library());
    r.render();
    ASSERT_NE(r.uvTargets(0), nullptr);
    EXPECT_EQ(r.uvTargets(0)->irradiance.size(), size_t(kMaxProfileGaussians) + 1);
    const ImageF img = r.readRadiance();
    const size_t centre = (size_t(16) * img.width + 16) * 4;
    for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(img.pixels[centre + ch], 0.5, 0.005) << "channel " << ch;
}

// Lobes beyond the fourth used to be dropped: with all the weight in lobes
// kMaxSpecularLobes − 3 … kMaxSpecularLobes, the specular equals that of the same lobes
// listed first.
TEST_F(GpuTest, AllSpecularLobesContribute) {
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

// ---- 4. no feedback loop in the stretch chain ---------------------------------------

// One wide Gaussian (σ = 4 mm on a 0.4 mm/texel plane) makes BlurSchedule split level 1
// into several passes, each refining the level in place; with the coverage mask the
// stretch chain does the same. No pass may sample the texture its framebuffer writes
// (gl::Framebuffer checks every draw's inputs in debug and test builds), and the chain's
// result matches the stretch the plane has: 1/0.390625 texels per mm everywhere.
TEST_F(GpuTest, SplitStretchStepReadsNoTextureItWrites) {
    auto doc = test::flatPlaneScene(16, 256);
    doc["materials"]["skin"]["profile"] = {
        {"gaussians", {{{"variance_mm2", 16.0}, {"weights", {1, 1, 1}}}}}};
    doc["materials"]["skin"]["mix"] = 1.0;
    Renderer r(parseScene(doc, {}), library());
    const UvTargets* uv = r.uvTargets(0);
    ASSERT_NE(uv, nullptr);
    int passesOfLevel1 = 0;
    for (const auto& p : uv->plan.passes) passesOfLevel1 += p.level == 1;
    ASSERT_GE(passesOfLevel1, 2) << "the schedule no longer splits this step; widen the Gaussian";
    EXPECT_NO_THROW(r.render());
    const auto s = uv->stretch.back().readFloat(2);
    const double expected = 256.0 / 100.0;
    EXPECT_NEAR(s[(128 * 256 + 128) * 2], expected, expected * 2e-3);
    EXPECT_NEAR(s[(128 * 256 + 128) * 2 + 1], expected, expected * 2e-3);
}

// ---- 5. views and coverage checked when the scene is set -----------------------------

TEST_F(GpuTest, ViewBeyondProfileLevelsIsRefusedWhenSceneIsSet) {
    auto doc = test::flatPlaneScene(16, 64);
    doc["materials"]["skin"]["profile"] = {
        {"gaussians", {{{"variance_mm2", 1.0}, {"weights", {1, 1, 1}}}}}};
    doc["render"]["view"] = "blur:3";
    try {
        Renderer r(parseScene(doc, {}), library());
        FAIL() << "constructed a renderer for a level the profile does not have";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("render.view"), std::string::npos) << e.what();
    }
    doc["render"]["view"] = "blur:1";
    Renderer r(parseScene(doc, {}), library());
    EXPECT_NO_THROW(r.render());
    doc["render"]["view"] = "blur:2";
    EXPECT_THROW(r.setScene(parseScene(doc, {})), Error);
}

TEST_F(GpuTest, MeshCoveringNoTexelIsRefusedWhenSceneIsSet) {
    const auto dir = test::scratchDir("NoCoverage");
    auto p = dir / "outside.obj";
    std::ofstream(p)
        << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 2 2\nvt 3 2\nvt 2 3\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n";
    auto doc = test::flatPlaneScene(16, 64);
    doc["objects"][0] = {{"mesh", p.string()}, {"material", "skin"}};
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    EXPECT_THROW(Renderer(parseScene(doc, {}), library()), Error);
}

// ---- the GPU blur against the CPU reference (docs/architecture.md §Tests)
// --------------------------------

// One separable step of BlurChainPass on an irregular image and an irregular chart mask,
// against physics::blurSeparable (the sampling model written out on the CPU): equal to
// fp16 storage and the GPU's bilinear weight precision, with and without the mask.
TEST_F(GpuTest, BlurStepMatchesCpuReference) {
    const int n = 64;
    std::vector<glm::vec4> src(size_t(n) * n);
    std::vector<float> mask(size_t(n) * n);
    uint32_t state = 12345;
    auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 24) / 256.0f;  // k/256: exact in fp16
    };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            // Two charts: a disc and a rotated band, with empty texels between them.
            const float dx = x - 20.5f, dy = y - 30.5f;
            const bool disc = dx * dx + dy * dy < 15.0f * 15.0f;
            const bool band = std::abs(0.6f * x - 0.8f * y + 10.0f) < 6.0f && x > 36;
            mask[size_t(y) * n + x] = (disc || band) ? 1.0f : 0.0f;
            src[size_t(y) * n + x] = glm::vec4(next(), next(), next(), 1.0f);
        }
    const double spacingTexels = 1.7;
    BlurChainPass pass(library());
    for (const bool useMask : {false, true}) {
        std::vector<glm::vec4> premultiplied = src;
        if (useMask)
            for (size_t i = 0; i < src.size(); ++i) premultiplied[i] *= mask[i];
        auto texture = [n](GLenum format, const char* label) {
            return gl::Texture({.internalFormat = format, .width = n, .height = n}, label);
        };
        gl::Texture source = texture(GL_RGBA16F, "test source"),
                    coverage = texture(GL_R8, "test coverage");
        gl::Texture scratch = texture(GL_RGBA16F, "test scratch"),
                    destination = texture(GL_RGBA16F, "test dest");
        source.upload(GL_RGBA, GL_FLOAT, premultiplied.data());
        coverage.upload(GL_RED, GL_FLOAT, mask.data());
        gl::Framebuffer scratchFb({{GL_COLOR_ATTACHMENT0, &scratch}}, "test scratch");
        gl::Framebuffer destinationFb({{GL_COLOR_ATTACHMENT0, &destination}}, "test dest");
        BlurChainPass::Step step;
        step.source = &source;
        step.stretch = nullptr;
        step.uniformStretchTexelsPerMm = glm::vec2(1.0f);
        step.coverage = &coverage;
        step.useMask = useMask;
        step.deltaSigmaMm = spacingTexels / physics::kSpacingCompensation;
        pass.blurStep(step, scratchFb, scratch, destinationFb);
        const std::vector<float> gpu = destination.readFloat(4);
        const std::vector<glm::vec4> cpu = physics::blurSeparable(
            premultiplied, n, n, spacingTexels, spacingTexels, useMask ? &mask : nullptr);
        double maxErr = 0.0;
        for (size_t i = 0; i < cpu.size(); ++i) {
            if (useMask && mask[i] < 0.5f) continue;  // the GPU writes 0 there, the CPU copies
            for (int c = 0; c < 3; ++c)
                maxErr = std::max(maxErr, std::abs(double(gpu[i * 4 + c]) - cpu[i][c]));
        }
        std::printf(
            "[ measure  ] blur step, spacing %.1f texels, mask %s: max |GPU − CPU| = %.5f\n",
            spacingTexels, useMask ? "on" : "off", maxErr);
        EXPECT_LE(maxErr, 3e-3);
    }
}

// ---- hostile sizes: UV targets beyond the memory budget --------------------------------

// 200 diffusing objects at 1024² would take about 20 GiB of UV-space targets: refused
// when the scene is set, naming the key, before any of it is allocated.
TEST_F(GpuTest, UvTargetsBeyondTheBudgetAreRefusedBeforeAllocation) {
    auto doc = test::flatPlaneScene(16, 1024);
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    nlohmann::json objects = nlohmann::json::array();
    for (int i = 0; i < 200; ++i)
        objects.push_back(
            {{"mesh", "builtin:plane"},
             {"transform", {{"scale", 10}, {"translate", {i % 10 * 10 - 45, i / 10 * 5 - 45, 0}}}},
             {"material", "skin"}});
    doc["objects"] = objects;
    try {
        Renderer r(parseScene(doc, {}), library());
        FAIL() << "200 objects at 1024² were allocated";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("render.irradiance_size"), std::string::npos) << msg;
        EXPECT_NE(msg.find("200 diffusing objects"), std::string::npos) << msg;
        EXPECT_NE(msg.find("GiB"), std::string::npos) << msg;
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
