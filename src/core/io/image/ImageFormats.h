#pragma once
// Internal to dermis_io: what the image format files (StbImage.cpp, RadianceImage.cpp,
// ExrImage.cpp) and the dispatch in Image.cpp share: how each format is recognised and
// read, and the error texts and checks common to all of them. Not a public header.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "dermis/asset/Image.h"

namespace dermis::io::detail {

// ---- shared checks and messages (Image.cpp) ------------------------------------

// One printable line for a library's (possibly multi-line) message or a file's text.
std::string oneLine(std::string text);

// Throws Error "<path>: cannot decode <what> (truncated or corrupt: <reason>)".
[[noreturn]] void throwCorrupt(const std::filesystem::path& path, const char* what,
                               const std::string& reason);

// What every writer checks before encoding, throwing Error naming `path`: a positive size
// of at most 2^24 per side with a row of at most INT_MAX values, 1..maxChannels channels,
// and `size` (the number of values) equal to width x height x channels.
void checkImage(const std::filesystem::path& path, int width, int height, int channels, size_t size,
                size_t maxChannels = 4);

// ---- Radiance RGBE (RadianceImage.cpp) -----------------------------------------

// Starts with "#?RADIANCE" or "#?RGBE".
bool isRadiance(std::span<const uint8_t> bytes);
// The decoded image, 3 channels; `bytes` must pass isRadiance.
ImageF loadRadiance(const std::filesystem::path& path, std::span<const uint8_t> bytes);

// ---- OpenEXR (ExrImage.cpp) ----------------------------------------------------

// Starts with the OpenEXR magic number (20000630, little endian).
bool isExr(std::span<const uint8_t> bytes);
// The decoded image (channels as loadImageF describes); `bytes` must pass isExr.
ImageF loadExr(const std::filesystem::path& path, std::span<const uint8_t> bytes);

}  // namespace dermis::io::detail
