// Radiance RGBE (.hdr) images: recognised and decoded here (ImageFormats.h), for loadImageF.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "image/ImageFormats.h"

namespace dermis::io::detail {
namespace fs = std::filesystem;

// ---- Radiance RGBE -------------------------------------------------------------
//
// Decoded here rather than by stb_image: the stb in Debian 12 loops forever on a
// run-length scanline that ends early (a zero count past the end of the file), and a
// truncated environment map must be an Error, not a hang. The conversion is stb's
// (and Radiance's): m · 2^(e − 136) per channel, 0 when e = 0.

bool isRadiance(std::span<const uint8_t> bytes) {
    auto startsWith = [&](const char* magic) {
        const size_t n = std::strlen(magic);
        return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
    };
    return startsWith("#?RADIANCE") || startsWith("#?RGBE");
}

ImageF loadRadiance(const fs::path& path, std::span<const uint8_t> bytes) {
    size_t pos = 0;
    auto corrupt = [&](const std::string& reason) { throwCorrupt(path, "HDR image", reason); };
    auto readLine = [&]() -> std::string {
        const size_t start = pos;
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
        if (pos >= bytes.size()) corrupt("the header ends early");
        if (pos - start > 4096) corrupt("header line too long");
        std::string line(reinterpret_cast<const char*>(bytes.data()) + start, pos - start);
        ++pos;  // the newline
        return line;
    };

    readLine();  // the magic, checked by isRadiance
    for (;;) {
        const std::string line = readLine();
        if (line.empty()) break;
        if (line.rfind("FORMAT=", 0) == 0 && line != "FORMAT=32-bit_rle_rgbe")
            throw Error("{}: unsupported Radiance format '{}' (only 32-bit_rle_rgbe)",
                        path.string(), oneLine(line.substr(7, 40)));
    }
    const std::string resolution = readLine();
    int height = 0, width = 0;
    if (std::sscanf(resolution.c_str(), "-Y %d +X %d", &height, &width) != 2)
        throw Error("{}: unsupported Radiance orientation '{}' (only \"-Y H +X W\")", path.string(),
                    oneLine(resolution));
    if (width <= 0 || height <= 0) throw Error("{}: image has zero size", path.string());
    if (width > (1 << 16) || height > (1 << 16) || int64_t(width) * height > (int64_t(1) << 28))
        throw Error("{}: HDR image of {}x{} is too large", path.string(), width, height);
    // Nor more rows than the data can hold, checked before allocating (fuzzing found a
    // 38-byte file claiming 47771x3885 pixels, 2.2 GB): a flat row takes 4 bytes a pixel,
    // a run-length row at least 4 + 4 channels x 2 bytes per run of up to 127 pixels.
    {
        const bool rleWidth = width >= 8 && width < 32768;
        const uint64_t minRow =
            rleWidth ? 4 + 8 * ((uint64_t(width) + 126) / 127) : 4 * uint64_t(width);
        if (uint64_t(bytes.size() - pos) < minRow * uint64_t(height))
            corrupt("the data ends early");
    }

    auto next = [&]() -> uint8_t {
        if (pos >= bytes.size()) corrupt("the data ends early");
        return bytes[pos++];
    };
    ImageF image;
    image.width = width;
    image.height = height;
    image.channels = 3;
    image.pixels.resize(image.expectedSize());
    std::vector<uint8_t> scanline(size_t(width) * 4);
    for (int row = 0; row < height; ++row) {
        // New-style RLE is flagged by 2, 2, then the width in 15 bits; it is only used
        // for widths in [8, 32767]. Anything else is a flat row of RGBE quadruples.
        const bool rle = width >= 8 && width < 32768 && pos + 4 <= bytes.size() &&
                         bytes[pos] == 2 && bytes[pos + 1] == 2 && (bytes[pos + 2] & 0x80) == 0;
        if (rle) {
            const int encodedWidth = (int(bytes[pos + 2]) << 8) | bytes[pos + 3];
            if (encodedWidth != width) corrupt("scanline length differs from the image width");
            pos += 4;
            for (int channel = 0; channel < 4; ++channel) {
                int x = 0;
                while (x < width) {
                    int count = next();
                    if (count > 128) {  // a run of one value
                        count -= 128;
                        if (count > width - x) corrupt("bad run-length data");
                        const uint8_t value = next();
                        for (int k = 0; k < count; ++k)
                            scanline[size_t(x++) * 4 + size_t(channel)] = value;
                    } else {  // `count` literal values
                        if (count == 0 || count > width - x) corrupt("bad run-length data");
                        for (int k = 0; k < count; ++k)
                            scanline[size_t(x++) * 4 + size_t(channel)] = next();
                    }
                }
            }
        } else {
            if (bytes.size() - pos < scanline.size()) corrupt("the data ends early");
            std::memcpy(scanline.data(), bytes.data() + pos, scanline.size());
            pos += scanline.size();
        }
        float* out = image.pixels.data() + size_t(row) * size_t(width) * 3;
        for (int x = 0; x < width; ++x) {
            const uint8_t* rgbe = &scanline[size_t(x) * 4];
            const float scale = rgbe[3] ? std::ldexp(1.0f, int(rgbe[3]) - (128 + 8)) : 0.0f;
            for (int c = 0; c < 3; ++c) out[x * 3 + c] = float(rgbe[c]) * scale;
        }
    }
    return image;
}

}  // namespace dermis::io::detail
