#pragma once
// The mean RGB of an RGBA float image: what the reference renderer's tests read.
#include <glm/vec3.hpp>

#include "dermis/asset/Image.h"

namespace dermis::test {

inline glm::dvec3 meanRgb(const ImageF& im) {
    glm::dvec3 s(0.0);
    const size_t pixels = size_t(im.width) * size_t(im.height);
    for (size_t i = 0; i < pixels; ++i)
        for (int c = 0; c < 3; ++c) s[c] += im.pixels[i * size_t(im.channels) + size_t(c)];
    return s / double(pixels);
}

}  // namespace dermis::test
