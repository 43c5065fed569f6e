#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dermis/base/Error.h"
#include "dermis/physics/Dipole.h"
#include "dermis/physics/Multipole.h"

using namespace dermis::physics;

namespace {
// Midpoint rule for ∫ 2πr f(r) dr on [0, rMax] with a step that grows with r.
template <typename F>
double radialIntegral(F f, double rMax) {
    double sum = 0.0;
    for (double r = 0.0; r < rMax;) {
        const double dr = std::min(0.001 + 0.002 * r, rMax - r);
        const double mid = r + 0.5 * dr;
        sum += 2.0 * std::numbers::pi * mid * f(mid) * dr;
        r += dr;
    }
    return sum;
}
constexpr double kRadii[] = {0.0, 0.05, 0.3, 1.0, 2.5, 6.0, 15.0};
}  // namespace

TEST(Multipole, OnePairIsTheDipoleAtAnyThickness) {
    // technique §2.3: for n = 0 the reflectance is exactly the dipole's.
    const Dipole dipole(0.032, 0.74, 1.3);
    for (double d : {2.0, 5.0, 40.0}) {
        const Multipole m(0.032, 0.74, d, 1.3, 1.3, 0);
        for (double r : kRadii)
            EXPECT_NEAR(m.reflectance(r), dipole.reflectance(r), 1e-14 * dipole.reflectance(0.0))
                << "d = " << d << ", r = " << r;
        EXPECT_NEAR(m.totalReflectance(), dipole.totalReflectance(), 1e-14);
    }
}

TEST(Multipole, SemiInfiniteSlabIsTheDipole) {
    const Dipole dipole(0.0041, 2.62, 1.5);
    const Multipole m(0.0041, 2.62, kSemiInfinite, 1.5, 1.5);
    for (double r : kRadii) EXPECT_DOUBLE_EQ(m.reflectance(r), dipole.reflectance(r));
    EXPECT_EQ(m.transmittance(1.0), 0.0);
    EXPECT_EQ(m.totalTransmittance(), 0.0);
    for (double k : {0.0, 0.3, 4.0})
        EXPECT_NEAR(m.reflectanceSpectrum(k), dipole.reflectanceSpectrum(k), 1e-15);
}

TEST(Multipole, ConvergesToTheDipoleAsTheSlabThickens) {
    // skin1 red: σtr ≈ 0.27 mm⁻¹, so the images' effect fades like e^(−2σtr d).
    const Dipole dipole(0.032, 0.74, 1.3);
    double previous = 1.0;
    for (double d : {2.0, 5.0, 10.0, 20.0, 60.0}) {
        const Multipole m(0.032, 0.74, d, 1.3, 1.3);
        const double gap = std::abs(m.totalReflectance() - dipole.totalReflectance());
        EXPECT_LT(gap, previous) << "d = " << d;
        previous = gap;
        // A thin slab loses the light that a deep one would send back: R(d) < R(∞).
        EXPECT_LT(m.totalReflectance(), dipole.totalReflectance()) << "d = " << d;
    }
    EXPECT_LT(previous, 1e-9);
    const Multipole thick(0.032, 0.74, 60.0, 1.3, 1.3);
    for (double r : kRadii)
        EXPECT_NEAR(thick.reflectance(r), dipole.reflectance(r), 1e-9 * dipole.reflectance(0.0));
}

TEST(Multipole, ClosedFormSpectraMatchTheImageSums) {
    // The O(1) spectra (geometric series over the pairs) against summing every image's
    // 2π sgn(z) e^(−|z|s) term, including mismatched faces.
    for (int pairs : {1, 3, kAutoDipolePairs}) {
        const Multipole m(0.05, 1.2, 0.9, 1.4, 1.1, pairs);
        const auto& zr = m.realSourceDepthsMm();
        const auto& zv = m.virtualSourceDepthsMm();
        ASSERT_EQ(zr.size(), size_t(2 * m.dipolePairs() + 1));
        for (double k : {0.0, 0.2, 1.0, 7.0, 40.0}) {
            double r = 0.0, t = 0.0;
            for (size_t i = 0; i < zr.size(); ++i) {
                r += sourceFluxSpectrum(zr[i], m.sigmaTrPerMm(), k) -
                     sourceFluxSpectrum(zv[i], m.sigmaTrPerMm(), k);
                t += sourceFluxSpectrum(0.9 - zr[i], m.sigmaTrPerMm(), k) -
                     sourceFluxSpectrum(0.9 - zv[i], m.sigmaTrPerMm(), k);
            }
            r *= m.albedo() / (4.0 * std::numbers::pi);
            t *= m.albedo() / (4.0 * std::numbers::pi);
            EXPECT_NEAR(m.reflectanceSpectrum(k), r, 1e-13) << "pairs " << pairs << ", k " << k;
            EXPECT_NEAR(m.transmittanceSpectrum(k), t, 1e-13) << "pairs " << pairs << ", k " << k;
        }
    }
}

TEST(Multipole, TotalsAreTheIntegralsOfTheProfiles) {
    const Multipole m(0.2, 2.0, 1.0, 1.4, 1.4);
    EXPECT_NEAR(radialIntegral([&](double r) { return m.reflectance(r); }, 100.0),
                m.totalReflectance(), 2e-5);
    EXPECT_NEAR(radialIntegral([&](double r) { return m.transmittance(r); }, 100.0),
                m.totalTransmittance(), 2e-5);
}

TEST(Multipole, ConservesEnergyAndThinsOut) {
    // Reflected plus transmitted light never exceeds the albedo; a thicker slab
    // transmits less and reflects more.
    double lastT = 1.0, lastR = 0.0;
    for (double d : {1.0, 2.0, 4.0, 8.0, 16.0}) {
        const Multipole m(0.01, 1.5, d, 1.3, 1.3);
        const double r = m.totalReflectance(), t = m.totalTransmittance();
        EXPECT_GT(r, 0.0);
        EXPECT_GT(t, 0.0);
        EXPECT_LE(r + t, m.albedo()) << "d = " << d;
        EXPECT_LT(t, lastT);
        EXPECT_GT(r, lastR);
        lastT = t;
        lastR = r;
    }
}

TEST(Multipole, AutomaticPairCountGrowsForThinClearSlabs) {
    const Multipole absorbing(1.0, 1.0, 2.0, 1.3, 1.3);
    const Multipole clear(0.001, 1.0, 1.5, 1.3, 1.3);
    EXPECT_LE(absorbing.dipolePairs(), 5);
    EXPECT_GT(clear.dipolePairs(), 20);
    EXPECT_LE(clear.dipolePairs(), kMaxDipolePairs);
}

TEST(Multipole, RejectsBadParameters) {
    EXPECT_THROW(Multipole(0.1, 1.0, 0.5, 1.3, 1.3), dermis::Error);  // d < 1/σt′ ≈ 0.91
    EXPECT_THROW(Multipole(0.1, 1.0, -1.0, 1.3, 1.3), dermis::Error);
    EXPECT_THROW(Multipole(0.1, 1.0, std::nan(""), 1.3, 1.3), dermis::Error);
    EXPECT_THROW(Multipole(-0.1, 1.0, 2.0, 1.3, 1.3), dermis::Error);
    EXPECT_THROW(Multipole(0.1, 1.0, 2.0, 1.3, 0.0), dermis::Error);
    EXPECT_THROW(Multipole(0.1, 1.0, 2.0, 1.3, 1.3, -2), dermis::Error);
    EXPECT_THROW(Multipole(0.1, 1.0, 2.0, 1.3, 1.3, kMaxDipolePairs + 1), dermis::Error);
    try {
        Multipole(0.1, 1.0, 0.5, 1.3, 1.3, kAutoDipolePairs, "slab");
        FAIL();
    } catch (const dermis::Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("slab: thickness_mm"), std::string::npos) << m;
    }
    ScatteringMedium medium{{0.1, 0.1, 0.1}, {1.0, 1.0, 1.0}, 1.0};
    EXPECT_THROW(MultipoleRgb(medium, 2.0, 1.3), dermis::Error);  // η = 1
}
