// Checks on and conversions of in-memory images: findNonFinite and toSrgb8 (ImageData.h).
#include "dermis/asset/Image.h"

#include <cmath>

#include "dermis/physics/Srgb.h"

namespace dermis::asset {

std::optional<size_t> findNonFinite(const ImageF& image) {
    for (size_t i = 0; i < image.pixels.size(); ++i)
        if (!std::isfinite(image.pixels[i])) return i;
    return std::nullopt;
}

Image8 toSrgb8(const ImageF& linear) {
    Image8 out;
    out.width = linear.width;
    out.height = linear.height;
    out.channels = linear.channels;
    out.pixels.reserve(linear.pixels.size());
    const int alphaChannel = linear.channels == 2 ? 1 : linear.channels == 4 ? 3 : -1;
    for (size_t i = 0; i < linear.pixels.size(); ++i) {
        const float v = linear.pixels[i];
        const bool isAlpha =
            linear.channels > 0 && int(i % size_t(linear.channels)) == alphaChannel;
        if (isAlpha) {
            const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;  // NaN → 0
            out.pixels.push_back(uint8_t(std::lround(double(clamped) * 255.0)));
        } else {
            out.pixels.push_back(physics::encodeSrgb8(v));
        }
    }
    return out;
}

}  // namespace dermis::asset
