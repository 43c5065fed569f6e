// Seam dilation (technique §3.5 option 5): texels outside the charts take the value of the
// nearest covered texel within the widest kernel's reach (a nearest-texel map computed
// once per UV layout on the CPU); farther texels stay empty.
in vec2 vUv;
#include "common/limits.h"
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2D uSource;
layout(binding = DERMIS_UNIT_DILATE_NEAREST) uniform sampler2D uNearestUv;  // RG = uv of the nearest covered texel, B = 1 if within reach
layout(binding = DERMIS_UNIT_BLUR_COVERAGE) uniform sampler2D uCoverage;
out vec4 outColor;
void main() {
    if (texture(uCoverage, vUv).r > 0.5) {
        outColor = texture(uSource, vUv);
        return;
    }
    vec3 n = texture(uNearestUv, vUv).rgb;
    outColor = n.b > 0.5 ? textureLod(uSource, n.rg, 0.0) : vec4(0.0);
}
