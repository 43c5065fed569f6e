// PNG, JPEG, BMP and TGA through stb_image and stb_image_write: loadImage8 and writePng
// (Image.h), with the checks that keep a hostile file from reaching stb.

// stb_image and stb_image_write are used through Debian's shared library (libstb.so),
// which contains the implementations: this file only includes their declarations, so no
// STB_*_IMPLEMENTATION macro may be defined here.
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/io/image/ImageFile.h"
#include "image/ImageFormats.h"

namespace dermis::io {
namespace fs = std::filesystem;
using detail::checkImage;
using detail::isExr;
using detail::isRadiance;
using detail::throwCorrupt;

namespace {

// ---- stb_image reading through callbacks, to detect truncation -----------------
//
// stb_image does not report every truncated file: its JPEG reader, for one, pads a
// short file with zeros and "succeeds" with a partly grey image. Reading through
// callbacks shows it: stb only asks for more bytes when all bytes are gone if the data
// ended before the decoder was done (a complete file is never read past its end).
struct StbReader {
    const uint8_t* data = nullptr;
    size_t size = 0;
    size_t pos = 0;
    bool readPastEnd = false;

    static int read(void* user, char* out, int count) {
        auto* r = static_cast<StbReader*>(user);
        if (count <= 0) return 0;
        if (r->pos >= r->size) {
            r->readPastEnd = true;
            return 0;
        }
        const size_t n = std::min(size_t(count), r->size - r->pos);
        std::memcpy(out, r->data + r->pos, n);
        r->pos += n;
        return int(n);
    }
    static void skip(void* user, int n) {
        auto* r = static_cast<StbReader*>(user);
        if (n < 0) {
            const size_t back = size_t(-int64_t(n));
            r->pos = back > r->pos ? 0 : r->pos - back;
        } else if (size_t(n) > r->size - r->pos) {
            r->readPastEnd = true;  // a chunk or segment runs past the end of the file
            r->pos = r->size;
        } else {
            r->pos += size_t(n);
        }
    }
    static int eof(void* user) {
        auto* r = static_cast<StbReader*>(user);
        return r->pos >= r->size ? 1 : 0;
    }
    static constexpr stbi_io_callbacks kCallbacks{&read, &skip, &eof};
};

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

std::string stbReason() {
    const char* r = stbi_failure_reason();
    return r ? r : "unknown error";
}

// ---- what an 8-bit image's header claims, against the file ----------------------
//
// stb_image allocates for the size a header claims before it reads the pixels, and
// decodes a short file as if it were padded with zeros (loadImage8 only learns of the
// truncation afterwards). Fuzzing found a 510-byte PNG that made it realloc 2 GiB; by
// hand, a 613-byte JPEG claiming 16384x16384 decoded for 13 s (21 s in the fuzz build).
// So before stb decodes a file, its claim is held against what the file can hold.

enum class Format8 { Png, Jpeg, Bmp, Tga };

uint32_t bigEndian32(std::span<const uint8_t> bytes, size_t at) {
    return uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 |
           uint32_t(bytes[at + 2]) << 8 | uint32_t(bytes[at + 3]);
}

// A PNG's chunks, walked as stb walks them. Every chunk's data must lie inside the file:
// stb trusts the lengths (it grows its IDAT buffer to a claimed length before reading
// it, and a length of 2^31 or more turns negative in its skip, after which it parses the
// file from the wrong offsets: the 510-byte file's 2 GiB).
struct PngLayout {
    int64_t width = 0, height = 0;
    int bitDepth = 0, channels = 0;  // channels 0: IHDR missing or of an unknown colour type
    uint64_t idatBytes = 0;
};

PngLayout walkPngChunks(const fs::path& path, std::span<const uint8_t> bytes) {
    PngLayout png;
    size_t pos = 8;  // after the signature
    for (bool first = true; bytes.size() - pos >= 8; first = false) {
        const uint32_t length = bigEndian32(bytes, pos);
        const std::string type(reinterpret_cast<const char*>(bytes.data()) + pos + 4, 4);
        const size_t left = bytes.size() - pos - 8;
        if (length > left)
            throwCorrupt(path, "image",
                         fmt::format("PNG chunk '{}' at byte {} claims {} bytes, more than the "
                                     "{} left in the file",
                                     type, pos, length, left));
        if (first && type == "IHDR" && length == 13) {
            png.width = bigEndian32(bytes, pos + 8);
            png.height = bigEndian32(bytes, pos + 12);
            png.bitDepth = bytes[pos + 16];
            // Samples per pixel by colour type: grey, -, RGB, palette index, grey + alpha,
            // -, RGBA; 0 for a type stb refuses.
            constexpr int kChannels[7] = {1, 0, 3, 1, 2, 0, 4};
            const uint8_t colourType = bytes[pos + 17];
            png.channels = colourType < 7 ? kChannels[colourType] : 0;
        }
        if (type == "IDAT") png.idatBytes += length;
        if (type == "IEND") break;
        pos += 8 + size_t(length);
        if (bytes.size() - pos < 4) break;  // the last CRC is missing: stb does not read it
        pos += 4;
    }
    return png;
}

// Refuses a header that claims more pixels than the file can hold, from the densest
// encoding each format has that stb decodes: PNG's deflate packs at most 1032 bytes of
// pixel data into one byte (the same bound as the EXR check); a progressive JPEG needs at
// least one bit per 8x8 block of its DC scan (512 grey pixels per byte; 1024 allowed); an
// uncompressed BMP at least one bit per pixel (stb reads no RLE BMP); a run-length TGA two
// bytes per run of 128 pixels (128 allowed). Up to 2^20 pixels (or bytes) more are always
// allowed, so small images never hinge on the bound. stb also sizes a PNG's inflate
// buffer in an int, which a 16-bit RGBA image near the 2^28-texel limit overflows.
void checkClaimAgainstFile(const fs::path& path, std::span<const uint8_t> bytes, Format8 format,
                           int64_t width, int64_t height) {
    const int64_t fileBytes = int64_t(bytes.size());
    const int64_t slack = int64_t(1) << 20;
    auto refuse = [&](int64_t limitBytes, const char* ofWhat = "") {
        throwCorrupt(path, "image",
                     fmt::format("{}x{} pixels claimed, more than {} bytes{} can hold", width,
                                 height, limitBytes, ofWhat));
    };
    if (format != Format8::Png && (width <= 0 || height <= 0)) return;  // stb's to refuse
    switch (format) {
        case Format8::Png: {
            const PngLayout png = walkPngChunks(path, bytes);
            const bool depthKnown = png.bitDepth == 1 || png.bitDepth == 2 || png.bitDepth == 4 ||
                                    png.bitDepth == 8 || png.bitDepth == 16;
            if (png.channels == 0 || !depthKnown || png.width <= 0 || png.height <= 0 ||
                png.width > (1 << 24) || png.height > (1 << 24))
                return;  // stb refuses it
            const int64_t rowBytes = (png.width * png.bitDepth + 7) / 8 * png.channels;
            if (rowBytes * png.height + png.height > INT_MAX)
                throw Error("{}: PNG image of {}x{} at {} bits per channel is too large to decode",
                            path.string(), png.width, png.height, png.bitDepth);
            if (png.width * png.height * png.channels * png.bitDepth / 8 >
                int64_t(png.idatBytes) * 1032 + slack)
                refuse(int64_t(png.idatBytes), " of compressed pixel data");
            return;
        }
        case Format8::Jpeg:
            if (width * height > fileBytes * 1024 + slack) refuse(fileBytes);
            return;
        case Format8::Bmp:
            if (width * height > fileBytes * 8 + slack) refuse(fileBytes);
            return;
        case Format8::Tga:
            if (width * height > fileBytes * 128 + slack) refuse(fileBytes);
            return;
    }
}

}  // namespace

// ---- loading -------------------------------------------------------------------

Image8 loadImage8(const fs::path& path, int desiredChannels) {
    if (desiredChannels < 0 || desiredChannels > 4)
        throw Error("{}: cannot load an image as {} channels (0 to 4)", path.string(),
                    desiredChannels);
    const std::vector<uint8_t> bytes = base::readFileBytes(path);
    if (bytes.empty()) throw Error("{}: cannot decode image (the file is empty)", path.string());
    if (bytes.size() > size_t(INT_MAX)) throw Error("{}: image file is too large", path.string());

    // Only the formats dermis needs reach stb_image, recognised by their signatures
    // (TGA has none, so by its extension): its other decoders (PSD, PIC, GIF, PNM, HDR)
    // would be attack surface without a use.
    auto startsWith = [&](std::initializer_list<uint8_t> magic) {
        return bytes.size() >= magic.size() &&
               std::equal(magic.begin(), magic.end(), bytes.begin());
    };
    std::optional<Format8> format;
    if (startsWith({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}))
        format = Format8::Png;
    else if (startsWith({0xff, 0xd8, 0xff}))
        format = Format8::Jpeg;
    else if (startsWith({'B', 'M'}))
        format = Format8::Bmp;
    else if (base::lowerExtension(path) == ".tga")
        format = Format8::Tga;
    if (!format) {
        if (isExr(bytes) || isRadiance(bytes))
            throw Error("{}: is a linear HDR image; it loads with loadImageF", path.string());
        throw Error("{}: cannot decode image (not a PNG, JPEG, BMP or TGA file)", path.string());
    }
    // Reject absurd sizes from the header before stb allocates for them.
    int width = 0, height = 0, fileChannels = 0;
    // stb reports a top-down BMP's height as negative: compare magnitudes (a 77-byte BMP
    // claiming 19778 x -32836 passed as a negative product, then allocated 1.9 GB).
    if (stbi_info_from_memory(bytes.data(), int(bytes.size()), &width, &height, &fileChannels) &&
        std::abs(int64_t(width)) * std::abs(int64_t(height)) > (int64_t(1) << 28))
        throw Error("{}: image of {}x{} is too large", path.string(), std::abs(int64_t(width)),
                    std::abs(int64_t(height)));
    checkClaimAgainstFile(path, bytes, *format, std::abs(int64_t(width)),
                          std::abs(int64_t(height)));

    StbReader reader{bytes.data(), bytes.size()};
    std::unique_ptr<stbi_uc, StbFree> data(stbi_load_from_callbacks(
        &StbReader::kCallbacks, &reader, &width, &height, &fileChannels, desiredChannels));
    if (!data) throwCorrupt(path, "image", stbReason());
    if (reader.readPastEnd) throwCorrupt(path, "image", "the data ends early");
    if (width <= 0 || height <= 0) throw Error("{}: image has zero size", path.string());

    Image8 image;
    image.width = width;
    image.height = height;
    image.channels = desiredChannels ? desiredChannels : fileChannels;
    image.pixels.assign(data.get(), data.get() + image.expectedSize());
    return image;
}

// ---- writing -------------------------------------------------------------------

void writePng(const fs::path& path, const Image8& image) {
    checkImage(path, image.width, image.height, image.channels, image.pixels.size());
    std::vector<uint8_t> encoded;
    auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        const auto* bytes = static_cast<const uint8_t*>(data);
        out->insert(out->end(), bytes, bytes + size);
    };
    if (!stbi_write_png_to_func(append, &encoded, image.width, image.height, image.channels,
                                image.pixels.data(), image.width * image.channels))
        throw Error("{}: cannot write (PNG encoding failed)", path.string());
    base::writeFileAtomic(path, encoded);
}

}  // namespace dermis::io
