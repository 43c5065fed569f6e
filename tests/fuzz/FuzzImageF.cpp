// Linear float images: dermis::io::loadImageF (Radiance .hdr, decoded by dermis; OpenEXR
// through tinyexr), detected by content. A loaded image must be finite and of its size.
#include <cstddef>
#include <cstdint>

#include "FuzzSupport.h"
#include "dermis/base/Error.h"
#include "dermis/io/image/ImageFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto path = dermis::fuzz::writeInput("input.img", data, size);
    try {
        const dermis::ImageF image = dermis::io::loadImageF(path);
        if (image.pixels.size() != image.expectedSize()) __builtin_trap();
        if (dermis::asset::findNonFinite(image)) __builtin_trap();
    } catch (const dermis::Error&) {
    }
    return 0;
}
