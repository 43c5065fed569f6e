#include "dermis/physics/Layered.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ParamChecks.h"

namespace dermis::physics {

namespace {

// 8-point Gauss–Legendre on [−1, 1]: exact for polynomials up to degree 15.
constexpr double kGaussNodes[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
constexpr double kGaussWeights[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                     0.1012285362903763};

struct Quadrature {
    std::vector<double> nodes, weights;
};

// Panels on [0, upper]: `finest` wide at 0, then half as wide as their distance from 0
// (a graded mesh resolves the spectra's structure near 0, which has the scale of σtr),
// never wider than `widest` (a fraction of the Bessel kernel's period at the far end).
Quadrature gradedGaussLegendre(double upper, double finest, double widest) {
    DERMIS_ASSERT(upper > 0.0 && finest > 0.0 && widest > 0.0);
    finest = std::min(finest, widest);
    Quadrature q;
    double a = 0.0;
    while (a < upper) {
        const double width = std::clamp(0.5 * a, finest, widest);
        const double b = std::min(a + width, upper);
        const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
        for (int i = 0; i < 4; ++i) {
            for (double sign : {-1.0, 1.0}) {
                q.nodes.push_back(mid + sign * half * kGaussNodes[i]);
                q.weights.push_back(half * kGaussWeights[i]);
            }
        }
        a = b;
        DERMIS_ASSERT(q.nodes.size() < 50'000'000);  // callers bound upper/widest
    }
    return q;
}

}  // namespace

namespace {
// Coefficients for besselJ0, built once. Power series: J0 = Σ_m (−1)^m z^m/(m!)²,
// z = x²/4. Hankel's expansion: a_k = Π_(j≤k) (2j−1)² / (k! 8^k), P = Σ_m (−1)^m a_2m y^m,
// Q = −(1/x) Σ_m (−1)^m a_(2m+1) y^m, y = 1/x².
struct BesselTables {
    static constexpr int kSeries = 32, kAsymptotic = 12;
    double series[kSeries];
    double p[kAsymptotic], q[kAsymptotic];
    BesselTables() {
        double c = 1.0;
        for (int m = 0; m < kSeries; ++m) {
            if (m > 0) c *= -1.0 / (double(m) * double(m));
            series[m] = c;
        }
        double a = 1.0;  // a_k
        for (int k = 0; k < 2 * kAsymptotic; ++k) {
            if (k > 0) a *= double(2 * k - 1) * double(2 * k - 1) / (8.0 * k);
            const double sign = (k / 2) % 2 ? -1.0 : 1.0;
            if (k % 2 == 0)
                p[k / 2] = sign * a;
            else
                q[k / 2] = -sign * a;
        }
    }
};
const BesselTables kBessel;

inline double horner(const double* c, int n, double y) {
    double s = c[n - 1];
    for (int i = n - 2; i >= 0; --i) s = s * y + c[i];
    return s;
}
}  // namespace

double besselJ0(double x) {
    x = std::abs(x);
    if (x < 12.0) {
        // 32 terms reach (x²/4)^31/(31!)² < 1e-19 at x = 12; the largest term there is
        // ~4e3, so about 1e-12 is lost to cancellation.
        return horner(kBessel.series, BesselTables::kSeries, 0.25 * x * x);
    }
    // Hankel's asymptotic expansion, J0 = √(2/πx) (P cos χ − Q sin χ), χ = x − π/4,
    // truncated before its smallest term (~e^(−2x)): 24 terms at x ≥ 12, 14 at x ≥ 25,
    // 8 at x ≥ 100 leave < 1e-12.
    const int terms = x >= 100.0 ? 4 : (x >= 25.0 ? 7 : BesselTables::kAsymptotic);
    const double y = 1.0 / (x * x);
    const double p = horner(kBessel.p, terms, y);
    const double q = horner(kBessel.q, terms, y) / x;
    const double chi = x - 0.25 * std::numbers::pi;
    return std::sqrt(2.0 / (std::numbers::pi * x)) * (p * std::cos(chi) - q * std::sin(chi));
}

double hankelTransform(const std::function<double(double)>& profile, double freqPerMm,
                       double maxRadiusMm, double finestMm) {
    DERMIS_ASSERT(freqPerMm >= 0.0 && maxRadiusMm > 0.0 && finestMm > 0.0);
    const double widest = freqPerMm > 0.0
                              ? std::min(std::numbers::pi / freqPerMm, maxRadiusMm / 16.0)
                              : maxRadiusMm / 16.0;
    const Quadrature q = gradedGaussLegendre(maxRadiusMm, finestMm, widest);
    double sum = 0.0;
    for (size_t i = 0; i < q.nodes.size(); ++i) {
        const double r = q.nodes[i];
        sum += q.weights[i] * 2.0 * std::numbers::pi * r * profile(r) * besselJ0(freqPerMm * r);
    }
    return sum;
}

namespace {
// The inverse transform for a scalar or a dvec3 spectrum. The radii are grouped in
// octaves (≤ 2 mm, ≤ 4 mm, …) and each octave gets its own quadrature, whose panels are
// half a Bessel period wide at the octave's far end: the node count grows with the
// radius, so the far tail, which needs the finest panels, does not make the near field
// pay for them. Panels span 3/4 of a Bessel period at the octave's far end: 8-point
// Gauss–Legendre integrates a whole period of a cosine to ~1e-10.
template <typename Value, typename Spectrum>
std::vector<Value> inverseHankel(const Spectrum& spectrum, const std::vector<double>& radiiMm,
                                 double maxFreqPerMm, double finestPerMm) {
    DERMIS_ASSERT(maxFreqPerMm > 0.0 && finestPerMm > 0.0);
    std::vector<size_t> order(radiiMm.size());
    for (size_t i = 0; i < order.size(); ++i) {
        DERMIS_ASSERT(std::isfinite(radiiMm[i]) && radiiMm[i] >= 0.0);
        order[i] = i;
    }
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return radiiMm[a] < radiiMm[b]; });
    if (order.empty()) return {};
    // Bound the work (nodes × radii ≈ Σ_octaves 8·maxFreq/panel · radii) so that an
    // extreme request fails with a message instead of running for hours.
    double work = 0.0;
    for (size_t i = 0; i < order.size(); ++i) {
        const double edge =
            std::max(2.0, std::exp2(std::ceil(std::log2(std::max(radiiMm[i], 1e-300)))));
        work += 8.0 * maxFreqPerMm / (1.5 * std::numbers::pi / edge);
    }
    if (work > 2e9)
        throw Error(
            "layered profile: {} radii up to {:g} mm with a band of {:g} rad/mm need ~{:.1e} "
            "Bessel evaluations; ask for fewer or nearer radii (e.g. a smaller fit range or a "
            "larger step)",
            radiiMm.size(), radiiMm[order.back()], maxFreqPerMm, work);
    std::vector<Value> out(radiiMm.size(), Value{0.0});
    size_t next = 0;
    for (double bandEdgeMm = 2.0; next < order.size(); bandEdgeMm *= 2.0) {
        size_t end = next;
        while (end < order.size() && radiiMm[order[end]] <= bandEdgeMm) ++end;
        if (end == next) continue;
        const Quadrature q =
            gradedGaussLegendre(maxFreqPerMm, finestPerMm, 1.5 * std::numbers::pi / bandEdgeMm);
        std::vector<Value> coefficient(q.nodes.size());
        for (size_t i = 0; i < q.nodes.size(); ++i)
            coefficient[i] =
                spectrum(q.nodes[i]) * (q.weights[i] * q.nodes[i] / (2.0 * std::numbers::pi));
        for (; next < end; ++next) {
            const double r = radiiMm[order[next]];
            Value sum{0.0};
            for (size_t i = 0; i < q.nodes.size(); ++i)
                sum += coefficient[i] * besselJ0(q.nodes[i] * r);
            out[order[next]] = sum;
        }
    }
    return out;
}
}  // namespace

std::vector<double> inverseHankelTransform(const std::function<double(double)>& spectrum,
                                           const std::vector<double>& radiiMm, double maxFreqPerMm,
                                           double finestPerMm) {
    return inverseHankel<double>(spectrum, radiiMm, maxFreqPerMm, finestPerMm);
}

LayeredProfile::LayeredProfile(std::vector<Layer> layers, const LayeredOptions& options,
                               const std::string& what)
    : mLayers(std::move(layers)) {
    const size_t n = mLayers.size();
    if (n < 1 || n > size_t(kMaxLayers))
        throw Error("{}: a layered material needs 1 to {} layers, got {}", what, kMaxLayers, n);
    if (!std::isfinite(options.maxFrequencyPerMm) || options.maxFrequencyPerMm < 10.0 ||
        options.maxFrequencyPerMm > 1e5)
        throw Error("{}: maximum frequency must be in [10, 1e5] rad/mm, got {}", what,
                    options.maxFrequencyPerMm);
    for (size_t i = 0; i < n; ++i) {
        const std::string name = fmt::format("{}[{}]", what, i);
        const Layer& layer = mLayers[i];
        layer.medium.validate(name);
        const double d = layer.thicknessMm;
        if (d == kSemiInfinite) {
            if (i + 1 != n)
                throw Error("{}: thickness_mm: only the last layer may be semi-infinite", name);
        } else {
            detail::requirePositive(name, "thickness_mm", d);
        }
        const double etaAbove = i == 0 ? 1.0 : mLayers[i - 1].medium.eta;
        const double etaBelow = i + 1 == n ? 1.0 : mLayers[i + 1].medium.eta;
        const double eta = layer.medium.eta;
        std::vector<Multipole> down, up;
        for (int c = 0; c < 3; ++c) {
            const std::string channel =
                fmt::format("{} ({} channel)", name, detail::channelName(c));
            const double sa = layer.medium.sigmaAPerMm[c], ss = layer.medium.sigmaSPrimePerMm[c];
            down.emplace_back(sa, ss, d, eta / etaAbove, eta / etaBelow, options.dipolePairs,
                              channel);
            // Seen from below, the faces swap; a semi-infinite base is never seen from below.
            if (d != kSemiInfinite)
                up.emplace_back(sa, ss, d, eta / etaBelow, eta / etaAbove, options.dipolePairs,
                                channel);
        }
        mDown.push_back(std::move(down));
        mUp.push_back(std::move(up));
    }
    if (n == 1) return;

    // Band limit of the lower layers' part: scan k geometrically until k²|ΔR̂(k)| (its
    // weight in the inverse integral per log-frequency) has stayed below 1e-14 of its
    // peak for a factor of ~3 in k. Its decay rate is at least 2(d₁ − ℓ₁): the light
    // crosses the top layer twice.
    double sigmaTrMin = 1e30;
    for (const auto& layer : mDown)
        for (const auto& m : layer) sigmaTrMin = std::min(sigmaTrMin, m.sigmaTrPerMm());
    double peak = 0.0;
    int quiet = 0;
    mBandLimitPerMm = 0.0;
    for (double k = 0.01 * std::min(sigmaTrMin, 1.0);; k *= 1.1) {
        if (k >= options.maxFrequencyPerMm) {
            mBandLimitPerMm = options.maxFrequencyPerMm;
            mRollOffVarianceMm2 = 72.0 / (mBandLimitPerMm * mBandLimitPerMm);  // e^(−36) there
            break;
        }
        const glm::dvec3 delta = lowerLayersSpectrum(k);
        const double weight =
            k * k * std::max({std::abs(delta.x), std::abs(delta.y), std::abs(delta.z)});
        peak = std::max(peak, weight);
        quiet = weight <= 1e-14 * peak ? quiet + 1 : 0;
        if (quiet >= 12) {
            mBandLimitPerMm = k;
            break;
        }
    }
}

void LayeredProfile::combine(double freqPerMm, glm::dvec3& reflectance, glm::dvec3& transmittance,
                             bool excludeTopReflectance) const {
    const size_t n = mDown.size();
    for (int c = 0; c < 3; ++c) {
        double r = mDown[n - 1][c].reflectanceSpectrum(freqPerMm);
        double t = mDown[n - 1][c].transmittanceSpectrum(freqPerMm);
        for (size_t i = n - 1; i-- > 0;) {
            const Multipole& down = mDown[i][c];
            const Multipole& up = mUp[i][c];
            // Kubelka–Munk (technique §2.3): the geometric series of inter-reflections between
            // layer i (seen from below) and the stack under it, summed per frequency.
            const double tDown = down.transmittanceSpectrum(freqPerMm);
            const double denom = 1.0 - up.reflectanceSpectrum(freqPerMm) * r;
            const double bounce = tDown * up.transmittanceSpectrum(freqPerMm) * r / denom;
            t = tDown * t / denom;
            r = (i == 0 && excludeTopReflectance) ? bounce
                                                  : down.reflectanceSpectrum(freqPerMm) + bounce;
        }
        if (n == 1 && excludeTopReflectance) r = 0.0;
        reflectance[c] = r;
        transmittance[c] = t;
    }
}

glm::dvec3 LayeredProfile::reflectanceSpectrum(double freqPerMm) const {
    glm::dvec3 r, t;
    combine(freqPerMm, r, t, false);
    return r;
}

glm::dvec3 LayeredProfile::transmittanceSpectrum(double freqPerMm) const {
    glm::dvec3 r, t;
    combine(freqPerMm, r, t, false);
    return t;
}

glm::dvec3 LayeredProfile::lowerLayersSpectrum(double freqPerMm) const {
    glm::dvec3 r, t;
    combine(freqPerMm, r, t, true);
    return r;
}

glm::dvec3 LayeredProfile::topLayerReflectance(double radiusMm) const {
    return {mDown[0][0].reflectance(radiusMm), mDown[0][1].reflectance(radiusMm),
            mDown[0][2].reflectance(radiusMm)};
}

std::vector<glm::dvec3> LayeredProfile::reflectance(const std::vector<double>& radiiMm) const {
    std::vector<glm::dvec3> out;
    out.reserve(radiiMm.size());
    for (double r : radiiMm) out.push_back(topLayerReflectance(r));
    if (mDown.size() == 1) return out;

    double sigmaTrMin = 1e30;
    for (const auto& layer : mDown)
        for (const auto& m : layer) sigmaTrMin = std::min(sigmaTrMin, m.sigmaTrPerMm());
    const double rollOff = mRollOffVarianceMm2;
    const auto lower = inverseHankel<glm::dvec3>(
        [&](double k) { return lowerLayersSpectrum(k) * std::exp(-0.5 * rollOff * k * k); },
        radiiMm, mBandLimitPerMm, 0.02 * std::min(sigmaTrMin, 1.0));
    for (size_t i = 0; i < out.size(); ++i) out[i] += lower[i];
    return out;
}

glm::dvec3 LayeredProfile::reflectance(double radiusMm) const {
    return reflectance(std::vector<double>{radiusMm})[0];
}

}  // namespace dermis::physics
