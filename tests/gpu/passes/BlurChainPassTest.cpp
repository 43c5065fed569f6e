// The blur chain (BlurChainPass) against its CPU references, on llvmpipe at small sizes:
//  - one separable step against physics::blurSeparable, with and without the chart mask;
//  - the edge response of the whole chain on a flat plane against the sum of Gaussians it
//    was given, at every LOD;
//  - an albedo step to exactly 0 at every mix (GLSL's pow(0, 0) is undefined) against the
//    profile's step response;
//  - a profile of kMaxProfileGaussians terms, one level per term, keeps the plateau.
#include <cmath>
#include <fstream>
#include <numbers>

#include "dermis/shaders/limits.h"
#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using BlurChain = GpuTest;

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

// Albedo image: white where x < 0.5 (texel columns), black beyond; one row suffices
// in principle but we keep it square so mipmapping is ordinary.
std::filesystem::path writeEdgeAlbedo(const std::filesystem::path& dir, int size) {
    Image8 img{size, size, 3, {}};
    img.pixels.resize(size_t(size) * size * 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < 3; ++c)
                img.pixels[(size_t(y) * size + x) * 3 + c] = x < size / 2 ? 255 : 0;
    auto p = dir / "edge.png";
    io::writePng(p, img);
    return p;
}

// D(texel) = Σ_i w_i ⊙ level_(l(i)) read back from the renderer's UV targets (row y).
std::vector<glm::vec3> combinedRow(const Renderer& r, const physics::GaussianSum& profile,
                                   int row) {
    const UvTargets* uv = r.uvTargets(0);
    const int n = uv->sizeTexels;
    std::vector<std::vector<float>> levels;
    for (const auto& t : uv->levels.irradiance) levels.push_back(t.readFloat(4));
    const auto normalized = profile.normalizedToWhite();
    std::vector<glm::vec3> out(n, glm::vec3(0.0f));
    for (size_t i = 0; i < normalized.terms.size(); ++i) {
        const auto& level = levels[uv->plan.plan.termLevel[i]];
        for (int x = 0; x < n; ++x) {
            const size_t k = (size_t(row) * n + x) * 4;
            out[x] += glm::vec3(normalized.terms[i].weightsRgb) *
                      glm::vec3(level[k], level[k + 1], level[k + 2]);
        }
    }
    return out;
}

}  // namespace

struct EdgeCase {
    const char* name;
    physics::GaussianSum profile;
    int lod = 0;  // render.lod on; the output size makes the renderer choose 512 >> lod texels
};

class EdgeResponse : public GpuTest, public ::testing::WithParamInterface<EdgeCase> {};

// A lit half-plane (albedo edge with mix = 1, so all colour is pre-scatter) diffuses
// into Σ_i w_i Φ(x/σ_i) per channel: the edge-spread function of the profile. The
// plane is 100 mm wide over 512 texels (0.195 mm/texel), so the widest book term
// (σ = 2.72 mm = 14 texels) fits ±4σ on each side of the centre edge.
// At every LOD (render.lod, culling on): the plane spans the view, so an output of N pixels
// asks for N texels across and the renderer picks the LOD of 512 >> lod texels, with its
// own level plan.
TEST_P(EdgeResponse, MatchesSumOfGaussians) {
    const EdgeCase& c = GetParam();
    const int fullSize = 512;
    const auto dir = test::scratchDir(std::string("EdgeResponse_") + c.name);
    auto doc = test::flatPlaneScene(fullSize >> c.lod, fullSize);
    doc["render"]["lod"] = true;
    doc["render"]["culling"] = true;
    doc["materials"]["skin"]["albedo"] = writeEdgeAlbedo(dir, fullSize).string();
    doc["materials"]["skin"]["mix"] = 1.0;
    nlohmann::json gaussians = nlohmann::json::array();
    for (const auto& t : c.profile.terms)
        gaussians.push_back({{"variance_mm2", t.varianceMm2},
                             {"weights", {t.weightsRgb.x, t.weightsRgb.y, t.weightsRgb.z}}});
    doc["materials"]["skin"]["profile"] = {{"gaussians", gaussians}};
    Renderer r(parseScene(doc, {}), library());
    r.render();
    const int size = r.uvTargets(0)->sizeTexels;
    ASSERT_EQ(size, fullSize >> c.lod) << "the LOD the output size asks for";
    const auto row = combinedRow(r, c.profile, size / 2);
    const double mmPerTexel = 100.0 / size;
    const auto normalized = c.profile.normalizedToWhite();
    const double sigmaMax = std::sqrt(c.profile.terms.back().varianceMm2);
    double maxErr = 0.0;
    for (int x = 0; x < size; ++x) {
        // Texel x covers [x, x+1) texels; the edge lies at texel boundary size/2.
        const double xMm = (x + 0.5 - size / 2) * mmPerTexel;
        if (std::abs(xMm) > 4.0 * sigmaMax) continue;
        for (int ch = 0; ch < 3; ++ch) {
            double expected = 0.0;
            for (const auto& t : normalized.terms) {
                const double sigma = std::sqrt(t.varianceMm2);
                // The albedo edge itself is box-filtered over a texel: treat terms below a
                // texel as the unblurred step sampled at the texel centre.
                expected += t.weightsRgb[ch] *
                            (sigma < 0.5 * mmPerTexel ? (xMm < 0 ? 1.0 : 0.0) : phi(-xMm / sigma));
            }
            maxErr = std::max(maxErr, std::abs(double(row[x][ch]) - expected));
        }
    }
    RecordProperty("max_abs_error_fraction_of_plateau", std::to_string(maxErr));
    std::printf("[ measure  ] %s: max |D − Σ w Φ| over ±4σ_max = %.4f of the plateau\n", c.name,
                maxErr);
    // Bound: 2 % of the plateau (the 7-tap kernel is a binned Gaussian, fp16 storage).
    EXPECT_LE(maxErr, 0.02);
}

INSTANTIATE_TEST_SUITE_P(
    Profiles, EdgeResponse,
    ::testing::Values(EdgeCase{"gpu_gems_3", physics::gpuGems3SkinProfile()},
                      EdgeCase{"single_gaussian", physics::GaussianSum{{{1.0, {1.0, 1.0, 1.0}}}}},
                      EdgeCase{"gpu_gems_3_lod1", physics::gpuGems3SkinProfile(), 1},
                      EdgeCase{"gpu_gems_3_lod2", physics::gpuGems3SkinProfile(), 2},
                      // A single Gaussian as resolved at LOD 1 as σ = 1 mm is at LOD 0 (5
                      // texels). σ = 1 mm itself is 2.6 texels at LOD 1, where the 7 taps miss
                      // it by 2.4 % of the plateau, as any 256² target would.
                      EdgeCase{"single_gaussian_lod1",
                               physics::GaussianSum{{{4.0, {1.0, 1.0, 1.0}}}}, 1}),
    [](const auto& param) { return std::string(param.param.name); });

// ---- the GPU blur against the CPU reference (docs/architecture.md §Tests)
// --------------------------------

// One separable step of BlurChainPass on an irregular image and an irregular chart mask,
// against physics::blurSeparable (the sampling model written out on the CPU): equal to
// fp16 storage and the GPU's bilinear weight precision, with and without the mask.
TEST_F(BlurChain, BlurStepMatchesCpuReference) {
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

// ---- 3. the largest counts the scene keys accept ----------------------------------

// kMaxProfileGaussians terms, widths spread so every term gets its own level: under
// uniform light the plateau is E·albedo, whatever the count.
TEST_F(BlurChain, ProfileOfMaximumTermCountRenders) {
    physics::GaussianSum profile;
    for (int i = 0; i < kMaxProfileGaussians; ++i)
        profile.terms.push_back({0.2 * std::pow(1.5, i), {1.0 / (i + 1), 1.0, 0.5 + 0.03 * i}});
    auto doc = test::flatPlaneScene(32, 128);
    doc["materials"]["skin"]["profile"] = profileJson(profile);
    doc["materials"]["skin"]["mix"] = 0.5;
    Renderer r(parseScene(doc, {}), library());
    r.render();
    ASSERT_NE(r.uvTargets(0), nullptr);
    EXPECT_EQ(r.uvTargets(0)->levels.irradiance.size(), size_t(kMaxProfileGaussians) + 1);
    const ImageF img = r.readRadiance();
    const size_t centre = (size_t(16) * img.width + 16) * 4;
    for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(img.pixels[centre + ch], 0.5, 0.005) << "channel " << ch;
}
