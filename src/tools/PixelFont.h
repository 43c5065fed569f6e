#pragma once
// A built-in 5×7 pixel font for the labels of the images dermis draws itself (the fit
// plot's PNG, the gallery's contact sheet), so they need nothing beyond io::writePng.
// Printable ASCII letters, digits and common punctuation; other characters draw a box.
#include <array>
#include <cstdint>
#include <string_view>

#include "dermis/io/image/ImageFile.h"

namespace dermis::tools {

// Rows of the glyph, top first: '#' = ink, '.' = background; 5 columns each.
const std::array<const char*, 7>& pixelGlyph(char c);

// Pixel width of `text` at `scale` (each glyph 5 columns + 1 of spacing, times scale).
constexpr int pixelTextWidth(std::string_view text, int scale) {
    return text.empty() ? 0 : int(text.size()) * 6 * scale - scale;
}

// Draws `text` with its top-left corner at (left, top), each font pixel a scale×scale
// block of `colour`; clipped to the image.
void drawPixelText(Image8& image, int left, int top, std::string_view text, int scale,
                   std::array<uint8_t, 3> colour);

}  // namespace dermis::tools
