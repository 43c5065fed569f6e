// 8-bit images: dermis::io::loadImage8 (PNG, JPEG, BMP by signature, through stb_image),
// with the channel conversion 0..4 chosen by the input's size, so every path is reached.
#include <cstddef>
#include <cstdint>

#include "FuzzSupport.h"
#include "core/io/Image.h"
#include "core/physics/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto path = dermis::fuzz::writeInput("input.img", data, size);
    try {
        const dermis::io::Image8 image = dermis::io::loadImage8(path, int(size % 5));
        if (image.pixels.size() != image.expectedSize()) __builtin_trap();
    } catch (const dermis::Error&) {
    }
    return 0;
}
