// loadImageF's choice of format from a file's contents and writeImage's from a path's
// extension (Image.h), and the checks and error texts the format files share
// (ImageFormats.h). The formats themselves: StbImage.cpp, RadianceImage.cpp, ExrImage.cpp.
#include "dermis/io/image/ImageFile.h"

#include <climits>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "image/ImageFormats.h"

namespace dermis::io {
namespace fs = std::filesystem;

namespace detail {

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

[[noreturn]] void throwCorrupt(const fs::path& path, const char* what, const std::string& reason) {
    throw Error("{}: cannot decode {} (truncated or corrupt: {})", path.string(), what,
                oneLine(reason));
}

void checkImage(const fs::path& path, int width, int height, int channels, size_t size,
                size_t maxChannels) {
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

}  // namespace detail

using detail::checkImage;
using detail::isExr;
using detail::isRadiance;
using detail::loadExr;
using detail::loadRadiance;

// ---- loading -------------------------------------------------------------------

ImageF loadImageF(const fs::path& path) {
    const std::vector<uint8_t> bytes = base::readFileBytes(path);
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
    if (const auto bad = asset::findNonFinite(image)) {
        const size_t pixel = *bad / size_t(image.channels);
        throw Error("{}: image has a NaN or Inf value at pixel ({}, {}) channel {}", path.string(),
                    pixel % size_t(image.width), pixel / size_t(image.width),
                    *bad % size_t(image.channels));
    }
    return image;
}

// ---- writing -------------------------------------------------------------------

void writeImage(const fs::path& path, const Image8& image) {
    const std::string ext = base::lowerExtension(path);
    if (ext == ".png") return writePng(path, image);
    if (ext == ".exr")
        throw Error("{}: an 8-bit image cannot be written as EXR (EXR holds linear floats)",
                    path.string());
    throw Error("{}: unsupported image format '{}' (expected .png)", path.string(), ext);
}

void writeImage(const fs::path& path, const ImageF& linear) {
    const std::string ext = base::lowerExtension(path);
    if (ext == ".exr") return writeExr(path, linear);
    if (ext == ".png") {
        checkImage(path, linear.width, linear.height, linear.channels, linear.pixels.size());
        return writePng(path, asset::toSrgb8(linear));
    }
    throw Error("{}: unsupported image format '{}' (expected .png or .exr)", path.string(), ext);
}

}  // namespace dermis::io
