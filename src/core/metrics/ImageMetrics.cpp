#include "dermis/metrics/ImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/metrics/ImagePair.h"

namespace dermis::metrics {

namespace {

void checkPairAndMask(const ImageF& reference, const ImageF& test, const Mask& mask,
                      const char* what) {
    metrics::checkPair(reference, test, what);
    if (!mask.empty() && mask.size() != size_t(reference.width) * size_t(reference.height))
        throw Error("{}: the mask has {} pixels, the images {}", what, mask.size(),
                    size_t(reference.width) * size_t(reference.height));
}

// Calls f(reference value, test value) for the first min(3, channels) channels of every
// pixel in the mask; returns how many values it visited. Throws when the mask is empty of
// pixels.
template <typename F>
size_t forEachValue(const ImageF& reference, const ImageF& test, const Mask& mask, const char* what,
                    F&& f) {
    const size_t n = size_t(reference.width) * size_t(reference.height);
    const size_t stride = size_t(reference.channels);
    const size_t used = std::min<size_t>(stride, 3);
    size_t count = 0;
    for (size_t i = 0; i < n; ++i) {
        if (!mask.empty() && !mask[i]) continue;
        for (size_t c = 0; c < used; ++c)
            f(double(reference.pixels[i * stride + c]), double(test.pixels[i * stride + c]));
        count += used;
    }
    if (count == 0) throw Error("{}: the mask leaves no pixel", what);
    return count;
}

}  // namespace

double relativeMse(const ImageF& reference, const ImageF& test, double epsilon, const Mask& mask) {
    checkPairAndMask(reference, test, mask, "relMSE");
    double s = 0.0;
    const size_t count = forEachValue(reference, test, mask, "relMSE", [&](double r, double t) {
        s += (t - r) * (t - r) / (r * r + epsilon);
    });
    return s / double(count);
}

double meanSquaredError(const ImageF& reference, const ImageF& test, const Mask& mask) {
    checkPairAndMask(reference, test, mask, "MSE");
    double s = 0.0;
    const size_t count = forEachValue(reference, test, mask, "MSE",
                                      [&](double r, double t) { s += (t - r) * (t - r); });
    return s / double(count);
}

double psnrDb(const ImageF& reference, const ImageF& test, double peak, const Mask& mask) {
    const double mse = meanSquaredError(reference, test, mask);
    if (mse == 0.0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(peak * peak / mse);
}

double relativeL2(const ImageF& reference, const ImageF& test, const Mask& mask) {
    checkPairAndMask(reference, test, mask, "relative L2");
    double d = 0.0, r2 = 0.0;
    forEachValue(reference, test, mask, "relative L2", [&](double r, double t) {
        d += (t - r) * (t - r);
        r2 += r * r;
    });
    if (d == 0.0) return 0.0;
    return r2 > 0.0 ? std::sqrt(d / r2) : std::numeric_limits<double>::infinity();
}

double ssim(const ImageF& reference, const ImageF& test, double range, const Mask& mask) {
    checkPairAndMask(reference, test, mask, "SSIM");
    constexpr int kWindow = 11, kRadius = kWindow / 2;
    const int w = reference.width, h = reference.height;
    if (w < kWindow || h < kWindow)
        throw Error("SSIM: the images are {}x{}, smaller than its {}x{} window", w, h, kWindow,
                    kWindow);
    auto luma = [](const ImageF& im) {
        std::vector<double> y(size_t(im.width) * size_t(im.height));
        const size_t stride = size_t(im.channels);
        for (size_t i = 0; i < y.size(); ++i) {
            const float* p = &im.pixels[i * stride];
            y[i] = stride >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : p[0];
        }
        return y;
    };
    const std::vector<double> x = luma(reference), y = luma(test);
    double g[kWindow];
    double gs = 0.0;
    for (int i = 0; i < kWindow; ++i) {
        const double d = i - kRadius;
        g[i] = std::exp(-d * d / (2.0 * 1.5 * 1.5));
        gs += g[i];
    }
    for (double& v : g) v /= gs;
    // Separable Gaussian moments over the valid windows: rows first, then columns.
    const int vw = w - kWindow + 1, vh = h - kWindow + 1;
    auto blurValid = [&](auto&& value) {
        std::vector<double> rows(size_t(vw) * size_t(h));
        for (int r = 0; r < h; ++r)
            for (int c = 0; c < vw; ++c) {
                double s = 0.0;
                for (int k = 0; k < kWindow; ++k)
                    s += g[k] * value(size_t(r) * size_t(w) + size_t(c + k));
                rows[size_t(r) * size_t(vw) + size_t(c)] = s;
            }
        std::vector<double> out(size_t(vw) * size_t(vh));
        for (int r = 0; r < vh; ++r)
            for (int c = 0; c < vw; ++c) {
                double s = 0.0;
                for (int k = 0; k < kWindow; ++k)
                    s += g[k] * rows[size_t(r + k) * size_t(vw) + size_t(c)];
                out[size_t(r) * size_t(vw) + size_t(c)] = s;
            }
        return out;
    };
    const auto mx = blurValid([&](size_t i) { return x[i]; });
    const auto my = blurValid([&](size_t i) { return y[i]; });
    const auto xx = blurValid([&](size_t i) { return x[i] * x[i]; });
    const auto yy = blurValid([&](size_t i) { return y[i] * y[i]; });
    const auto xy = blurValid([&](size_t i) { return x[i] * y[i]; });
    const double c1 = (0.01 * range) * (0.01 * range), c2 = (0.03 * range) * (0.03 * range);
    double total = 0.0;
    size_t windows = 0;
    for (size_t i = 0; i < mx.size(); ++i) {
        const size_t centre = (i / size_t(vw) + kRadius) * size_t(w) + i % size_t(vw) + kRadius;
        if (!mask.empty() && !mask[centre]) continue;
        ++windows;
        const double sx = xx[i] - mx[i] * mx[i], sy = yy[i] - my[i] * my[i];
        const double sxy = xy[i] - mx[i] * my[i];
        total += (2.0 * mx[i] * my[i] + c1) * (2.0 * sxy + c2) /
                 ((mx[i] * mx[i] + my[i] * my[i] + c1) * (sx + sy + c2));
    }
    if (windows == 0) throw Error("SSIM: the mask leaves no 11x11 window");
    return total / double(windows);
}

}  // namespace dermis::metrics
