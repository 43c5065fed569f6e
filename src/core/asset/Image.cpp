// Checks on and conversions of in-memory images: findNonFinite, toSrgb8 and fromSrgb8 (Image.h).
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

ImageF fromSrgb8(const Image8& encoded) {
    const size_t texels = size_t(encoded.width) * size_t(encoded.height);
    ImageF out{encoded.width, encoded.height, 3, std::vector<float>(texels * 3)};
    const size_t stride = size_t(encoded.channels);
    for (size_t i = 0; i < texels; ++i)
        for (size_t c = 0; c < 3; ++c)
            out.pixels[i * 3 + c] =
                physics::decodeSrgb8(encoded.pixels[i * stride + (stride >= 3 ? c : 0)]);
    return out;
}

}  // namespace dermis::asset
