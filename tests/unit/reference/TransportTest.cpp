// The volume mode's transport (docs/reference.md, "Validation"): the random walk in a
// semi-infinite, index-matched, isotropic medium against Chandrasekhar's exact solution
// (the reflectance within 1 %, the angular law of diffuse reflection), a white furnace
// that a lossless sphere behind a dielectric boundary must pass invisibly, the error's
// N^(−½) fall, and the same numbers whatever the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>
#include <thread>
#include <vector>

#include "dermis/physics/Brdf.h"
#include "dermis/physics/Sampling.h"
#include "dermis/reference/Chandrasekhar.h"
#include "dermis/reference/RandomWalk.h"

using namespace dermis;
using namespace dermis::reference;

namespace {

constexpr double kPi = std::numbers::pi;

// A collimated beam at cosine mu0 entering the half-space at the origin: the fraction
// reflected, over `walks` walks of streams [first, first + walks) under `seed`.
double halfSpaceEstimate(double albedo, double mu0, size_t walks, uint64_t seed, size_t first = 0) {
    const HalfSpace half;
    const ChannelMedium medium{1.0, albedo, 0.0, 1.0};
    const glm::dvec3 in{std::sqrt(1.0 - mu0 * mu0), 0.0, -mu0};
    size_t escaped = 0;
    for (size_t i = first; i < first + walks; ++i) {
        physics::Pcg32 rng = physics::streamFor(seed, i);
        escaped += walk(half, medium, {0.0, 0.0, 0.0}, in, rng).end == WalkEnd::Escaped;
    }
    return double(escaped) / double(walks);
}

}  // namespace

TEST(HFunction, MatchesChandrasekharsTableAndMoment) {
    // Conservative scattering: H(1) = 2.90781 (Chandrasekhar 1950, table XI).
    const HFunction conservative(1.0);
    EXPECT_NEAR(conservative(1.0), 2.90781, 2e-4);
    EXPECT_NEAR(conservative(0.0), 1.0, 1e-9);
    for (double albedo : {0.3, 0.6, 0.9, 0.99, 1.0}) {
        const HFunction h(albedo);
        SCOPED_TRACE(albedo);
        EXPECT_NEAR(h.zerothMoment(), 2.0 * (1.0 - std::sqrt(1.0 - albedo)) / albedo, 1e-6);
        // H solves its own equation at a point off the nodes.
        const double mu = 0.37;
        std::vector<double> x, w;
        gaussLegendre01(200, x, w);
        double s = 0.0;
        for (size_t j = 0; j < x.size(); ++j) s += w[j] * h(x[j]) / (mu + x[j]);
        EXPECT_NEAR(h(mu), 1.0 + 0.5 * albedo * mu * h(mu) * s, 1e-6);
    }
}

TEST(HFunction, LawOfDiffuseReflectionIntegratesToTheReflectance) {
    std::vector<double> x, w;
    gaussLegendre01(64, x, w);
    for (double albedo : {0.5, 0.9, 0.999}) {
        const HFunction h(albedo);
        for (double mu0 : {0.2, 0.6, 1.0}) {
            double r = 0.0;
            for (size_t j = 0; j < x.size(); ++j)
                r += w[j] * 2.0 * kPi * halfSpaceBrdf(h, x[j], mu0) * x[j];
            EXPECT_NEAR(r, halfSpaceReflectance(h, mu0), 1e-6) << albedo << " " << mu0;
        }
    }
}

TEST(RandomWalk, HalfSpaceReflectanceWithinOnePercentOfChandrasekhar) {
    struct Case {
        double albedo, mu0;
        size_t walks;
    };
    // Walk counts keep four standard errors under 1 % of R.
    for (const Case& c :
         {Case{0.5, 1.0, 1'000'000}, Case{0.5, 0.5, 600'000}, Case{0.9, 1.0, 300'000},
          Case{0.9, 0.5, 300'000}, Case{0.99, 1.0, 200'000}, Case{0.99, 0.3, 200'000}}) {
        const HFunction h(c.albedo);
        const double exact = halfSpaceReflectance(h, c.mu0);
        const double estimate = halfSpaceEstimate(c.albedo, c.mu0, c.walks, 7);
        const double standardError = std::sqrt(estimate * (1.0 - estimate) / double(c.walks));
        std::printf(
            "albedo %.2f  mu0 %.1f  walks %7zu  exact %.5f  walk %.5f +- %.5f  (%+.2f %%)\n",
            c.albedo, c.mu0, c.walks, exact, estimate, standardError,
            100.0 * (estimate / exact - 1.0));
        EXPECT_NEAR(estimate / exact, 1.0, 0.01) << "albedo " << c.albedo << ", mu0 " << c.mu0
                                                 << ": walk " << estimate << ", exact " << exact;
    }
}

TEST(RandomWalk, ExitDirectionsFollowTheLawOfDiffuseReflection) {
    const double albedo = 0.9;
    const HalfSpace half;
    const ChannelMedium medium{2.5, albedo, 0.0, 1.0};  // σt drops out of the angles
    const HFunction h(albedo);
    for (double mu0 : {1.0, 0.5}) {
        constexpr int kBins = 8;
        const size_t walks = 800'000;
        std::vector<double> counts(kBins, 0.0);
        const glm::dvec3 in{std::sqrt(1.0 - mu0 * mu0), 0.0, -mu0};
        for (size_t i = 0; i < walks; ++i) {
            physics::Pcg32 rng = physics::streamFor(11, i);
            const WalkResult r = walk(half, medium, {0.0, 0.0, 0.0}, in, rng);
            if (r.end != WalkEnd::Escaped) continue;
            ASSERT_NEAR(r.positionMm.z, 0.0, 1e-12);
            counts[size_t(std::min(kBins - 1, int(r.direction.z * kBins)))] += 1.0;
        }
        std::vector<double> x, w;
        gaussLegendre01(16, x, w);
        for (int b = 0; b < kBins; ++b) {
            double expected = 0.0;  // ∫ over the bin of 2π f(μ, μ0) μ dμ
            for (size_t j = 0; j < x.size(); ++j) {
                const double mu = (b + x[j]) / kBins;
                expected += w[j] / kBins * 2.0 * kPi * halfSpaceBrdf(h, mu, mu0) * mu;
            }
            EXPECT_NEAR(counts[size_t(b)] / double(walks) / expected, 1.0, 0.03)
                << "mu0 " << mu0 << ", exit cosines [" << double(b) / kBins << ", "
                << double(b + 1) / kBins << ")";
        }
    }
}

TEST(RandomWalk, LosslessSphereIsInvisibleInAWhiteFurnace) {
    // Uniform radiance on a closed medium of albedo 1: whatever enters leaves, and what
    // leaves (reflected or transmitted) is again uniform radiance, i.e. cosine-distributed
    // about the normal at points spread uniformly over the surface. A wrong refraction,
    // Fresnel term or phase sampling skews the moments.
    const Sphere sphere(1.0);
    for (double ior : {1.0, 1.4}) {
        for (double g : {0.0, 0.8}) {
            SCOPED_TRACE(testing::Message() << "ior " << ior << ", g " << g);
            const ChannelMedium medium{4.0, 1.0, g, ior};
            const size_t walks = 100'000;
            double meanCos = 0.0, meanCos2 = 0.0, meanZ = 0.0, meanZ2 = 0.0;
            size_t left = 0;
            for (size_t i = 0; i < walks; ++i) {
                physics::Pcg32 rng = physics::streamFor(3, i);
                const glm::dvec3 n = physics::uniformSphere(rng.uniform(), rng.uniform());
                glm::dvec3 t, b;
                physics::basisAround(n, t, b);
                const glm::dvec3 local = physics::cosineHemisphere(rng.uniform(), rng.uniform());
                const glm::dvec3 in = -(local.x * t + local.y * b + local.z * n);
                const Entry e = enterMedium(in, n, ior, rng.uniform());
                glm::dvec3 outPoint = n, outDir = e.direction;
                if (e.entered) {
                    const WalkResult r = walk(sphere, medium, n, e.direction, rng);
                    ASSERT_EQ(r.end, WalkEnd::Escaped);
                    outPoint = r.positionMm;
                    outDir = r.direction;
                }
                ASSERT_NEAR(glm::length(outPoint), 1.0, 1e-9);
                const double c = glm::dot(outDir, glm::normalize(outPoint));
                ASSERT_GT(c, -1e-9);
                meanCos += c;
                meanCos2 += c * c;
                meanZ += outPoint.z;
                meanZ2 += outPoint.z * outPoint.z;
                ++left;
            }
            EXPECT_EQ(left, walks);
            EXPECT_NEAR(meanCos / walks, 2.0 / 3.0, 0.005);
            EXPECT_NEAR(meanCos2 / walks, 0.5, 0.005);
            EXPECT_NEAR(meanZ / walks, 0.0, 0.01);
            EXPECT_NEAR(meanZ2 / walks, 1.0 / 3.0, 0.005);
        }
    }
}

TEST(RandomWalk, ErrorFallsAsTheInverseSquareRootOfTheWalkCount) {
    const double exact = halfSpaceReflectance(HFunction(0.9), 1.0);
    const auto rmsError = [&](size_t walks) {
        double s = 0.0;
        constexpr int kRuns = 24;
        for (int k = 0; k < kRuns; ++k) {
            const double e = halfSpaceEstimate(0.9, 1.0, walks, 100 + uint64_t(k)) - exact;
            s += e * e;
        }
        return std::sqrt(s / kRuns);
    };
    const double coarse = rmsError(1'000), fine = rmsError(16'000);
    // 16× the walks: 4× less error for an unbiased estimator (24 runs: ±30 %).
    EXPECT_GT(coarse / fine, 2.8) << coarse << " " << fine;
    EXPECT_LT(coarse / fine, 5.7) << coarse << " " << fine;
}

TEST(RandomWalk, EachWalkDependsOnItsStreamOnly) {
    // The walks of one seed computed in any split over any number of threads are the same.
    const size_t walks = 20'000;
    const auto run = [&](unsigned threads) {
        std::vector<size_t> escaped(threads, 0);
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < threads; ++t)
            pool.emplace_back([&, t] {
                const size_t begin = walks * t / threads, end = walks * (t + 1) / threads;
                escaped[t] = size_t(std::lround(
                    halfSpaceEstimate(0.99, 0.7, end - begin, 5, begin) * double(end - begin)));
            });
        for (auto& th : pool) th.join();
        size_t sum = 0;
        for (size_t e : escaped) sum += e;
        return sum;
    };
    EXPECT_EQ(run(1), run(3));
    EXPECT_EQ(run(1), run(4));
    EXPECT_NE(size_t(std::lround(halfSpaceEstimate(0.99, 0.7, walks, 6) * walks)), run(1));
}

TEST(Dielectric, FresnelMatchesItsLimits) {
    EXPECT_NEAR(fresnelDielectric(1.0, 1.4), physics::f0FromIor(1.4), 1e-12);
    EXPECT_DOUBLE_EQ(fresnelDielectric(0.0, 1.4), 1.0);
    EXPECT_DOUBLE_EQ(fresnelDielectric(0.7, 1.0), 0.0);
    // Past the critical angle from inside (sin θc = 1/1.4): total internal reflection.
    const double cosCritical = std::sqrt(1.0 - 1.0 / (1.4 * 1.4));
    EXPECT_DOUBLE_EQ(fresnelDielectric(cosCritical - 1e-6, 1.0 / 1.4), 1.0);
    // Reciprocity: the same F from either side of one pair of angles.
    for (double cosOut : {0.2, 0.5, 0.9}) {
        const double sinIn = std::sqrt(1.0 - cosOut * cosOut) / 1.4;
        const double cosIn = std::sqrt(1.0 - sinIn * sinIn);
        EXPECT_NEAR(fresnelDielectric(cosOut, 1.4), fresnelDielectric(cosIn, 1.0 / 1.4), 1e-12);
    }
    // Refraction obeys Snell's law.
    const glm::dvec3 n{0.0, 0.0, 1.0};
    const glm::dvec3 d = glm::normalize(glm::dvec3{0.6, 0.0, -0.8});
    const glm::dvec3 t = refractDirection(d, n, 1.0 / 1.4);
    EXPECT_NEAR(std::sqrt(1.0 - t.z * t.z) * 1.4, 0.6, 1e-12);
    EXPECT_LT(t.z, 0.0);
}

TEST(Sampling, HenyeyGreensteinHasMeanCosineG) {
    const glm::dvec3 d = glm::normalize(glm::dvec3{0.3, -0.5, 0.8});
    for (double g : {-0.6, 0.0, 0.3, 0.9}) {
        physics::Pcg32 rng = physics::streamFor(1, uint64_t(1000 * (g + 1)));
        double mean = 0.0;
        constexpr int kN = 200'000;
        for (int i = 0; i < kN; ++i) {
            const glm::dvec3 s =
                physics::sampleHenyeyGreenstein(d, g, rng.uniform(), rng.uniform());
            ASSERT_NEAR(glm::length(s), 1.0, 1e-9);
            mean += glm::dot(s, d);
        }
        EXPECT_NEAR(mean / kN, g, 0.006) << "g " << g;
    }
    // The density is normalised over the sphere.
    std::vector<double> x, w;
    gaussLegendre01(200, x, w);
    for (double g : {-0.6, 0.0, 0.9}) {
        double s = 0.0;
        for (size_t j = 0; j < x.size(); ++j)
            s += 2.0 * w[j] * 2.0 * kPi * physics::henyeyGreenstein(2.0 * x[j] - 1.0, g);
        EXPECT_NEAR(s, 1.0, 1e-4) << "g " << g;
    }
}

// R∞ under the volume mode's diffuse coupling, index matched: light entering with cosine
// density 2μ reflects 2∫R(μ0)μ0 dμ0 with Chandrasekhar's R(μ0) = 1 − H(μ0)√(1 − α).
TEST(RandomWalk, SemiInfiniteReflectanceOfDiffuseLightIsChandrasekhars) {
    std::vector<double> x, w;
    gaussLegendre01(64, x, w);
    for (double albedo : {0.5, 0.9, 0.99}) {
        const HFunction h(albedo);
        double exact = 0.0;
        for (size_t j = 0; j < x.size(); ++j)
            exact += w[j] * 2.0 * halfSpaceReflectance(h, x[j]) * x[j];
        const size_t walks = 400'000;
        const double estimate =
            semiInfiniteReflectance(ChannelMedium{3.0, albedo, 0.0, 1.0}, walks, 5);
        std::printf("albedo %.2f: diffuse reflectance exact %.5f, walk %.5f (%+.2f %%)\n", albedo,
                    exact, estimate, 100.0 * (estimate / exact - 1.0));
        EXPECT_NEAR(estimate / exact, 1.0, 0.01) << albedo;
    }
    // Behind a dielectric boundary, internal reflection returns light to the medium for
    // more absorption: less comes back than index matched.
    EXPECT_LT(semiInfiniteReflectance(ChannelMedium{1.0, 0.9, 0.0, 1.4}, 100'000, 5),
              semiInfiniteReflectance(ChannelMedium{1.0, 0.9, 0.0, 1.0}, 100'000, 5));
}

// One spectral walk for three channels of different σt and albedo: each channel's mean
// weight is its own diffuse reflectance (Chandrasekhar's, index matched), as three analog
// walks would give. Flights drawn with the wrong channel's σt, a weight without the
// density ratio, or roulette without its division all miss by far more than 1 %.
TEST(RandomWalk, SpectralWalkGivesEachChannelItsOwnReflectance) {
    VolumeMedium medium;
    const glm::dvec3 albedo{0.5, 0.9, 0.99}, sigmaT{1.0, 2.5, 0.7};
    medium.sigmaSPerMm = albedo * sigmaT;
    medium.sigmaAPerMm = sigmaT - medium.sigmaSPerMm;
    medium.ior = 1.0;
    const HalfSpace half;
    const size_t walks = 400'000;
    glm::dvec3 sum(0.0), sum2(0.0);
    for (size_t i = 0; i < walks; ++i) {
        physics::Pcg32 rng = physics::streamFor(17, i);
        const glm::dvec3 local = physics::cosineHemisphere(rng.uniform(), rng.uniform());
        const SpectralWalkResult r = walkSpectral(half, medium, {0.0, 0.0, 0.0}, -local, rng);
        sum += r.weight;
        sum2 += r.weight * r.weight;
    }
    std::vector<double> x, w;
    gaussLegendre01(64, x, w);
    for (int c = 0; c < 3; ++c) {
        const HFunction h(albedo[c]);
        double exact = 0.0;
        for (size_t j = 0; j < x.size(); ++j)
            exact += w[j] * 2.0 * halfSpaceReflectance(h, x[j]) * x[j];
        const double mean = sum[c] / double(walks);
        const double standardError = std::sqrt((sum2[c] / double(walks) - mean * mean) / walks);
        std::printf(
            "channel %d (albedo %.2f, sigma_t %.1f): exact %.5f, spectral walk %.5f +- "
            "%.5f (%+.2f %%)\n",
            c, albedo[c], sigmaT[c], exact, mean, standardError, 100.0 * (mean / exact - 1.0));
        EXPECT_NEAR(mean / exact, 1.0, 0.01) << c;
    }
}
