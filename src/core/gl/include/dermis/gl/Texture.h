#pragma once
// A 2D or 2D-array texture with immutable storage (glTextureStorage*, DSA), labelled.
#include <glm/vec2.hpp>
#include <string_view>
#include <vector>

#include "dermis/gl/Object.h"

namespace dermis::gl {

struct TextureDesc {
    GLenum internalFormat = GL_RGBA8;
    int width = 1, height = 1;
    int layers = 0;  // 0: GL_TEXTURE_2D; ≥ 1: GL_TEXTURE_2D_ARRAY with that many layers
    int levels = 1;  // mip levels (1 = none)
    // > 1: a GL_TEXTURE_2D_MULTISAMPLE render target with this many samples per texel
    // (fixed sample locations; no layers, no mips, no sampler state: resolved by a blit).
    int samples = 1;
};

class Texture : public Object<detail::deleteTexture> {
public:
    Texture() = default;
    // Linear filtering (trilinear with mips), clamp to edge.
    Texture(const TextureDesc& desc, std::string_view label);
    // A 2D view of one layer of an array texture (glTextureView): its own name and
    // sampling state, the array's storage. Passes write and sample the views one layer at a
    // time (a framebuffer attachment and a sampled texture are then distinct objects, never
    // a feedback loop), while a later pass samples every layer through the array.
    static Texture layerView(const Texture& array, int layer, std::string_view label);
    int width() const { return mDesc.width; }
    int height() const { return mDesc.height; }
    GLenum format() const { return mDesc.internalFormat; }
    glm::ivec2 size() const { return {mDesc.width, mDesc.height}; }
    int layers() const { return mDesc.layers == 0 ? 1 : mDesc.layers; }
    bool isArray() const { return mDesc.layers > 0; }
    int samples() const { return mDesc.samples; }
    // Uploads level 0 (of one layer) from tightly packed rows (bottom row first, GL convention).
    void upload(GLenum format, GLenum type, const void* pixels, int layer = -1);
    void generateMipmaps();
    void setFilter(GLenum minFilter, GLenum magFilter);
    void setWrap(GLenum wrap);
    // Reads level 0 (or one layer) back as floats, `channels` per texel, bottom row first.
    std::vector<float> readFloat(int channels, int layer = -1) const;

private:
    Texture(GLuint id, const TextureDesc& desc) : Object(id), mDesc(desc) {}
    TextureDesc mDesc;
};

// Mip levels of a full chain for a w × h image.
int fullMipLevels(int width, int height);

}  // namespace dermis::gl
