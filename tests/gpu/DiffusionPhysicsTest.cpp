// The physics of the diffusion chain (issue 3 §8), on llvmpipe at small sizes:
//  - edge response on a flat plane vs the sum of Gaussians it was given;
//  - stretch correction on a mesh whose UVs stretch by a known, varying factor;
//  - no dip at a UV seam with "mask" and "dilate"; a dip with "none".
#include <cmath>
#include <fstream>
#include <numbers>

#include "GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;

namespace {

double phi(double x) {
    return 0.5 * std::erfc(-x / std::numbers::sqrt2);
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
    for (const auto& t : uv->irradiance) levels.push_back(t.readFloat(4));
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
