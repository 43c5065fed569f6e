#pragma once
// Images in and out of files: PNG, JPEG, BMP, TGA, Radiance and OpenEXR. The image
// structs and their pixel layout are in ImageData.h (included here); whole-file reading
// and writing in FileIo.h; the sRGB curves in Srgb.h.
//
// Errors: every loader and writer throws dermis::Error with one line that
// names the file and the problem ("face.png: cannot decode image (truncated or
// corrupt: bad zlib header)"). Writers are atomic: they write a temporary file in the
// destination folder and rename it over the destination, so a failed write never leaves
// a partial file where the output should be (README §Commands).
#include <filesystem>

#include "dermis/asset/Image.h"

namespace dermis::io {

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

}  // namespace dermis::io
