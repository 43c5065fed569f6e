#pragma once
// Images in memory: 8-bit and float pixel buffers, the check for non-finite values and
// the conversion of a linear float image to 8-bit sRGB.
//
// Pixel layout everywhere: row 0 is the TOP row of the image (what PNG, JPEG, Radiance
// and EXR store first, and what the glTF UV convention samples at v = 0), channels
// interleaved, no padding between rows. Textures are uploaded in this order.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

// Image8 and ImageF are vocabulary types of the whole API (loaders return them, the
// renderer uploads and reads back them), so they live in namespace dermis, as Mesh does.
namespace dermis {

// 8 bits per channel. 1 = grey, 2 = grey + alpha, 3 = RGB, 4 = RGBA. Colour maps are
// sRGB-encoded as stored; normal, AO and mask maps are plain [0, 255] values.
struct Image8 {
    int width = 0, height = 0, channels = 0;
    std::vector<uint8_t> pixels;  // width * height * channels, row 0 = top

    size_t expectedSize() const {
        return size_t(width > 0 ? width : 0) * size_t(height > 0 ? height : 0) *
               size_t(channels > 0 ? channels : 0);
    }
};

// 32-bit float per channel, linear (radiance, irradiance, lookup tables). Channel
// counts as for Image8.
struct ImageF {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;  // width * height * channels, row 0 = top

    size_t expectedSize() const {
        return size_t(width > 0 ? width : 0) * size_t(height > 0 ? height : 0) *
               size_t(channels > 0 ? channels : 0);
    }
};

}  // namespace dermis

namespace dermis::asset {

// Index (into pixels) of the first NaN or ±Inf value, or nullopt when all are finite.
std::optional<size_t> findNonFinite(const ImageF& image);

// The 8-bit sRGB version of a linear float image, for PNG output: colour channels
// are sRGB-encoded (encodeSrgb8, Srgb.h); alpha (channel 2 of 2, channel 4 of 4) is stored
// linearly, rounded and clamped, as PNG expects.
Image8 toSrgb8(const ImageF& linear);
// The other way, for measuring what a PNG shows: linear RGB (3 channels) from an 8-bit
// sRGB image of 1–4 channels (decodeSrgb8 per colour channel; grey is replicated, alpha
// dropped).
ImageF fromSrgb8(const Image8& encoded);

}  // namespace dermis::asset
