#include "core/io/Image.h"

// stb_image, stb_image_write and tinyexr are used through their Debian shared
// libraries (libstb.so, libtinyexr.so), which contain the implementations: this file
// only includes their declarations, so no *_IMPLEMENTATION macro may be defined here.
#include <fcntl.h>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <sys/stat.h>
#include <tinyexr.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "core/io/MessageText.h"
#include "core/physics/Error.h"

namespace dermis::io {
namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// One printable line for a library's (possibly multi-line) message or a file's text.
std::string oneLine(std::string text) {
    if (text.size() > 300) text = text.substr(0, 297) + "...";
    for (char& c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n' || c == '\r' || c == '\t')
            c = ' ';
        else if (u < 0x20 || u > 0x7e)
            c = '?';
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text.empty() ? std::string("no reason given") : text;
}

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

[[noreturn]] void throwCorrupt(const fs::path& path, const char* what, const std::string& reason) {
    throw Error("{}: cannot decode {} (truncated or corrupt: {})", path.string(), what,
                oneLine(reason));
}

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

bool isExr(std::span<const uint8_t> bytes) {
    // OpenEXR magic number 20000630 (0x762f3101), little endian.
    return bytes.size() >= 4 && bytes[0] == 0x76 && bytes[1] == 0x2f && bytes[2] == 0x31 &&
           bytes[3] == 0x01;
}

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

// ---- tinyexr -------------------------------------------------------------------

struct ExrErrorMessage {
    const char* message = nullptr;
    ~ExrErrorMessage() {
        if (message) FreeEXRErrorMessage(message);
    }
    std::string text(int code) const {
        return message ? std::string(message) : fmt::format("tinyexr error {}", code);
    }
};

// Debian's libtinyexr is built with assertions, and ParseEXRHeaderFromMemory asserts (aborts
// the process) when the "type" attribute is not one it knows or disagrees with the tiled flag,
// or when a tiled image's "tiles" attribute is not 9 bytes long.
// Fuzzing found it; so the attributes are walked here first, as tinyexr's ReadAttribute walks
// them, and such a "type" is an Error. A walk that fails is left to tinyexr, which fails too.
void checkExrTypeAttribute(const fs::path& path, std::span<const uint8_t> bytes,
                           const EXRVersion& version) {
    size_t pos = 8;  // magic and version
    bool hasTiles = false;
    std::string type;
    for (int n = 0; n < TINYEXR_MAX_HEADER_ATTRIBUTES && pos < bytes.size() && bytes[pos]; ++n) {
        auto cString = [&](std::string& out) {
            const auto* start = reinterpret_cast<const char*>(bytes.data() + pos);
            const size_t len = strnlen(start, bytes.size() - pos);
            if (len == bytes.size() - pos) return false;
            out.assign(start, len);
            pos += len + 1;
            return true;
        };
        std::string name, attrType;
        if (!cString(name) || !cString(attrType) || bytes.size() - pos < 4) break;
        uint32_t len = 0;
        std::memcpy(&len, bytes.data() + pos, 4);  // little endian, as tinyexr assumes here
        pos += 4;
        if (bytes.size() - pos < len) break;
        if (name == "tiles") hasTiles = true;
        // tinyexr asserts a tile description of 9 bytes, too (fuzzing found that also).
        if (name == "tiles" && version.tiled && len != 9)
            throwCorrupt(path, "EXR image", fmt::format("a tiles attribute of {} bytes", len));
        if (name == "type" && len > 0 && bytes[pos] != 0)
            type = oneLine(
                std::string(reinterpret_cast<const char*>(bytes.data() + pos),
                            strnlen(reinterpret_cast<const char*>(bytes.data() + pos), len)));
        pos += len;
    }
    const bool tiled = version.tiled && hasTiles;
    if (!type.empty() && type != (tiled ? "tiledimage" : "scanlineimage"))
        throwCorrupt(path, "EXR image",
                     fmt::format("type '{}' in a {} image", type, tiled ? "tiled" : "scanline"));
}

ImageF loadExr(const fs::path& path, std::span<const uint8_t> bytes) {
    EXRVersion version;
    int ret = ParseEXRVersionFromMemory(&version, bytes.data(), bytes.size());
    if (ret != TINYEXR_SUCCESS) throwCorrupt(path, "EXR image", "bad version header");
    if (version.multipart || version.non_image)
        throw Error("{}: multi-part and deep OpenEXR files are not supported", path.string());
    checkExrTypeAttribute(path, bytes, version);

    EXRHeader header;
    InitEXRHeader(&header);
    ExrErrorMessage err;
    ret = ParseEXRHeaderFromMemory(&header, &version, bytes.data(), bytes.size(), &err.message);
    // FreeEXRHeader releases whatever the parser allocated, on success or failure.
    std::unique_ptr<EXRHeader, void (*)(EXRHeader*)> headerGuard(
        &header, [](EXRHeader* h) { FreeEXRHeader(h); });
    if (ret != TINYEXR_SUCCESS) throwCorrupt(path, "EXR image", err.text(ret));
    // Reject absurd sizes from the header before tinyexr allocates for them (the same
    // 2^28-texel limit as the other formats).
    {
        const int64_t w = int64_t(header.data_window.max_x) - header.data_window.min_x + 1;
        const int64_t h = int64_t(header.data_window.max_y) - header.data_window.min_y + 1;
        if (w > 0 && h > 0 && w * h > (int64_t(1) << 28))
            throw Error("{}: EXR image of {}x{} is too large", path.string(), w, h);
        // Nor more pixel data than the file can hold: no compression tinyexr reads packs
        // more than ~1032:1 (deflate's limit; RLE 64:1, PIZ less than deflate), so a file
        // claiming more is corrupt. Fuzzing found a 457-byte file claiming 5243003x3
        // RGBA pixels, which tinyexr "decoded" for seconds into hundreds of MB.
        int64_t bytesPerPixel = 0;
        for (int c = 0; c < header.num_channels; ++c)
            bytesPerPixel += header.pixel_types[c] == TINYEXR_PIXELTYPE_HALF ? 2 : 4;
        if (w > 0 && h > 0 &&
            w * h * bytesPerPixel > int64_t(bytes.size()) * 1100 + (int64_t(1) << 20))
            throwCorrupt(path, "EXR image",
                         fmt::format("{}x{} pixels claimed, more than {} bytes can hold", w, h,
                                     bytes.size()));
    }

    for (int c = 0; c < header.num_channels; ++c)
        if (header.pixel_types[c] == TINYEXR_PIXELTYPE_HALF)
            header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;

    EXRImage image;
    InitEXRImage(&image);
    // tinyexr sets num_channels only on success, but frees by it when a scanline image
    // fails to decode: preset, so that failure frees the channel planes, not just their
    // array (tinyexr reads the field nowhere else).
    image.num_channels = header.num_channels;
    ret = LoadEXRImageFromMemory(&image, &header, bytes.data(), bytes.size(), &err.message);
    // On failure tinyexr has already freed what it allocated (without clearing the
    // pointers), so the image is freed here only after a successful load.
    if (ret != TINYEXR_SUCCESS) throwCorrupt(path, "EXR image", err.text(ret));
    std::unique_ptr<EXRImage, void (*)(EXRImage*)> imageGuard(&image,
                                                              [](EXRImage* i) { FreeEXRImage(i); });
    if (image.width <= 0 || image.height <= 0)
        throw Error("{}: EXR image has zero size", path.string());

    auto find = [&](const char* name) {
        for (int c = 0; c < header.num_channels; ++c)
            if (std::strcmp(header.channels[c].name, name) == 0) return c;
        return -1;
    };
    const int r = find("R"), g = find("G"), b = find("B"), a = find("A"), y = find("Y");
    std::vector<int> sources;  // EXR channel index of each output channel
    if (r >= 0 && g >= 0 && b >= 0) {
        sources = {r, g, b};
        if (a >= 0) sources.push_back(a);
    } else if (y >= 0) {
        sources = {y};
        if (a >= 0) sources.push_back(a);
    } else if (header.num_channels == 1) {
        sources = {0};
    } else {
        std::string names;
        for (int c = 0; c < header.num_channels; ++c)
            names += (c ? "," : "") + std::string(header.channels[c].name);
        throw Error("{}: EXR image has no R,G,B or Y channels (it has {})", path.string(),
                    oneLine(names));
    }

    ImageF out;
    out.width = image.width;
    out.height = image.height;
    out.channels = int(sources.size());
    out.pixels.assign(out.expectedSize(), 0.0f);

    // requested_pixel_types is what the loaded planes hold: FLOAT, or UINT for uint channels.
    auto sample = [&](unsigned char* const* planes, int channel, size_t index) -> float {
        if (header.requested_pixel_types[channel] == TINYEXR_PIXELTYPE_UINT)
            return float(reinterpret_cast<const uint32_t*>(planes[channel])[index]);
        return reinterpret_cast<const float*>(planes[channel])[index];
    };
    const size_t nc = sources.size();
    if (header.tiled) {
        if (!image.tiles || header.tile_size_x <= 0 || header.tile_size_y <= 0)
            throwCorrupt(path, "EXR image", "tiled image without tiles");
        for (int t = 0; t < image.num_tiles; ++t) {
            const EXRTile& tile = image.tiles[t];
            if (!tile.images) continue;
            for (int j = 0; j < tile.height && j < header.tile_size_y; ++j) {
                const int64_t row = int64_t(tile.offset_y) * header.tile_size_y + j;
                if (row < 0 || row >= image.height) continue;
                for (int i = 0; i < tile.width && i < header.tile_size_x; ++i) {
                    const int64_t col = int64_t(tile.offset_x) * header.tile_size_x + i;
                    if (col < 0 || col >= image.width) continue;
                    const size_t src = size_t(j) * size_t(header.tile_size_x) + size_t(i);
                    const size_t dst = (size_t(row) * size_t(image.width) + size_t(col)) * nc;
                    for (size_t c = 0; c < nc; ++c)
                        out.pixels[dst + c] = sample(tile.images, sources[c], src);
                }
            }
        }
    } else {
        if (!image.images) throwCorrupt(path, "EXR image", "no pixel data");
        const size_t count = size_t(image.width) * size_t(image.height);
        for (size_t p = 0; p < count; ++p)
            for (size_t c = 0; c < nc; ++c)
                out.pixels[p * nc + c] = sample(image.images, sources[c], p);
    }
    return out;
}

void checkImage(const fs::path& path, int width, int height, int channels, size_t size,
                size_t maxChannels = 4) {
    if (width <= 0 || height <= 0)
        throw Error("{}: cannot write an image of size {}x{}", path.string(), width, height);
    if (channels < 1 || size_t(channels) > maxChannels)
        throw Error("{}: cannot write an image with {} channels (1 to 4)", path.string(), channels);
    if (width > (1 << 24) || height > (1 << 24) || int64_t(width) * channels > INT_MAX)
        throw Error("{}: image of {}x{} is too large to write", path.string(), width, height);
    const size_t expected = size_t(width) * size_t(height) * size_t(channels);
    if (size != expected)
        throw Error("{}: image holds {} values but {}x{}x{} needs {}", path.string(), size, width,
                    height, channels, expected);
}

}  // namespace

// ---- files ---------------------------------------------------------------------

namespace {

// "256 MiB", "2 GiB", or bytes.
std::string sizeText(uint64_t bytes) {
    if (bytes >= (uint64_t(1) << 30) && bytes % (uint64_t(1) << 30) == 0)
        return fmt::format("{} GiB", bytes >> 30);
    if (bytes >= (uint64_t(1) << 20) && bytes % (uint64_t(1) << 20) == 0)
        return fmt::format("{} MiB", bytes >> 20);
    return fmt::format("{} bytes", bytes);
}

// Closes a descriptor once; close() reports the last write error on some file systems,
// so the writer calls it explicitly and checks it.
struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
    int release() { return std::exchange(fd, -1); }
};

// write() until all bytes are out; false with errno set on failure.
bool writeAll(int fd, std::span<const uint8_t> bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        if (n == 0) {
            errno = EIO;
            return false;
        }
        done += size_t(n);
    }
    return true;
}

// The file `path` names after following symbolic links (a dangling link: the file it
// would create). Relative link targets are relative to the link's folder.
fs::path followLinks(const fs::path& path, const std::string& name) {
    fs::path target = path;
    for (int hops = 0;; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(target, ec))) return target;
        if (hops == 40) throw Error("{}: cannot write (too many levels of symbolic links)", name);
        const fs::path link = fs::read_symlink(target, ec);
        if (ec) throw Error("{}: cannot write ({})", name, ec.message());
        target = link.is_absolute() ? link : target.parent_path() / link;
    }
}

}  // namespace

std::vector<uint8_t> readFileBytes(const fs::path& path, uint64_t maxBytes) {
    const std::string name = displayPath(path);
    // O_NONBLOCK: a FIFO must not block the open; it is refused below like a device.
    Fd file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK)};
    if (file.fd < 0) {
        if (errno == ENOENT || errno == ENOTDIR) throw Error("{}: file not found", name);
        throw Error("{}: cannot open ({})", name, std::strerror(errno));
    }
    struct stat st {};
    if (::fstat(file.fd, &st) != 0) throw Error("{}: cannot read ({})", name, std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw Error("{}: is a folder, not a file", name);
    if (!S_ISREG(st.st_mode))
        throw Error("{}: is not a regular file (a device, FIFO or socket)", name);
    auto tooLarge = [&](uint64_t size) {
        return Error("{}: file is too large ({} bytes; the limit is {})", name, size,
                     sizeText(maxBytes));
    };
    if (uint64_t(st.st_size) > maxBytes) throw tooLarge(uint64_t(st.st_size));

    std::vector<uint8_t> bytes;
    bytes.reserve(size_t(st.st_size));
    uint8_t buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error("{}: cannot read ({})", name, std::strerror(errno));
        }
        if (n == 0) break;
        // A file that grows while it is read (or a /proc file, which reports size 0).
        if (bytes.size() + size_t(n) > maxBytes) throw tooLarge(bytes.size() + size_t(n));
        bytes.insert(bytes.end(), buffer, buffer + n);
    }
    return bytes;
}

void writeFileAtomic(const fs::path& path, std::span<const uint8_t> bytes) {
    const std::string name = displayPath(path);
    auto fail = [&](const std::string& reason) {
        throw Error("{}: cannot write ({})", name, reason);
    };
    // Through a symbolic link to what it names, so the link is kept.
    const fs::path target = followLinks(path, name);
    std::error_code ec;
    const fs::file_status targetStatus = fs::status(target, ec);
    if (fs::is_directory(targetStatus)) fail("it is a folder");

    if (fs::exists(targetStatus) && !fs::is_regular_file(targetStatus)) {
        // A device or FIFO cannot be replaced by a rename; write to it directly.
        Fd file{::open(target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY)};
        if (file.fd < 0) fail(std::strerror(errno));
        if (!writeAll(file.fd, bytes)) fail(std::strerror(errno));
        // Devices and FIFOs need not support fsync (EINVAL, ENOTSUP).
        if (::fsync(file.fd) != 0 && errno != EINVAL && errno != ENOTSUP && errno != EROFS)
            fail(std::strerror(errno));
        if (::close(file.release()) != 0) fail(std::strerror(errno));
        return;
    }

    // The temporary lives in the destination folder so the rename stays on one file
    // system and is atomic; mkstemp keeps concurrent writers apart, and its short name
    // keeps a destination name of up to NAME_MAX bytes legal.
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string temp = (folder / ".dermis-XXXXXX").string();
    Fd file{::mkstemp(temp.data())};
    if (file.fd < 0) fail(std::strerror(errno));
    auto failTemp = [&](int error) {
        if (file.fd >= 0) ::close(file.release());
        ::unlink(temp.c_str());
        fail(std::strerror(error));
    };
    // mkstemp creates the file 0600; an output gets the usual 0666 & ~umask, or the mode
    // of the file it replaces.
    mode_t mode = 0;
    if (fs::is_regular_file(targetStatus)) {
        struct stat st {};
        mode = ::stat(target.c_str(), &st) == 0 ? st.st_mode & 07777 : 0644;
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    if (::fchmod(file.fd, mode) != 0) failTemp(errno);
    if (!writeAll(file.fd, bytes)) failTemp(errno);
    if (::fsync(file.fd) != 0) failTemp(errno);
    if (::close(file.release()) != 0) failTemp(errno);
    if (::rename(temp.c_str(), target.c_str()) != 0) failTemp(errno);
}

// ---- loading -------------------------------------------------------------------

Image8 loadImage8(const fs::path& path, int desiredChannels) {
    if (desiredChannels < 0 || desiredChannels > 4)
        throw Error("{}: cannot load an image as {} channels (0 to 4)", path.string(),
                    desiredChannels);
    const std::vector<uint8_t> bytes = readFileBytes(path);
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
    else if (lowerExtension(path) == ".tga")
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

ImageF loadImageF(const fs::path& path) {
    const std::vector<uint8_t> bytes = readFileBytes(path);
    if (bytes.empty()) throw Error("{}: cannot decode image (the file is empty)", path.string());
    if (bytes.size() > size_t(INT_MAX)) throw Error("{}: image file is too large", path.string());

    ImageF image;
    if (isExr(bytes)) {
        image = loadExr(path, bytes);
    } else if (isRadiance(bytes)) {
        image = loadRadiance(path, bytes);
    } else {
        throw Error(
            "{}: not a linear HDR image (expected Radiance .hdr or OpenEXR .exr; "
            "8-bit images load with loadImage8)",
            path.string());
    }
    if (const auto bad = findNonFinite(image)) {
        const size_t pixel = *bad / size_t(image.channels);
        throw Error("{}: image has a NaN or Inf value at pixel ({}, {}) channel {}", path.string(),
                    pixel % size_t(image.width), pixel / size_t(image.width),
                    *bad % size_t(image.channels));
    }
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
    writeFileAtomic(path, encoded);
}

void writeExr(const fs::path& path, const ImageF& image, ExrPixelType pixelType) {
    checkImage(path, image.width, image.height, image.channels, image.pixels.size());

    // Channel names by count; written in alphabetical order, which is what OpenEXR's own
    // writer produces and some readers assume.
    static const std::vector<std::vector<const char*>> kNames = {
        {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    const auto& names = kNames[size_t(image.channels - 1)];
    std::vector<int> order(names.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
    std::sort(order.begin(), order.end(),
              [&](int l, int r) { return std::strcmp(names[size_t(l)], names[size_t(r)]) < 0; });

    const size_t count = size_t(image.width) * size_t(image.height);
    const size_t nc = size_t(image.channels);
    std::vector<std::vector<float>> planes(nc, std::vector<float>(count));
    std::vector<unsigned char*> planePtrs(nc);
    std::vector<EXRChannelInfo> channelInfos(nc);
    std::vector<int> inputTypes(nc, TINYEXR_PIXELTYPE_FLOAT);
    std::vector<int> storedTypes(
        nc, pixelType == ExrPixelType::Half ? TINYEXR_PIXELTYPE_HALF : TINYEXR_PIXELTYPE_FLOAT);
    for (size_t k = 0; k < nc; ++k) {
        const size_t source = size_t(order[k]);
        for (size_t p = 0; p < count; ++p) planes[k][p] = image.pixels[p * nc + source];
        planePtrs[k] = reinterpret_cast<unsigned char*>(planes[k].data());
        std::memset(&channelInfos[k], 0, sizeof(EXRChannelInfo));
        std::strncpy(channelInfos[k].name, names[source], sizeof(channelInfos[k].name) - 1);
    }

    EXRHeader header;
    InitEXRHeader(&header);
    header.num_channels = int(nc);
    header.channels = channelInfos.data();
    header.pixel_types = inputTypes.data();
    header.requested_pixel_types = storedTypes.data();
    header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;

    EXRImage exrImage;
    InitEXRImage(&exrImage);
    exrImage.num_channels = int(nc);
    exrImage.images = planePtrs.data();
    exrImage.width = image.width;
    exrImage.height = image.height;

    unsigned char* memory = nullptr;
    ExrErrorMessage err;
    const size_t size = SaveEXRImageToMemory(&exrImage, &header, &memory, &err.message);
    std::unique_ptr<unsigned char, void (*)(void*)> memoryGuard(memory, &std::free);
    if (size == 0 || !memory)
        throw Error("{}: cannot write (EXR encoding failed: {})", path.string(),
                    oneLine(err.text(0)));
    writeFileAtomic(path, std::span<const uint8_t>(memory, size));
}

void writeImage(const fs::path& path, const Image8& image) {
    const std::string ext = lowerExtension(path);
    if (ext == ".png") return writePng(path, image);
    if (ext == ".exr")
        throw Error("{}: an 8-bit image cannot be written as EXR (EXR holds linear floats)",
                    path.string());
    throw Error("{}: unsupported image format '{}' (expected .png)", path.string(), ext);
}

void writeImage(const fs::path& path, const ImageF& linear) {
    const std::string ext = lowerExtension(path);
    if (ext == ".exr") return writeExr(path, linear);
    if (ext == ".png") {
        checkImage(path, linear.width, linear.height, linear.channels, linear.pixels.size());
        return writePng(path, toSrgb8(linear));
    }
    throw Error("{}: unsupported image format '{}' (expected .png or .exr)", path.string(), ext);
}

// ---- checks and colour ---------------------------------------------------------

std::optional<size_t> findNonFinite(const ImageF& image) {
    for (size_t i = 0; i < image.pixels.size(); ++i)
        if (!std::isfinite(image.pixels[i])) return i;
    return std::nullopt;
}

float srgbToLinear(float encoded) {
    // IEC 61966-2-1: linear segment below the knee 0.04045, power 2.4 above it.
    if (encoded <= 0.04045f) return encoded / 12.92f;
    return float(std::pow((double(encoded) + 0.055) / 1.055, 2.4));
}

float linearToSrgb(float linear) {
    // Inverse of srgbToLinear; the knee in linear terms is 0.0031308.
    if (linear <= 0.0031308f) return linear * 12.92f;
    return float(1.055 * std::pow(double(linear), 1.0 / 2.4) - 0.055);
}

uint8_t encodeSrgb8(float linear) {
    if (!(linear > 0.0f)) return 0;  // also NaN
    if (linear >= 1.0f) return 255;
    return uint8_t(std::lround(double(linearToSrgb(linear)) * 255.0));
}

float decodeSrgb8(uint8_t encoded) {
    return srgbToLinear(float(encoded) / 255.0f);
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
            out.pixels.push_back(encodeSrgb8(v));
        }
    }
    return out;
}

}  // namespace dermis::io
