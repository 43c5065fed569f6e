#pragma once
// CPU layout maths, part 3: the nearest covered texel of every texel, once per layout. The
// stretch pass uploads it for the seam dilation (seams = "dilate", technique §3.5) and the
// composite's fallback at chart borders; the interior split (InteriorSplit.h) runs it on
// the uncovered texels for the distance to the charts' edges.
#include <vector>

namespace dermis {

// Nearest covered texel for every texel of a coverage mask (exact Euclidean distance
// transform, Felzenszwalb & Huttenlocher 2012), as RGBA: uv of that texel's centre,
// b = 1 when it lies within `reachTexels`, a = the distance in texels. Row 0 = GL's bottom
// row. A texel with nothing covered in reach of its row's envelope stays (0, 0, 0, 0).
std::vector<float> computeNearestCovered(const std::vector<float>& coverage, int size,
                                         double reachTexels);

}  // namespace dermis
