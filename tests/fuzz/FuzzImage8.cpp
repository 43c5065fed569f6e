// 8-bit images: dermis::io::loadImage8 (PNG, JPEG, BMP by signature, through stb_image),
// with the channel conversion 0..4 chosen by the input's size, so every path is reached.
// An input without one of those signatures is named input.tga (TGA has no signature:
// loadImage8 knows it by its extension), so the TGA reader is fuzzed too.
#include <cstddef>
#include <cstdint>

#include "FuzzSupport.h"
#include "dermis/base/Error.h"
#include "dermis/io/image/ImageFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto path = dermis::fuzz::writeInput(dermis::fuzz::image8Name(data, size), data, size);
    try {
        const dermis::Image8 image = dermis::io::loadImage8(path, int(size % 5));
        if (image.pixels.size() != image.expectedSize()) __builtin_trap();
    } catch (const dermis::Error&) {
    }
    return 0;
}
