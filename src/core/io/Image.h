#pragma once
// Images in and out of files, and the sRGB transfer curves.
//
// Pixel layout everywhere: row 0 is the TOP row of the image (what PNG, JPEG, Radiance
// and EXR store first, and what the glTF UV convention samples at v = 0), channels
// interleaved, no padding between rows. Textures are uploaded in this order.
//
// Errors: every loader and writer throws dermis::Error with one line that
// names the file and the problem ("face.png: cannot decode image (truncated or
// corrupt: bad zlib header)"). Writers are atomic: they write a temporary file in the
// destination folder and rename it over the destination, so a failed write never leaves
// a partial file where the output should be (README §Commands).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

namespace dermis::io {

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

// ---- loading -------------------------------------------------------------------

// PNG, JPEG, BMP and TGA through stb_image (recognised by signature; TGA, which has
// none, by its .tga extension). 16-bit PNGs are reduced to 8 bits. desiredChannels 0 keeps the
// file's channel count; 1..4 converts (stb's conversion: grey is replicated, a missing alpha is
// 255). Throws Error for a missing, empty, unreadable, truncated or corrupt file.
Image8 loadImage8(const std::filesystem::path& path, int desiredChannels = 0);

// Linear float images: Radiance RGBE (.hdr, "-Y H +X W" layout, flat or run-length
// encoded, 3 channels; decoded here, as stb_image hangs on some truncated files) and OpenEXR
// (.exr, via tinyexr: R G B → 3 channels, R G B A → 4, Y or a lone channel → 1,
// Y A → 2; half channels are widened to float). The format is detected from the
// file's contents, not its name. Throws Error for anything else, for a truncated or
// corrupt file, and for NaN or Inf pixels.
ImageF loadImageF(const std::filesystem::path& path);

// ---- writing (atomic) ----------------------------------------------------------

// PNG, 1..4 channels, exactly as given (no colour conversion).
void writePng(const std::filesystem::path& path, const Image8& image);

enum class ExrPixelType {
    Float,  // 32-bit: exact, for references and golden images
    Half,   // 16-bit: ~3 significant digits, half the size; range ±65504
};
// OpenEXR, ZIP-compressed, linear. 1 channel → "Y", 2 → "Y","A", 3 → "R","G","B",
// 4 → "R","G","B","A". Non-finite values are written as they are (they are data).
void writeExr(const std::filesystem::path& path, const ImageF& image,
              ExrPixelType pixelType = ExrPixelType::Float);

// Chooses the writer from the extension (case-insensitive): ".png" or ".exr".
// For an ImageF and ".png", the image is sRGB-encoded first (toSrgb8); an Image8 cannot
// be written as ".exr" (it holds encoded values, not linear ones). Other extensions
// throw Error naming the path.
void writeImage(const std::filesystem::path& path, const Image8& image);
void writeImage(const std::filesystem::path& path, const ImageF& linear);

// ---- files ---------------------------------------------------------------------

// Size limits on input files (docs/scene-format.md, "Limits"): scene files and `dermis
// fit` parameter files are text; meshes, glTF buffers and images are data.
constexpr uint64_t kMaxDocumentFileBytes = uint64_t(256) << 20;  // 256 MiB
constexpr uint64_t kMaxDataFileBytes = uint64_t(2) << 30;        // 2 GiB

// The whole file, which must be a regular file (symbolic links are followed) of at most
// `maxBytes`: a folder, a device such as /dev/zero, a FIFO or a socket is refused
// before anything is read. Throws Error ("<path>: file not found", "<path>: is a
// folder, not a file", "<path>: is not a regular file (a device, FIFO or socket)",
// "<path>: file is too large (N bytes; the limit is 256 MiB)", "<path>: cannot read (...)").
std::vector<uint8_t> readFileBytes(const std::filesystem::path& path,
                                   uint64_t maxBytes = kMaxDataFileBytes);

// Writes `bytes` to a temporary file beside `path` (".dermis-XXXXXX", so a name of up
// to NAME_MAX bytes stays legal), flushes it to disk, then renames it over `path`.
// On any failure the temporary is removed and Error names `path` and the reason.
// The destination folder must exist (it is not created). When `path` is a symbolic
// link, the file it points to is written: a regular file (or a missing one) is replaced
// atomically and the link kept; a non-regular target (a device such as /dev/full or
// /dev/null, a FIFO) is written directly, and a failed write (ENOSPC) is an Error.
void writeFileAtomic(const std::filesystem::path& path, std::span<const uint8_t> bytes);

// ---- checks and colour ---------------------------------------------------------

// Index (into pixels) of the first NaN or ±Inf value, or nullopt when all are finite.
std::optional<size_t> findNonFinite(const ImageF& image);

// The exact IEC 61966-2-1 sRGB curves on [0, 1] (values outside follow the same
// formulas: the linear segment below the knee, the power segment above it).
// srgbToLinear: c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4
// linearToSrgb: l <= 0.0031308 ? 12.92 l : 1.055 l^(1/2.4) - 0.055
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

// Linear [0, 1] → sRGB 8-bit code, rounded to nearest; clamps outside [0, 1], NaN → 0.
uint8_t encodeSrgb8(float linear);
// sRGB 8-bit code → linear value (exact curve; what an SRGB8 texture fetch returns).
float decodeSrgb8(uint8_t encoded);
// The 8-bit sRGB version of a linear float image, for PNG output: colour channels
// are sRGB-encoded (encodeSrgb8); alpha (channel 2 of 2, channel 4 of 4) is stored
// linearly, rounded and clamped, as PNG expects.
Image8 toSrgb8(const ImageF& linear);

}  // namespace dermis::io
