// Output (docs/architecture.md pass 5): exposure and an optional tone curve on the linear HDR
// image; the sRGB framebuffer encodes once on write (or, with render.gamma off, the
// value is written as is: the talk's "no gamma correction" comparison).
in vec2 vUv;
#include "common/limits.h"
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2D uHdr;
uniform float uExposureScale;   // 2^exposure
uniform int uTonemap;           // 0 none, 1 Reinhard, 2 ACES (Narkowicz fit)
out vec4 outColor;
void main() {
    vec3 c = texture(uHdr, vUv).rgb * uExposureScale;
    if (uTonemap == 1) c = c / (1.0 + c);
    else if (uTonemap == 2) c = clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
    outColor = vec4(c, 1.0);
}
