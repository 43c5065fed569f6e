#pragma once
// The classic full-reference image metrics, over two images of the same size and channel
// count (the first 3 channels; alpha is ignored). Values are taken as given: linear
// radiance for an EXR, the decoded [0, 1] values for a PNG (docs/compare.md says which
// space `dermis compare` hands each metric).
#include <cstdint>
#include <vector>

#include "dermis/asset/Image.h"

namespace dermis::metrics {

// Which pixels count: width × height, non-zero = in; empty = every pixel. For SSIM a window
// counts when its centre pixel is in.
using Mask = std::vector<uint8_t>;

// Relative mean squared error: mean over pixels and channels of
// (test − reference)² / (reference² + epsilon) (Rousselle et al. 2011, epsilon = 0.01).
double relativeMse(const ImageF& reference, const ImageF& test, double epsilon = 0.01,
                   const Mask& mask = {});

// Mean squared error and the PSNR against a peak value: 10·log10(peak² / MSE) dB, +∞ for
// identical images.
double meanSquaredError(const ImageF& reference, const ImageF& test, const Mask& mask = {});
double psnrDb(const ImageF& reference, const ImageF& test, double peak = 1.0,
              const Mask& mask = {});

// Relative L2: √(Σ (test − reference)²) / √(Σ reference²).
double relativeL2(const ImageF& reference, const ImageF& test, const Mask& mask = {});

// The mean structural similarity (Wang, Bovik, Sheikh, Simoncelli, IEEE TIP 2004) of the
// luma (Rec. 709 weights of the given values), an 11×11 Gaussian window of σ = 1.5,
// K1 = 0.01, K2 = 0.03, dynamic range `range`, over the windows wholly inside the image
// (the paper's MATLAB code, "valid"); 1 for identical images. Images smaller than 11×11
// are refused, and so is a mask that leaves no window.
double ssim(const ImageF& reference, const ImageF& test, double range = 1.0, const Mask& mask = {});

}  // namespace dermis::metrics
