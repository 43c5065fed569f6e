// OpenEXR images through tinyexr: the reader behind loadImageF (ImageFormats.h) and
// writeExr (Image.h), with the checks that keep a hostile file from tripping tinyexr.

// tinyexr is used through Debian's shared library (libtinyexr.so), which contains the
// implementation: this file only includes its declarations, so no TINYEXR_IMPLEMENTATION
// macro may be defined here.
#include <tinyexr.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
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
using detail::oneLine;
using detail::throwCorrupt;

namespace {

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

}  // namespace

namespace detail {

bool isExr(std::span<const uint8_t> bytes) {
    // OpenEXR magic number 20000630 (0x762f3101), little endian.
    return bytes.size() >= 4 && bytes[0] == 0x76 && bytes[1] == 0x2f && bytes[2] == 0x31 &&
           bytes[3] == 0x01;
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

}  // namespace detail

// ---- writing -------------------------------------------------------------------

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
    base::writeFileAtomic(path, std::span<const uint8_t>(memory, size));
}

}  // namespace dermis::io
