#include "dermis/reference/EnvironmentSampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dermis/base/Error.h"

namespace dermis::reference {

namespace {
constexpr double kPi = std::numbers::pi;

// Index i with cdf[i] ≤ x < cdf[i + 1], skipping entries of zero width.
int findInterval(const double* cdf, int count, double x) {
    const double* end = cdf + count + 1;
    const double* it = std::upper_bound(cdf, end, x);
    int i = int(it - cdf) - 1;
    i = std::clamp(i, 0, count - 1);
    while (i > 0 && cdf[i + 1] <= cdf[i]) --i;  // a zero-width bin at the top end
    return i;
}

// Solid angle of row j's texels: Δφ · (cos θ_top − cos θ_bottom).
double texelSolidAngle(int row, int width, int height) {
    return (2.0 * kPi / width) *
           (std::cos(kPi * row / height) - std::cos(kPi * (row + 1) / height));
}
}  // namespace

EnvironmentSampler::EnvironmentSampler(const ImageF& radiance, double scale,
                                       const physics::EquirectFrame& frame, const char* name)
    : mWidth(radiance.width), mHeight(radiance.height), mFrame(frame) {
    if (radiance.width < 1 || radiance.height < 1 ||
        (radiance.channels != 3 && radiance.channels != 4) ||
        radiance.pixels.size() != radiance.expectedSize())
        throw Error("{}: an environment needs a non-empty RGB or RGBA image, not {}x{}x{}", name,
                    radiance.width, radiance.height, radiance.channels);
    const size_t texels = size_t(mWidth) * mHeight;
    mRadiance.resize(texels);
    mTexelProbability.assign(texels, 0.0);
    mColumnCdf.assign(size_t(mWidth + 1) * mHeight, 0.0);
    mRowCdf.assign(size_t(mHeight) + 1, 0.0);
    for (int y = 0; y < mHeight; ++y) {
        const double solidAngle = texelSolidAngle(y, mWidth, mHeight);
        double* cdf = &mColumnCdf[size_t(y) * (mWidth + 1)];
        for (int x = 0; x < mWidth; ++x) {
            const size_t i = size_t(y) * mWidth + x;
            const float* p = &radiance.pixels[i * radiance.channels];
            glm::vec3 c(std::max(p[0], 0.0f), std::max(p[1], 0.0f), std::max(p[2], 0.0f));
            c *= float(scale);
            mRadiance[i] = c;
            mTexelProbability[i] = (double(c.r) + c.g + c.b) / 3.0 * solidAngle;
            cdf[x + 1] = cdf[x] + mTexelProbability[i];
        }
        mRowCdf[y + 1] = mRowCdf[y] + cdf[mWidth];
        if (cdf[mWidth] > 0.0)
            for (int x = 1; x <= mWidth; ++x) cdf[x] /= cdf[mWidth];
    }
    mTotal = mRowCdf[mHeight];
    if (mTotal <= 0.0) return;
    for (double& c : mRowCdf) c /= mTotal;
    for (double& p : mTexelProbability) p /= mTotal;
}

EnvironmentSampler::Sample EnvironmentSampler::sample(double u1, double u2) const {
    Sample s;
    if (black()) return s;
    const int row = findInterval(mRowCdf.data(), mHeight, u1);
    const double rowWidth = mRowCdf[row + 1] - mRowCdf[row];
    const double v1 = rowWidth > 0.0 ? std::clamp((u1 - mRowCdf[row]) / rowWidth, 0.0, 1.0) : 0.5;
    const double* cdf = &mColumnCdf[size_t(row) * (mWidth + 1)];
    const int column = findInterval(cdf, mWidth, u2);
    const double columnWidth = cdf[column + 1] - cdf[column];
    const double v2 =
        columnWidth > 0.0 ? std::clamp((u2 - cdf[column]) / columnWidth, 0.0, 1.0) : 0.5;
    // Uniform over the texel's patch of the sphere: φ uniform, cos θ uniform.
    const double cosTop = std::cos(kPi * row / mHeight);
    const double cosBottom = std::cos(kPi * (row + 1) / mHeight);
    const double cosTheta = cosTop + v1 * (cosBottom - cosTop);
    const double u = (column + v2) / mWidth;
    const double v = std::acos(std::clamp(cosTheta, -1.0, 1.0)) / kPi;
    s.direction = physics::equirectDirection(u, v, mFrame);
    const size_t i = size_t(row) * mWidth + column;
    s.radiance = glm::dvec3(mRadiance[i]);
    s.pdf = mTexelProbability[i] / texelSolidAngle(row, mWidth, mHeight);
    return s;
}

int EnvironmentSampler::texelOf(const glm::dvec3& directionWorld, int& column, int& row) const {
    // v = θ/π, the coordinate whose cosine the sampler draws uniformly.
    const glm::dvec2 uv = physics::equirectUv(directionWorld, mFrame);
    column = std::clamp(int(uv.x * mWidth), 0, mWidth - 1);
    row = std::clamp(int(uv.y * mHeight), 0, mHeight - 1);
    return row * mWidth + column;
}

double EnvironmentSampler::pdf(const glm::dvec3& directionWorld) const {
    if (black()) return 0.0;
    int column, row;
    const int i = texelOf(directionWorld, column, row);
    return mTexelProbability[size_t(i)] / texelSolidAngle(row, mWidth, mHeight);
}

glm::dvec3 EnvironmentSampler::radiance(const glm::dvec3& directionWorld) const {
    int column, row;
    return glm::dvec3(mRadiance[size_t(texelOf(directionWorld, column, row))]);
}

}  // namespace dermis::reference
