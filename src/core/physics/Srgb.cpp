// The sRGB transfer curves and their 8-bit codes (Srgb.h).
#include "dermis/physics/Srgb.h"

#include <cmath>

namespace dermis::physics {

float srgbToLinear(float encoded) {
    // IEC 61966-2-1: linear segment below the knee 0.04045, power 2.4 above it.
    if (encoded <= 0.04045f) return encoded / 12.92f;
    return float(std::pow((double(encoded) + 0.055) / 1.055, 2.4));
}

float linearToSrgb(float linear) {
    // Inverse of srgbToLinear; the knee in linear terms is 0.0031308.
    if (linear <= 0.0031308f) return linear * 12.92f;
    return float(1.055 * std::pow(double(linear), 1.0 / 2.4) - 0.055);
}

uint8_t encodeSrgb8(float linear) {
    if (!(linear > 0.0f)) return 0;  // also NaN
    if (linear >= 1.0f) return 255;
    return uint8_t(std::lround(double(linearToSrgb(linear)) * 255.0));
}

float decodeSrgb8(uint8_t encoded) {
    return srgbToLinear(float(encoded) / 255.0f);
}

}  // namespace dermis::physics
