#include "dermis/metrics/Flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "dermis/base/Error.h"
#include "dermis/metrics/ImagePair.h"

namespace dermis::metrics {

namespace {

constexpr double kPi = std::numbers::pi;

// LDR-FLIP's constants (Andersson et al. 2020): the colour pipeline's exponent qc, the
// error redistribution's cut-off pc and target pt, the feature exponent qf and the feature
// detectors' width w in degrees.
constexpr double kQc = 0.7, kPc = 0.4, kPt = 0.95, kQf = 0.5, kFeatureWidthDeg = 0.082;

// The contrast sensitivity functions of the achromatic, red-green and blue-yellow channels
// as sums of two Gaussians in frequency, a·exp(−bρ²), whose spatial form is
// a·√(π/b)·exp(−π²r²/b) with r in degrees (the paper's Table 1).
struct Csf {
    double a1, b1, a2, b2;
};
constexpr std::array<Csf, 3> kCsf{
    {{1.0, 0.0047, 0.0, 1e-5}, {1.0, 0.0053, 0.0, 1e-5}, {34.1, 0.04, 13.5, 0.025}}};

// Linear sRGB (D65) to CIE XYZ, and back.
constexpr double kRgbToXyz[3][3] = {{0.4124564, 0.3575761, 0.1804375},
                                    {0.2126729, 0.7151522, 0.0721750},
                                    {0.0193339, 0.1191920, 0.9503041}};
constexpr double kXyzToRgb[3][3] = {{3.2404542, -1.5371385, -0.4985314},
                                    {-0.9692660, 1.8760108, 0.0415560},
                                    {0.0556434, -0.2040259, 1.0572252}};

struct Vec3 {
    double x, y, z;
};

Vec3 mul(const double m[3][3], const Vec3& v) {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

// The reference white: linear RGB (1, 1, 1) in XYZ.
const Vec3 kWhite = mul(kRgbToXyz, {1.0, 1.0, 1.0});

// XYZ to the opponent space YyCxCz (a linearised CIELAB) and back.
Vec3 xyzToYCxCz(const Vec3& c) {
    const double y = c.y / kWhite.y;
    return {116.0 * y - 16.0, 500.0 * (c.x / kWhite.x - y), 200.0 * (y - c.z / kWhite.z)};
}

Vec3 yCxCzToXyz(const Vec3& c) {
    const double y = (c.x + 16.0) / 116.0;
    return {(c.y / 500.0 + y) * kWhite.x, y * kWhite.y, (y - c.z / 200.0) * kWhite.z};
}

// CIELAB of an XYZ colour (D65), then the Hunt effect: chroma scaled by 0.01·L.
Vec3 xyzToHuntLab(const Vec3& c) {
    auto f = [](double t) {
        constexpr double d = 6.0 / 29.0;
        return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
    };
    const double fx = f(c.x / kWhite.x), fy = f(c.y / kWhite.y), fz = f(c.z / kWhite.z);
    const double l = 116.0 * fy - 16.0;
    return {l, 0.01 * l * 500.0 * (fx - fy), 0.01 * l * 200.0 * (fy - fz)};
}

double hyab(const Vec3& p, const Vec3& q) {
    return std::abs(p.x - q.x) + std::hypot(p.y - q.y, p.z - q.z);
}

// One channel of an image, row 0 = top.
struct Plane {
    int width = 0, height = 0;
    std::vector<float> v;
    float at(int x, int y) const { return v[size_t(y) * size_t(width) + size_t(x)]; }
};

// Convolves along x then y with 1D kernels of odd length, the image's edge texels
// repeated beyond it.
Plane separable(const Plane& in, const std::vector<double>& kx, const std::vector<double>& ky) {
    const int w = in.width, h = in.height;
    const int rx = int(kx.size() / 2), ry = int(ky.size() / 2);
    Plane rows{w, h, std::vector<float>(in.v.size())};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int i = -rx; i <= rx; ++i)
                s += kx[size_t(i + rx)] * in.at(std::clamp(x + i, 0, w - 1), y);
            rows.v[size_t(y) * size_t(w) + size_t(x)] = float(s);
        }
    Plane out{w, h, std::vector<float>(in.v.size())};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int i = -ry; i <= ry; ++i)
                s += ky[size_t(i + ry)] * rows.at(x, std::clamp(y + i, 0, h - 1));
            out.v[size_t(y) * size_t(w) + size_t(x)] = float(s);
        }
    return out;
}

std::vector<double> gaussianTerm(double b, int radius, double ppd) {
    std::vector<double> k(size_t(2 * radius + 1));
    for (int i = -radius; i <= radius; ++i) {
        const double xDeg = i / ppd;
        k[size_t(i + radius)] = std::exp(-kPi * kPi * xDeg * xDeg / b);
    }
    return k;
}

double sum(const std::vector<double>& k) {
    double s = 0.0;
    for (double v : k) s += v;
    return s;
}

// The CSF filter of one channel: each term's separable Gaussian weighted by a·√(π/b), the
// 2D kernel normalised to sum 1.
Plane csfFilter(const Plane& in, const Csf& csf, int radius, double ppd) {
    const std::vector<double> g1 = gaussianTerm(csf.b1, radius, ppd);
    const double s1 = sum(g1);
    const double w1 = csf.a1 * std::sqrt(kPi / csf.b1);
    if (csf.a2 == 0.0) {
        std::vector<double> k = g1;
        for (double& v : k) v /= s1;
        return separable(in, k, k);
    }
    const std::vector<double> g2 = gaussianTerm(csf.b2, radius, ppd);
    const double s2 = sum(g2);
    const double w2 = csf.a2 * std::sqrt(kPi / csf.b2);
    const double total = w1 * s1 * s1 + w2 * s2 * s2;
    // (w1·g1⊗g1 + w2·g2⊗g2) / total: two separable passes, added.
    std::vector<double> k1 = g1, k2 = g2;
    const double f1 = std::sqrt(w1 / total), f2 = std::sqrt(w2 / total);
    for (double& v : k1) v *= f1;
    for (double& v : k2) v *= f2;
    Plane a = separable(in, k1, k1);
    const Plane b = separable(in, k2, k2);
    for (size_t i = 0; i < a.v.size(); ++i) a.v[i] += b.v[i];
    return a;
}

// The feature detectors: along one axis the first or second derivative of a Gaussian of
// σ = w/2 degrees, its positive weights summing to 1 and its negative ones to −1; across
// it the Gaussian, summing to 1.
struct FeatureKernels {
    std::vector<double> gauss, edge, point;
};

FeatureKernels featureKernels(double ppd) {
    const double sigma = 0.5 * kFeatureWidthDeg * ppd;
    const int radius = int(std::ceil(3.0 * sigma));
    FeatureKernels k;
    for (int i = -radius; i <= radius; ++i) {
        const double g = std::exp(-double(i) * i / (2.0 * sigma * sigma));
        k.gauss.push_back(g);
        k.edge.push_back(-double(i) * g);
        k.point.push_back((double(i) * i / (sigma * sigma) - 1.0) * g);
    }
    const double gs = sum(k.gauss);
    for (double& v : k.gauss) v /= gs;
    for (std::vector<double>* d : {&k.edge, &k.point}) {
        double pos = 0.0, neg = 0.0;
        for (double v : *d) (v > 0 ? pos : neg) += v;
        for (double& v : *d) v = v > 0 ? v / pos : v / -neg;
    }
    return k;
}

struct Input {
    std::array<Plane, 3> yCxCz;
};

Input toYCxCz(const ImageF& image) {
    Input in;
    const size_t n = size_t(image.width) * size_t(image.height);
    for (Plane& p : in.yCxCz) p = {image.width, image.height, std::vector<float>(n)};
    for (size_t i = 0; i < n; ++i) {
        const float* px = &image.pixels[i * size_t(image.channels)];
        const Vec3 rgb{std::clamp(double(px[0]), 0.0, 1.0), std::clamp(double(px[1]), 0.0, 1.0),
                       std::clamp(double(px[2]), 0.0, 1.0)};
        const Vec3 c = xyzToYCxCz(mul(kRgbToXyz, rgb));
        in.yCxCz[0].v[i] = float(c.x);
        in.yCxCz[1].v[i] = float(c.y);
        in.yCxCz[2].v[i] = float(c.z);
    }
    return in;
}

}  // namespace

double Viewing::pixelsPerDegree() const {
    return monitorDistanceM * (monitorWidthPixels / monitorWidthM) * (kPi / 180.0);
}

FlipMap ldrFlip(const ImageF& reference, const ImageF& test, const Viewing& viewing) {
    checkPair(reference, test, "ldr flip", 3);
    const double ppd = viewing.pixelsPerDegree();
    const int w = reference.width, h = reference.height;
    const size_t n = size_t(w) * size_t(h);
    const Input ref = toYCxCz(reference), tst = toYCxCz(test);

    // Colour: each channel filtered by its CSF (one radius for all, from the widest term),
    // back to linear RGB clamped to [0, 1], then Hunt-adjusted CIELAB and HyAB.
    double bMax = 0.0;
    for (const Csf& c : kCsf) bMax = std::max({bMax, c.b1, c.a2 != 0.0 ? c.b2 : 0.0});
    const int radius = int(std::ceil(3.0 * std::sqrt(bMax / (2.0 * kPi * kPi)) * ppd));
    std::array<Plane, 3> fr, ft;
    for (size_t c = 0; c < 3; ++c) {
        fr[c] = csfFilter(ref.yCxCz[c], kCsf[c], radius, ppd);
        ft[c] = csfFilter(tst.yCxCz[c], kCsf[c], radius, ppd);
    }
    auto huntLab = [](const std::array<Plane, 3>& p, size_t i) {
        Vec3 rgb = mul(kXyzToRgb, yCxCzToXyz({p[0].v[i], p[1].v[i], p[2].v[i]}));
        rgb = {std::clamp(rgb.x, 0.0, 1.0), std::clamp(rgb.y, 0.0, 1.0),
               std::clamp(rgb.z, 0.0, 1.0)};
        return xyzToHuntLab(mul(kRgbToXyz, rgb));
    };
    const double cMax = std::pow(hyab(xyzToHuntLab(mul(kRgbToXyz, {0.0, 1.0, 0.0})),
                                      xyzToHuntLab(mul(kRgbToXyz, {0.0, 0.0, 1.0}))),
                                 kQc);
    const double pcCMax = kPc * cMax;

    // Features: edges and points of the unfiltered, normalised achromatic channel.
    const FeatureKernels k = featureKernels(ppd);
    auto features = [&](const Input& in) {
        Plane y = in.yCxCz[0];
        for (float& v : y.v) v = (v + 16.0f) / 116.0f;
        return std::array<Plane, 4>{separable(y, k.edge, k.gauss), separable(y, k.gauss, k.edge),
                                    separable(y, k.point, k.gauss), separable(y, k.gauss, k.point)};
    };
    const std::array<Plane, 4> er = features(ref), et = features(tst);

    FlipMap out{w, h, std::vector<float>(n), 0.0};
    double total = 0.0;
    for (size_t i = 0; i < n; ++i) {
        double colour = std::pow(hyab(huntLab(fr, i), huntLab(ft, i)), kQc);
        colour = colour < pcCMax ? colour * kPt / pcCMax
                                 : kPt + (colour - pcCMax) / (cMax - pcCMax) * (1.0 - kPt);
        const double edge =
            std::abs(std::hypot(er[0].v[i], er[1].v[i]) - std::hypot(et[0].v[i], et[1].v[i]));
        const double point =
            std::abs(std::hypot(er[2].v[i], er[3].v[i]) - std::hypot(et[2].v[i], et[3].v[i]));
        const double feature = std::pow(std::max(edge, point) / std::numbers::sqrt2, kQf);
        const double e = std::pow(colour, 1.0 - feature);
        out.error[i] = float(e);
        total += e;
    }
    out.mean = total / double(n);
    return out;
}

namespace {

// The ACES filmic curve as Narkowicz fitted it (2015), applied to 0.6·x as HDR-FLIP does:
// t(x) = (2.51y² + 0.03y) / (2.43y² + 0.59y + 0.14), y = 0.6x.
double acesTone(double x) {
    const double y = 0.6 * x;
    return (2.51 * y * y + 0.03 * y) / (2.43 * y * y + 0.59 * y + 0.14);
}

// The x ≥ 0 where acesTone(x) = t, t in (0, 1): the root of the quadratic
// (2.51 − 2.43t)y² + (0.03 − 0.59t)y − 0.14t = 0.
double acesInverse(double t) {
    const double a = 2.51 - 2.43 * t, b = 0.03 - 0.59 * t, c = -0.14 * t;
    return (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a) / 0.6;
}

double luminance(const float* p) {
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

}  // namespace

HdrFlipMap hdrFlip(const ImageF& reference, const ImageF& test, const Viewing& viewing) {
    checkPair(reference, test, "hdr flip", 3);
    const size_t n = size_t(reference.width) * size_t(reference.height);
    const size_t stride = size_t(reference.channels);
    for (const ImageF* im : {&reference, &test})
        for (size_t i = 0; i < n; ++i)
            for (size_t c = 0; c < 3; ++c) {
                const float v = im->pixels[i * stride + c];
                if (!std::isfinite(v) || v < 0.0f)
                    throw Error(
                        "hdr flip: the {} image has {} at pixel ({}, {}); HDR-FLIP needs "
                        "finite, non-negative radiance",
                        im == &reference ? "reference" : "test", v, i % size_t(reference.width),
                        i / size_t(reference.width));
            }
    // The exposures: from where the reference's brightest pixel tone-maps to 0.85, to where
    // its median one does; one per stop, at least two.
    // The median is over the pixels with light (luminance > 0): a render on a black
    // background would otherwise have a median of 0 and no stop exposure (the reference
    // implementation then computes an infinite one; docs/compare.md).
    std::vector<double> lum;
    lum.reserve(n);
    double maxLum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        const double y = luminance(&reference.pixels[i * stride]);
        if (y > 0.0) lum.push_back(y);
        maxLum = std::max(maxLum, y);
    }
    double medianLum = 0.0;
    if (!lum.empty()) {
        std::nth_element(lum.begin(), lum.begin() + long(lum.size() / 2), lum.end());
        medianLum = lum[lum.size() / 2];
    }
    const double x85 = acesInverse(0.85);
    HdrFlipMap out;
    out.width = reference.width;
    out.height = reference.height;
    out.error.assign(n, 0.0f);
    if (maxLum <= 0.0) {
        // A black reference: one exposure, the test as it is.
        out.exposures = 1;
    } else {
        out.startExposure = std::log2(x85 / maxLum);
        out.stopExposure = medianLum > 0.0 ? std::log2(x85 / medianLum) : out.startExposure;
        out.exposures = std::max(2, int(std::ceil(out.stopExposure - out.startExposure)));
    }
    ImageF r{reference.width, reference.height, 3, std::vector<float>(n * 3)};
    ImageF t = r;
    for (int e = 0; e < out.exposures; ++e) {
        const double c = out.exposures == 1
                             ? 0.0
                             : out.startExposure + (out.stopExposure - out.startExposure) * e /
                                                       double(out.exposures - 1);
        const double scale = std::exp2(c);
        for (size_t i = 0; i < n; ++i)
            for (size_t k = 0; k < 3; ++k) {
                r.pixels[i * 3 + k] =
                    float(std::clamp(acesTone(scale * reference.pixels[i * stride + k]), 0.0, 1.0));
                t.pixels[i * 3 + k] =
                    float(std::clamp(acesTone(scale * test.pixels[i * stride + k]), 0.0, 1.0));
            }
        const FlipMap m = ldrFlip(r, t, viewing);
        for (size_t i = 0; i < n; ++i) out.error[i] = std::max(out.error[i], m.error[i]);
    }
    double total = 0.0;
    for (float v : out.error) total += v;
    out.mean = total / double(n);
    return out;
}

}  // namespace dermis::metrics
