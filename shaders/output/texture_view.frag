// Shows a UV-space texture (irradiance, stretch, blur levels) over the whole frame,
// v = 0 at the top as in the material images.
in vec2 vUv;
#include "common/limits.h"
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2D uTexture;
uniform vec4 uScale;   // per-channel display scale (stretch is rescaled to be visible)
out vec4 outColor;
void main() {
    vec4 t = texture(uTexture, vec2(vUv.x, 1.0 - vUv.y)) * uScale;
    outColor = vec4(t.rgb, 1.0);
}
