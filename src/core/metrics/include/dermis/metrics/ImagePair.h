#pragma once
// The one rule every metric applies to its two images before it reads a pixel.
#include "dermis/asset/Image.h"

namespace dermis::metrics {

// Throws a one-line error starting with `what` when the two images differ in size or
// channel count, are empty, or have fewer than `minChannels` channels.
void checkPair(const ImageF& reference, const ImageF& test, const char* what, int minChannels = 1);

}  // namespace dermis::metrics
