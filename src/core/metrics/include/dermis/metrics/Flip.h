#pragma once
// FLIP, the difference evaluator for alternating images (Andersson, Nilsson, Akenine-Möller,
// Oskarsson, Åström, Fairchild, "FLIP: A Difference Evaluator for Alternating Images",
// HPG 2020), and its high-dynamic-range form (Andersson et al., "Visualizing Errors in
// Rendered High Dynamic Range Images", Eurographics 2021 short papers): a per-pixel error in
// [0, 1] that approximates what a viewer sees when flipping between a reference and a test
// image at a given viewing distance. Written from the papers; docs/compare.md lists each
// constant with the paper's equation.
#include <vector>

#include "dermis/asset/Image.h"

namespace dermis::metrics {

// How the images are seen: the papers' default is a 0.7 m wide, 3840-pixel monitor viewed
// from 0.7 m, 67.02 pixels per degree.
struct Viewing {
    double monitorDistanceM = 0.7;
    double monitorWidthM = 0.7;
    double monitorWidthPixels = 3840.0;
    double pixelsPerDegree() const;
};

struct FlipMap {
    int width = 0, height = 0;
    std::vector<float> error;  // width * height, row 0 = top, each in [0, 1]
    double mean = 0.0;
};

// LDR-FLIP of two images of the same size, each linear RGB in [0, 1] (3 or 4 channels;
// alpha is ignored; values outside [0, 1] are clamped). A PNG is decoded through the sRGB
// curve first (physics/Srgb.h). Throws dermis::Error on different sizes or channel counts.
FlipMap ldrFlip(const ImageF& reference, const ImageF& test, const Viewing& viewing = {});

// HDR-FLIP: LDR-FLIP at every exposure between the start and stop exposures the reference
// calls for (through the ACES tone curve), the per-pixel maximum. Inputs are linear
// radiance, any non-negative value (negatives and non-finite values are refused).
struct HdrFlipMap : FlipMap {
    double startExposure = 0.0, stopExposure = 0.0;  // in stops
    int exposures = 0;
};
HdrFlipMap hdrFlip(const ImageF& reference, const ImageF& test, const Viewing& viewing = {});

}  // namespace dermis::metrics
