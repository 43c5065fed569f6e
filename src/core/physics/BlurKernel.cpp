#include "dermis/physics/BlurKernel.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "dermis/base/Error.h"

namespace dermis::physics {

namespace {

// Standard normal CDF.
double phi(double x) {
    return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

// The weights depend on nothing: compute them once.
const std::array<double, kTapCount>& cachedWeights() {
    static const std::array<double, kTapCount> weights = [] {
        std::array<double, kTapCount> w{};
        double sum = 0.0;
        for (int i = 0; i <= 3; ++i) {
            // A unit Gaussian integrated over the unit bin around tap i (technique §3.1);
            // mirrored so the kernel is exactly symmetric (no drift of the centroid).
            w[3 + i] = w[3 - i] = phi(i + 0.5) - phi(i - 0.5);
        }
        for (double x : w) sum += x;
        // Φ(3.5) − Φ(−3.5) = 0.99953: renormalise so a flat field stays flat.
        for (double& x : w) x /= sum;
        return w;
    }();
    return weights;
}

// One output sample of a 1D pass over `count` samples (the sampling model of
// BlurKernel.h): `at(i)` reads sample i, `maskAt(i)` its coverage (used when `masked`),
// `spacingTexels` is the tap spacing at this output. T is double or glm::vec4; the sums
// run in T's own precision, as on the GPU for vec4.
template <typename T, typename Read, typename Mask>
T blurSample(int i, int count, const Read& at, const Mask& maskAt, bool masked,
             double spacingTexels) {
    using Scalar = std::conditional_t<std::is_same_v<T, double>, double, float>;
    const auto& w = cachedWeights();
    T sum{0};
    double weightSum = 0.0;
    for (int j = -3; j <= 3; ++j) {
        // Tap at texel-centre position x = i + j·s, linearly interpolated between the
        // texels around it, indices clamped to the edge (GL_LINEAR + CLAMP_TO_EDGE).
        const double x = i + j * spacingTexels;
        const double base = std::floor(x);
        const double frac = x - base;
        const int i0 = std::clamp(static_cast<int>(base), 0, count - 1);
        const int i1 = std::clamp(static_cast<int>(base) + 1, 0, count - 1);
        // Normalised convolution (technique §3.5 option 3): src·mask and mask are sampled with
        // the same weights, and the result divided by the mask's share.
        const double a = w[j + 3] * (1.0 - frac) * (masked ? maskAt(i0) : 1.0);
        const double b = w[j + 3] * frac * (masked ? maskAt(i1) : 1.0);
        sum += at(i0) * static_cast<Scalar>(a) + at(i1) * static_cast<Scalar>(b);
        weightSum += a + b;
    }
    if (!masked) return sum;  // the weights sum to 1
    return weightSum > 0.0 ? sum / static_cast<Scalar>(weightSum) : at(i);
}

template <typename SpacingAt>
std::vector<glm::vec4> blurPassImpl(const std::vector<glm::vec4>& src, int w, int h, BlurAxis axis,
                                    const SpacingAt& spacingAt, const std::vector<float>* mask) {
    DERMIS_ASSERT(w > 0 && h > 0 && src.size() == static_cast<size_t>(w) * h);
    DERMIS_ASSERT(mask == nullptr || mask->size() == src.size());
    std::vector<glm::vec4> out(src.size());
    const bool alongU = axis == BlurAxis::U;
    const int count = alongU ? w : h;
    const int lines = alongU ? h : w;
    const size_t stride = alongU ? 1 : static_cast<size_t>(w);  // neighbours along the axis
    for (int line = 0; line < lines; ++line) {
        const size_t first = alongU ? static_cast<size_t>(line) * w : static_cast<size_t>(line);
        auto index = [&](int i) { return first + static_cast<size_t>(i) * stride; };
        auto at = [&](int i) { return src[index(i)]; };
        auto maskAt = [&](int i) { return static_cast<double>((*mask)[index(i)]); };
        for (int i = 0; i < count; ++i) {
            if (mask != nullptr && (*mask)[index(i)] <= 0.0f) {
                out[index(i)] = src[index(i)];  // outside the charts: copy (BlurKernel.h)
                continue;
            }
            out[index(i)] =
                blurSample<glm::vec4>(i, count, at, maskAt, mask != nullptr, spacingAt(index(i)));
        }
    }
    return out;
}

void checkSorted(const GaussianSum& profile, const char* what) {
    profile.validate(what);
    for (size_t t = 1; t < profile.terms.size(); ++t) {
        if (profile.terms[t].varianceMm2 < profile.terms[t - 1].varianceMm2)
            throw Error(
                "{}: gaussians must be sorted by increasing variance (term {}: {} mm² < "
                "{} mm²)",
                what, t, profile.terms[t].varianceMm2, profile.terms[t - 1].varianceMm2);
    }
}

BlurStep makeStep(int level, double varianceMm2, double previousVarianceMm2) {
    const double delta = varianceMm2 - previousVarianceMm2;
    // Sorted terms make delta ≥ 0; checked by the callers, asserted here.
    DERMIS_ASSERT(delta >= 0.0);
    const double deltaSigmaMm = std::sqrt(delta);  // variances add (technique §2.5)
    return {level, varianceMm2, delta, deltaSigmaMm, deltaSigmaMm * kSpacingCompensation};
}

// Levels for the terms from `firstBlurred` on, after a level 0 of variance level0Mm2.
LevelPlan planFrom(const GaussianSum& profile, size_t firstBlurred, double level0Mm2) {
    LevelPlan plan;
    plan.steps.push_back({0, level0Mm2, 0.0, 0.0, 0.0});
    plan.termLevel.assign(profile.terms.size(), 0);
    for (size_t t = firstBlurred; t < profile.terms.size(); ++t) {
        const double v = profile.terms[t].varianceMm2;
        // Equal variances share a level: there is nothing to blur between them.
        if (plan.steps.size() == 1 || v != plan.steps.back().varianceMm2)
            plan.steps.push_back(
                makeStep(static_cast<int>(plan.steps.size()), v, plan.steps.back().varianceMm2));
        plan.termLevel[t] = plan.steps.back().level;
    }
    return plan;
}

}  // namespace

std::array<double, kTapCount> sevenTapWeights() {
    return cachedWeights();
}

double sevenTapVarianceSpacing2() {
    double variance = 0.0;
    const auto& w = cachedWeights();
    for (int i = -3; i <= 3; ++i) variance += w[i + 3] * i * i;  // the mean is 0 (symmetric)
    return variance;
}

std::vector<BlurStep> computeBlurSteps(const GaussianSum& profile, double firstLevelVarianceMm2) {
    checkSorted(profile, "blur levels");
    if (!(firstLevelVarianceMm2 >= 0.0) ||
        profile.terms.front().varianceMm2 < firstLevelVarianceMm2)
        throw Error(
            "blur levels: the raw irradiance's variance {} mm² must be ≥ 0 and ≤ the "
            "narrowest term's {} mm²",
            firstLevelVarianceMm2, profile.terms.front().varianceMm2);
    return planFrom(profile, 0, firstLevelVarianceMm2).steps;
}

LevelPlan planLevels(const GaussianSum& profile, double unblurredVarianceMm2) {
    checkSorted(profile, "blur levels");
    size_t firstBlurred = 0;
    double level0Mm2 = 0.0;
    // Terms narrower than a texel are the raw irradiance (technique §2.8, §10 "talk table").
    while (firstBlurred < profile.terms.size() &&
           profile.terms[firstBlurred].varianceMm2 <= unblurredVarianceMm2) {
        level0Mm2 = profile.terms[firstBlurred].varianceMm2;
        ++firstBlurred;
    }
    return planFrom(profile, firstBlurred, level0Mm2);
}

double stretchTexelsPerMm(double worldUnitsPerTexel, double mmPerWorldUnit) {
    return 1.0 / (worldUnitsPerTexel * mmPerWorldUnit);
}

double stretchTexelsPerMmFromStored(double storedStretch, double storageScale,
                                    double mmPerWorldUnit) {
    return storedStretch / storageScale / mmPerWorldUnit;
}

double tapSpacingTexels(double spacingMm, double stretchTexelsPerMm) {
    return spacingMm * stretchTexelsPerMm;
}

double tapSpacingUv(double spacingMm, double stretchTexelsPerMm, int textureSizeTexels) {
    return spacingMm * stretchTexelsPerMm / textureSizeTexels;  // technique §3.2
}

std::vector<glm::vec4> blurPass(const std::vector<glm::vec4>& src, int w, int h, BlurAxis axis,
                                double spacingTexels, const std::vector<float>* mask) {
    return blurPassImpl(
        src, w, h, axis, [spacingTexels](size_t) { return spacingTexels; }, mask);
}

std::vector<glm::vec4> blurPass(const std::vector<glm::vec4>& src, int w, int h, BlurAxis axis,
                                const std::vector<float>& spacingTexels,
                                const std::vector<float>* mask) {
    DERMIS_ASSERT(spacingTexels.size() == src.size());
    return blurPassImpl(
        src, w, h, axis,
        [&spacingTexels](size_t index) { return static_cast<double>(spacingTexels[index]); }, mask);
}

std::vector<glm::vec4> blurSeparable(const std::vector<glm::vec4>& src, int w, int h,
                                     double spacingTexelsU, double spacingTexelsV,
                                     const std::vector<float>* mask) {
    // A 2D Gaussian is g(x)·g(y): a U pass then a V pass (technique §2.5).
    return blurPass(blurPass(src, w, h, BlurAxis::U, spacingTexelsU, mask), w, h, BlurAxis::V,
                    spacingTexelsV, mask);
}

std::vector<double> blurLine(std::span<const double> signal, double spacingTexels,
                             std::span<const double> mask) {
    const int count = static_cast<int>(signal.size());
    DERMIS_ASSERT(count > 0 && (mask.empty() || mask.size() == signal.size()));
    const bool masked = !mask.empty();
    auto at = [&](int i) { return signal[static_cast<size_t>(i)]; };
    auto maskAt = [&](int i) { return mask[static_cast<size_t>(i)]; };
    std::vector<double> out(signal.size());
    for (int i = 0; i < count; ++i) {
        out[static_cast<size_t>(i)] =
            masked && maskAt(i) <= 0.0
                ? at(i)  // outside the charts: copy
                : blurSample<double>(i, count, at, maskAt, masked, spacingTexels);
    }
    return out;
}

std::vector<double> blurImpulseResponse1D(int sizeTexels, std::span<const double> spacingsTexels) {
    DERMIS_ASSERT(sizeTexels > 0);
    std::vector<double> signal(static_cast<size_t>(sizeTexels), 0.0);
    signal[static_cast<size_t>(sizeTexels / 2)] = 1.0;
    for (double spacing : spacingsTexels) signal = blurLine(signal, spacing);
    return signal;
}

double passVarianceTexels2(double spacingTexels) {
    const auto& w = cachedWeights();
    double variance = 0.0;
    for (int j = -3; j <= 3; ++j) {
        const double offset = j * spacingTexels;
        const double frac = offset - std::floor(offset);
        variance += w[j + 3] * (offset * offset + frac * (1.0 - frac));
    }
    return variance;
}

}  // namespace dermis::physics
