// The benchmark's reference (bench/BlurKernelBench.cpp): one direction of a bare separable
// 7-tap Gaussian, fixed spacing, no stretch map, no coverage mask, one output. What the
// blur chain's kernel (blur/separable.frag) costs beyond this is its stretch fetch, mask
// taps and the accumulation second buffer.
in vec2 vUv;
#include "common/limits.h"
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2D uSource;
uniform vec2 uStepUv;  // tap spacing along the blur direction, uv
uniform float uWeights[DERMIS_BLUR_TAPS];
layout(location = 0) out vec4 outColor;
void main() {
    vec4 sum = vec4(0.0);
    for (int j = 0; j < DERMIS_BLUR_TAPS; ++j)
        sum += uWeights[j] * texture(uSource, vUv + float(j - DERMIS_BLUR_TAPS / 2) * uStepUv);
    outColor = sum;
}
