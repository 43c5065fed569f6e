// The profile mode's radial sampling: radii drawn from dermis's Gaussian-sum profile
// follow it (histogram against the exact annulus integrals), the planar density
// integrates to 1, and the reach radius holds its fraction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/physics/Sampling.h"
#include "dermis/reference/ProfileSampling.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::reference;

namespace {

// The fraction of channel c's reflectance between r0 and r1, exactly.
double annulusShare(const physics::GaussianSum& p, int c, double r0, double r1) {
    double s = 0.0, total = 0.0;
    for (const auto& t : p.terms) {
        s += t.weightsRgb[c] *
             (std::exp(-r0 * r0 / (2 * t.varianceMm2)) - std::exp(-r1 * r1 / (2 * t.varianceMm2)));
        total += t.weightsRgb[c];
    }
    return s / total;
}

}  // namespace

TEST(ProfileSampler, RadiiFollowTheGpuGems3Profile) {
    const physics::GaussianSum profile = physics::gpuGems3SkinProfile();
    const ProfileSampler sampler(profile, "gpu-gems-3");
    for (int c = 0; c < 3; ++c) {
        const double reach = sampler.radiusContainingMm(c, 0.99);
        constexpr int kBins = 12;
        std::vector<double> count(kBins, 0.0);
        physics::Pcg32 rng = physics::streamFor(41, uint64_t(c));
        const int n = 400'000;
        for (int i = 0; i < n; ++i) {
            const double r = sampler.sampleRadiusMm(c, rng.uniform(), rng.uniform());
            const int bin = int(r / reach * kBins);
            if (bin < kBins) count[size_t(bin)] += 1.0;
        }
        for (int b = 0; b < kBins; ++b) {
            const double expected =
                annulusShare(profile, c, reach * b / kBins, reach * (b + 1) / kBins);
            const double sigma = std::sqrt(expected * (1.0 - expected) / n);
            EXPECT_NEAR(count[size_t(b)] / n, expected, 5.0 * sigma + 1e-4)
                << "channel " << c << ", bin " << b;
        }
        EXPECT_NEAR(annulusShare(profile, c, 0.0, reach), 0.99, 1e-9);
    }
}

TEST(ProfileSampler, PlanarDensityIntegratesToOne) {
    const ProfileSampler sampler(physics::gdc2007SkinProfile(), "gdc-2007");
    for (int c = 0; c < 3; ++c) {
        // ∫ 2πr pdf(r) dr on a fine log-spaced grid out to the 1 − 1e-9 radius.
        const double outer = sampler.radiusContainingMm(c, 1.0 - 1e-9);
        double s = 0.0;
        const int n = 200'000;
        for (int i = 0; i < n; ++i) {
            const double r0 = outer * i / n, r1 = outer * (i + 1) / n, r = 0.5 * (r0 + r1);
            s += 2.0 * std::numbers::pi * r * sampler.planarPdf(c, r) * (r1 - r0);
        }
        EXPECT_NEAR(s, 1.0, 1e-5) << "channel " << c;
    }
}

TEST(ProfileSampler, RefusesAProfileWithNoWeight) {
    physics::GaussianSum none;
    none.terms.push_back({1.0, glm::dvec3(0.0)});
    const std::string message =
        test::thrownMessage([&] { ProfileSampler s(none, "materials.skin.profile"); });
    EXPECT_EQ(message.rfind("materials.skin.profile: every weight", 0), 0u) << message;
    // A channel of zero weight samples nothing and has no density.
    physics::GaussianSum red;
    red.terms.push_back({0.5, glm::dvec3(1.0, 0.0, 0.0)});
    const ProfileSampler s(red, "red");
    EXPECT_EQ(s.sampleRadiusMm(1, 0.3, 0.7), 0.0);
    EXPECT_EQ(s.planarPdf(2, 1.0), 0.0);
    EXPECT_GT(s.sampleRadiusMm(0, 0.3, 0.7), 0.0);
}
