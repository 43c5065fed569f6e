// Texture-space culling, step 3: the stencil of the UV targets is 1 on the needed tiles
// (cleared to 0 first); every irradiance, dilation and blur draw of the frame then tests
// it, so the culled texels are rejected before their fragment shader runs.
#include "common/limits.h"
layout(binding = DERMIS_UNIT_SOURCE) uniform usampler2D uNeeded;
uniform int uTileTexels;
void main() {
    if (texelFetch(uNeeded, ivec2(gl_FragCoord.xy) / uTileTexels, 0).r == 0u) discard;
}
