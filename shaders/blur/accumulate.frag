// Starts the diffusion (technique §4.3, final combination): rgb = weight ⊙ level 0, and
// alpha = the chart coverage, so the composite's one bilinear fetch near a chart border
// returns Σ w_i c_i D_i and Σ w_i c_i with the same weights (the blur chain then adds
// weight ⊙ level k to rgb as it writes each level, blur/separable.frag; alpha stays).
in vec2 vUv;
#include "common/limits.h"
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2D uSource;
layout(binding = DERMIS_UNIT_BLUR_COVERAGE) uniform sampler2D uCoverage;
uniform vec3 uWeight;
out vec4 outColor;
void main() { outColor = vec4(uWeight * texture(uSource, vUv).rgb, texture(uCoverage, vUv).r); }
