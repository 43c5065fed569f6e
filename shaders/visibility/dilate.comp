// Texture-space culling, step 2: the marked tiles dilated by the blur chain's reach, so
// every texel a visible texel's diffusion gathers from is shaded and blurred too. A mark at
// tile s reaches the tiles within Chebyshev distance r(s) (UvTargets::tileReach, from the
// plan's passes and the local stretch, computed once per layout). Separable and exact for
// per-source radii: pass 0 keeps per tile 1 + the largest r of a mark in its row that reaches
// it along the row; pass 1 marks a tile needed when a tile of its column carries a radius
// that reaches it along the column. Pass 1 also counts the needed tiles the levels do not
// hold yet (tileComputed), and with uUnion keeps the computed ones needed. uExtra widens
// every radius (the guard band of a camera move's recomputation).
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, r8ui) uniform readonly uimage2D uIn;        // pass 0: marked; 1: row reach
layout(binding = 1, r8ui) uniform readonly uimage2D uReach;     // pass 0: r per tile
layout(binding = 2, r8ui) uniform writeonly uimage2D uOut;      // pass 0: row reach; 1: needed
layout(binding = 3, r8ui) uniform readonly uimage2D uComputed;  // pass 1
layout(std430, binding = 0) buffer CullCounter { uint missingTiles; };
uniform int uPass;
uniform int uTiles;
uniform int uMaxReach;
uniform int uUnion;
uniform int uExtra;

void main() {
    ivec2 t = ivec2(gl_GlobalInvocationID.xy);
    if (t.x >= uTiles || t.y >= uTiles) return;
    if (uPass == 0) {
        uint best = 0u;
        for (int d = -uMaxReach; d <= uMaxReach; ++d) {
            ivec2 s = ivec2(t.x + d, t.y);
            if (s.x < 0 || s.x >= uTiles || imageLoad(uIn, s).r == 0u) continue;
            uint r = imageLoad(uReach, s).r + uint(uExtra);
            if (uint(abs(d)) <= r) best = max(best, r + 1u);
        }
        imageStore(uOut, t, uvec4(best));
        return;
    }
    bool needed = false;
    for (int d = -uMaxReach; d <= uMaxReach && !needed; ++d) {
        ivec2 s = ivec2(t.x, t.y + d);
        if (s.y < 0 || s.y >= uTiles) continue;
        uint h = imageLoad(uIn, s).r;
        needed = h > 0u && uint(abs(d)) + 1u <= h;
    }
    bool computed = imageLoad(uComputed, t).r != 0u;
    if (needed && !computed) atomicAdd(missingTiles, 1u);
    imageStore(uOut, t, uvec4(needed || (uUnion != 0 && computed) ? 1u : 0u));
}
