#pragma once
// The figures dermis draws itself (the fit plot, the benchmark plots): a list of primitives
// in pixel coordinates, written as SVG (vector, text as text) or rasterised to PNG with the
// built-in 5×7 pixel font (PixelFont.h), so nothing beyond io::writePng is needed.
#include <cstdint>
#include <filesystem>
#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "dermis/asset/Image.h"

namespace dermis::tools::plot {

struct Rgb {
    uint8_t r, g, b;
};

struct Polyline {
    std::vector<glm::dvec2> points;  // pixels, y down
    Rgb colour;
    double widthPx;
    bool dashed;
};

struct Label {
    std::string text;  // ASCII
    double x, y;       // pixels; y is the vertical centre of the text
    int anchor;        // 0 left, 1 centre, 2 right
    int scale;         // 1 = 7 px tall glyphs
    Rgb colour;
};

struct Figure {
    int width = 1100, height = 470;
    std::vector<Polyline> lines;
    std::vector<Label> labels;
};

struct Panel {
    double x0, y0, x1, y1;          // pixel rectangle
    double xMin, xMax, yMin, yMax;  // data range
    double px(double x) const { return x0 + (x - xMin) / (xMax - xMin) * (x1 - x0); }
    double py(double y) const { return y1 - (y - yMin) / (yMax - yMin) * (y1 - y0); }
};

// A 1-2-5 step giving about `count` intervals over `span`.
double niceStep(double span, int count);
// "0" for (near) zero, else the shortest form of v ({:g}).
std::string tickText(double v);

// SVG document text.
std::string figureSvg(const Figure& f);
// 8-bit RGB image, row 0 at the top; antialiased lines, pixel-font labels.
Image8 figureImage(const Figure& f);
// By extension (.svg or .png, case-insensitive), atomically; throws dermis::Error naming
// `option` for another extension (e.g. "--plot must end in .png or .svg").
void writeFigure(const std::filesystem::path& path, const Figure& f, const std::string& option);

}  // namespace dermis::tools::plot
