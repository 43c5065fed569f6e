// The reference kernel as a compute shader (bench/BlurKernelBench.cpp): each work group
// blurs a run of BENCH_GROUP texels along one row (uRows = 1) or column (uRows = 0).
// The run and its halo are read into shared memory once, then every invocation takes its
// 7 taps from there, interpolating linearly between neighbours for the fractional spacing
// (what the fragment version's bilinear fetches do along the blur direction). Edges clamp.
#include "common/limits.h"
layout(local_size_x = BENCH_GROUP) in;
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2D uSource;
layout(binding = 0, rgba16f) uniform writeonly image2D uDestination;
uniform int uRows;              // 1: along rows (the U pass), 0: along columns (V)
uniform float uSpacingTexels;   // tap spacing, texels; BENCH_HALO ≥ 3·spacing + 1
uniform float uWeights[DERMIS_BLUR_TAPS];
shared vec4 sRun[BENCH_GROUP + 2 * BENCH_HALO];
void main() {
    ivec2 size = textureSize(uSource, 0);
    int along = uRows != 0 ? size.x : size.y;
    int first = int(gl_WorkGroupID.x) * BENCH_GROUP;  // first texel of the run
    int line = int(gl_WorkGroupID.y);                 // the row or column
    for (int k = int(gl_LocalInvocationID.x); k < BENCH_GROUP + 2 * BENCH_HALO; k += BENCH_GROUP) {
        int t = clamp(first - BENCH_HALO + k, 0, along - 1);
        sRun[k] = texelFetch(uSource, uRows != 0 ? ivec2(t, line) : ivec2(line, t), 0);
    }
    barrier();
    int i = int(gl_LocalInvocationID.x);
    if (first + i >= along) return;
    vec4 sum = vec4(0.0);
    for (int j = 0; j < DERMIS_BLUR_TAPS; ++j) {
        float x = float(i + BENCH_HALO) + float(j - DERMIS_BLUR_TAPS / 2) * uSpacingTexels;
        int x0 = int(floor(x));
        sum += uWeights[j] * mix(sRun[x0], sRun[x0 + 1], x - float(x0));
    }
    ivec2 texel = uRows != 0 ? ivec2(first + i, line) : ivec2(line, first + i);
    imageStore(uDestination, texel, sum);
}
