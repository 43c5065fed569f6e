// The volume walk against diffusion theory where it holds: the radial exitance of a
// thin beam into a semi-infinite, highly scattering medium behind a dielectric boundary,
// against the dipole (physics/Dipole.h) at distances of several transport mean free paths,
// and the light through a slab against the multipole (physics/Multipole.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "dermis/physics/Dipole.h"
#include "dermis/physics/Multipole.h"
#include "dermis/physics/Sampling.h"
#include "dermis/reference/RandomWalk.h"

using namespace dermis;
using namespace dermis::reference;

TEST(Diffusion, ThinBeamExitanceMatchesTheDipoleFarFromTheBeam) {
    // σa = 0.01, σs′ = 1 mm⁻¹ (α′ ≈ 0.99), η = 1.3; with g = 0.5 the walk scatters by
    // σs = σs′/(1 − g), so the comparison also checks the similarity relation.
    constexpr double kSigmaA = 0.01, kSigmaSPrime = 1.0, kEta = 1.3, kG = 0.5;
    const physics::Dipole dipole(kSigmaA, kSigmaSPrime, kEta);
    const double sigmaS = kSigmaSPrime / (1.0 - kG);
    const ChannelMedium medium{kSigmaA + sigmaS, sigmaS / (kSigmaA + sigmaS), kG, kEta};
    const HalfSpace half;
    // Annuli 1 mm wide from 2 to 12 mm (2–12 transport mean free paths).
    constexpr double kInner = 2.0, kWidth = 1.0;
    constexpr int kRings = 10;
    std::vector<double> count(kRings, 0.0);
    const size_t walks = 400'000;
    size_t escaped = 0;
    for (size_t i = 0; i < walks; ++i) {
        physics::Pcg32 rng = physics::streamFor(31, i);
        const WalkResult r = walk(half, medium, {0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, rng);
        if (r.end != WalkEnd::Escaped) continue;
        ++escaped;
        const double radius = std::hypot(r.positionMm.x, r.positionMm.y);
        const int ring = int(std::floor((radius - kInner) / kWidth));
        if (ring >= 0 && ring < kRings) count[size_t(ring)] += 1.0;
    }
    // The total: the dipole's R_d is the classical approximation of the same quantity.
    const double total = double(escaped) / double(walks);
    std::printf("total diffuse reflectance: walk %.4f, dipole %.4f\n", total,
                dipole.totalReflectance());
    EXPECT_NEAR(total / dipole.totalReflectance(), 1.0, 0.03);
    // Diffusion theory holds from ~7 transport mean free paths out: there the dipole and
    // the walk agree (nearer the beam the dipole reads 7–13 % low; printed below).
    double farWalk = 0.0, farDipole = 0.0;
    for (int k = 0; k < kRings; ++k) {
        const double r0 = kInner + k * kWidth, r1 = r0 + kWidth;
        const double area = std::numbers::pi * (r1 * r1 - r0 * r0);
        const double walkR = count[size_t(k)] / double(walks) / area;  // mm⁻²
        // The dipole averaged over the annulus (8-point midpoint rule in r, weighted by r).
        double dipoleR = 0.0;
        for (int j = 0; j < 8; ++j) {
            const double r = r0 + (j + 0.5) * kWidth / 8.0;
            dipoleR += dipole.reflectance(r) * 2.0 * std::numbers::pi * r * kWidth / 8.0;
        }
        dipoleR /= area;
        if (r0 >= 7.0) {
            farWalk += walkR * area;
            farDipole += dipoleR * area;
        }
        std::printf("r %4.1f-%4.1f mm: walk %.4e  dipole %.4e  (%+.1f %%, %.0f walks)\n", r0, r1,
                    walkR, dipoleR, 100.0 * (walkR / dipoleR - 1.0), count[size_t(k)]);
    }
    EXPECT_NEAR(farWalk / farDipole, 1.0, 0.05)
        << "7-12 mm: walk " << farWalk << ", dipole " << farDipole;
}

TEST(Diffusion, SlabTransmissionMatchesTheMultipoleFarFromTheBeam) {
    // A slab 10 transport mean free paths thick (σa = 0.01, σs′ = 1 mm⁻¹, η = 1.3 on both
    // faces): the multipole (physics/Multipole.h) against the walk's transmitted light,
    // in total and in rings on the far face several mean free paths from the beam's axis.
    // Thinner slabs are where diffusion theory fails: at 5 mm the far rings read 5–7 %
    // under the multipole (13 % index matched), and this test would not hold.
    constexpr double kSigmaA = 0.01, kSigmaS = 1.0, kEta = 1.3, kThickness = 10.0;
    const physics::Multipole multipole(kSigmaA, kSigmaS, kThickness, kEta, kEta);
    const ChannelMedium medium{kSigmaA + kSigmaS, kSigmaS / (kSigmaA + kSigmaS), 0.0, kEta};
    const Slab slab(kThickness);
    constexpr double kInner = 2.0, kWidth = 2.0;
    constexpr int kRings = 5;
    std::vector<double> count(kRings, 0.0);
    const size_t walks = 400'000;
    size_t reflected = 0, transmitted = 0;
    for (size_t i = 0; i < walks; ++i) {
        physics::Pcg32 rng = physics::streamFor(41, i);
        const WalkResult r = walk(slab, medium, {0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, rng);
        if (r.end != WalkEnd::Escaped) continue;
        if (r.normal.z > 0.0) {
            ++reflected;
            continue;
        }
        ++transmitted;
        const double radius = std::hypot(r.positionMm.x, r.positionMm.y);
        const int ring = int(std::floor((radius - kInner) / kWidth));
        if (ring >= 0 && ring < kRings) count[size_t(ring)] += 1.0;
    }
    const double totalT = double(transmitted) / double(walks);
    const double totalR = double(reflected) / double(walks);
    std::printf(
        "slab %.0f mm: transmittance walk %.4f, multipole %.4f; reflectance walk %.4f, "
        "multipole %.4f\n",
        kThickness, totalT, multipole.totalTransmittance(), totalR, multipole.totalReflectance());
    double farWalk = 0.0, farMultipole = 0.0;
    for (int k = 0; k < kRings; ++k) {
        const double r0 = kInner + k * kWidth, r1 = r0 + kWidth;
        const double area = std::numbers::pi * (r1 * r1 - r0 * r0);
        const double walkT = count[size_t(k)] / double(walks) / area;
        double multipoleT = 0.0;
        for (int j = 0; j < 16; ++j) {
            const double r = r0 + (j + 0.5) * kWidth / 16.0;
            multipoleT += multipole.transmittance(r) * 2.0 * std::numbers::pi * r * kWidth / 16.0;
        }
        multipoleT /= area;
        if (r0 >= 6.0) {
            farWalk += walkT * area;
            farMultipole += multipoleT * area;
        }
        std::printf(
            "far face r %4.1f-%4.1f mm: walk %.4e  multipole %.4e  (%+.1f %%, %.0f walks)\n", r0,
            r1, walkT, multipoleT, 100.0 * (walkT / multipoleT - 1.0), count[size_t(k)]);
    }
    EXPECT_NEAR(totalT / multipole.totalTransmittance(), 1.0, 0.03);
    EXPECT_NEAR(totalR / multipole.totalReflectance(), 1.0, 0.03);
    EXPECT_NEAR(farWalk / farMultipole, 1.0, 0.04)
        << "6-12 mm: walk " << farWalk << ", multipole " << farMultipole;
}
