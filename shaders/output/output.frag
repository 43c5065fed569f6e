// Output (docs/architecture.md pass 5): exposure and an optional tone curve on the linear HDR
// image; the sRGB framebuffer encodes once on write (or, with render.gamma off, the
// value is written as is: the talk's "no gamma correction" comparison).
//
// OUTPUT_SAMPLES > 1 (render.msaa): the composite's samples are each exposed, tone mapped
// and clamped to what the 8-bit target can hold, and then averaged. The displayed pixel is
// the mean of what each sample would display, so a sample far brighter than white (a
// highlight narrower than the pixel) counts for its share of the pixel and no more; the
// box mean of the radiance (the EXR's, resolved separately) would paint the whole pixel
// white. On edges between values inside [0, 1] the two agree.
in vec2 vUv;
#include "common/limits.h"
#if OUTPUT_SAMPLES > 1
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2DMS uHdr;
#else
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2D uHdr;
#endif
uniform float uExposureScale;   // 2^exposure
uniform int uTonemap;           // 0 none, 1 Reinhard, 2 ACES (Narkowicz fit)
out vec4 outColor;

vec3 display(vec3 radiance) {
    vec3 c = radiance * uExposureScale;
    if (uTonemap == 1) c = c / (1.0 + c);
    else if (uTonemap == 2) c = (c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14);
    return clamp(c, 0.0, 1.0);
}

void main() {
#if OUTPUT_SAMPLES > 1
    const ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < OUTPUT_SAMPLES; ++i) sum += display(texelFetch(uHdr, p, i).rgb);
    outColor = vec4(sum / float(OUTPUT_SAMPLES), 1.0);
#else
    outColor = vec4(display(texture(uHdr, vUv).rgb), 1.0);
#endif
}
