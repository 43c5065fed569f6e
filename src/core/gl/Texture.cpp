#include "dermis/gl/Texture.h"

#include "dermis/base/Error.h"

namespace dermis::gl {

namespace {
GLuint createTexture(const TextureDesc& d) {
    DERMIS_ASSERT(d.width > 0 && d.height > 0 && d.levels > 0 && d.layers >= 0 && d.samples >= 1);
    GLuint id = 0;
    if (d.samples > 1) {
        DERMIS_ASSERT(d.layers == 0 && d.levels == 1);
        glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &id);
        glTextureStorage2DMultisample(id, d.samples, d.internalFormat, d.width, d.height, GL_TRUE);
        return id;
    }
    glCreateTextures(d.layers > 0 ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D, 1, &id);
    if (d.layers > 0)
        glTextureStorage3D(id, d.levels, d.internalFormat, d.width, d.height, d.layers);
    else
        glTextureStorage2D(id, d.levels, d.internalFormat, d.width, d.height);
    return id;
}
}  // namespace

Texture::Texture(const TextureDesc& desc, std::string_view label)
    : Object(createTexture(desc)), mDesc(desc) {
    setLabel(GL_TEXTURE, id(), label);
    if (desc.samples > 1) return;  // multisample textures have no sampler state
    setFilter(desc.levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE);
}

Texture Texture::layerView(const Texture& array, int layer, std::string_view label) {
    DERMIS_ASSERT(array.isArray() && layer >= 0 && layer < array.layers());
    // A view needs a name that was generated but never bound (glGenTextures, not
    // glCreateTextures): glTextureView gives it its target and storage.
    GLuint id = 0;
    glGenTextures(1, &id);
    glTextureView(id, GL_TEXTURE_2D, array.id(), array.format(), 0, array.mDesc.levels,
                  static_cast<GLuint>(layer), 1);
    TextureDesc desc = array.mDesc;
    desc.layers = 0;
    Texture view(id, desc);
    setLabel(GL_TEXTURE, view.id(), label);
    view.setFilter(desc.levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
    view.setWrap(GL_CLAMP_TO_EDGE);
    return view;
}

int fullMipLevels(int w, int h) {
    int levels = 1;
    while ((w | h) >> levels) ++levels;
    return levels;
}

void Texture::upload(GLenum format, GLenum type, const void* pixels, int layer) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (layer < 0)
        glTextureSubImage2D(id(), 0, 0, 0, width(), height(), format, type, pixels);
    else
        glTextureSubImage3D(id(), 0, 0, 0, layer, width(), height(), 1, format, type, pixels);
}

void Texture::generateMipmaps() {
    glGenerateTextureMipmap(id());
}

void Texture::setFilter(GLenum minFilter, GLenum magFilter) {
    glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
    glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
}

void Texture::setWrap(GLenum wrap) {
    glTextureParameteri(id(), GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
    glTextureParameteri(id(), GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
}

std::vector<float> Texture::readFloat(int channels, int layer) const {
    static constexpr GLenum kFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    DERMIS_ASSERT(channels >= 1 && channels <= 4);
    std::vector<float> out(static_cast<size_t>(width()) * height() * channels);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const GLsizei bytes = static_cast<GLsizei>(out.size() * sizeof(float));
    if (layer < 0)
        glGetTextureImage(id(), 0, kFormats[channels - 1], GL_FLOAT, bytes, out.data());
    else
        glGetTextureSubImage(id(), 0, 0, 0, layer, width(), height(), 1, kFormats[channels - 1],
                             GL_FLOAT, bytes, out.data());
    return out;
}

}  // namespace dermis::gl
