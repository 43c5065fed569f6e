#pragma once
// The `dermis fit --plot` figure: target and fitted profile per channel, as r·R(r)
// (technique §2.1: the radially weighted plot, whose area shows the total response) and as
// log10 R(r) (which shows the tails). Written as SVG (vector, text as text) or PNG
// (rasterised here with a built-in 5×7 pixel font, so nothing beyond io::writePng).
#include <filesystem>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "dermis/asset/Image.h"

namespace dermis::tools {

struct FitPlotData {
    std::string title;               // one line above the panels
    std::vector<double> radiiMm;     // ascending, from 0
    std::vector<glm::dvec3> target;  // R(r) per channel, mm⁻²
    std::vector<glm::dvec3> fit;     // the Gaussian sum at the same radii
};

// SVG document text.
std::string fitPlotSvg(const FitPlotData& data);
// 8-bit RGB image, row 0 at the top.
Image8 fitPlotImage(const FitPlotData& data);
// Chooses by extension (.svg or .png, case-insensitive) and writes atomically; throws
// dermis::Error for another extension or a failed write.
void writeFitPlot(const std::filesystem::path& path, const FitPlotData& data);

}  // namespace dermis::tools
