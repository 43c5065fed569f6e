#include "core/render/Targets.h"

#include <algorithm>
#include <string>

#include "core/physics/Error.h"

namespace dermis {

void checkTextureSize(int size, const char* what) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (size < 1 || size > maxSize)
        throw Error("{}: {} is outside this OpenGL implementation's texture size range [1, {}]",
                    what, size, maxSize);
}

uint64_t UvTargets::bytesFor(int size, int levelCount, bool dilate) {
    // coverage R8, nearest RGBA16F, stretch RG16F × (levels + scratch), irradiance
    // RGBA16F × (levels + scratch + diffusion [+ raw]).
    const uint64_t texels = uint64_t(size) * uint64_t(size);
    const uint64_t perTexel =
        1 + 8 + 4 * (uint64_t(levelCount) + 1) + 8 * (uint64_t(levelCount) + 2 + (dilate ? 1 : 0));
    return texels * perTexel;
}

namespace {
uint64_t nextGeneration() {
    static uint64_t counter = 0;
    return ++counter;
}
}  // namespace

void UvTargets::allocate(int size, const UvPlan& p, bool dilate) {
    checkTextureSize(size, "render.irradiance_size");
    generation = nextGeneration();
    sizeTexels = size;
    plan = p;
    const int levels = p.levelCount();
    auto texture = [size](GLenum format, const std::string& label) {
        return gl::Texture({.internalFormat = format, .width = size, .height = size}, label);
    };
    coverage = texture(GL_R8, "uv coverage");
    nearestCovered = texture(GL_RGBA16F, "uv nearest covered");
    nearestCovered.setFilter(GL_NEAREST, GL_NEAREST);
    stretch.clear();
    irradiance.clear();
    irradianceLevels =
        gl::Texture({.internalFormat = GL_RGBA16F, .width = size, .height = size, .layers = levels},
                    "irradiance levels");
    for (int i = 0; i < levels; ++i) {
        stretch.push_back(texture(GL_RG16F, "stretch " + std::to_string(i)));
        irradiance.push_back(
            gl::Texture::layerView(irradianceLevels, i, "irradiance " + std::to_string(i)));
    }
    stretchScratch = texture(GL_RG16F, "stretch scratch");
    scratch = texture(GL_RGBA16F, "blur scratch");
    diffusion = texture(GL_RGBA16F, "diffusion");
    irradianceRaw = dilate ? texture(GL_RGBA16F, "irradiance raw") : gl::Texture{};

    stretchAndCoverageFb =
        gl::Framebuffer({{GL_COLOR_ATTACHMENT0, dilate ? &stretchScratch : &stretch[0]},
                         {GL_COLOR_ATTACHMENT1, &coverage}},
                        "stretch + coverage");
    stretchFb.clear();
    irradianceFb.clear();
    irradianceAndDiffusionFb.clear();
    for (int i = 0; i < levels; ++i) {
        const std::string n = std::to_string(i);
        stretchFb.emplace_back(
            std::initializer_list<gl::Attachment>{{GL_COLOR_ATTACHMENT0, &stretch[i]}},
            "stretch " + n);
        irradianceFb.emplace_back(
            std::initializer_list<gl::Attachment>{{GL_COLOR_ATTACHMENT0, &irradiance[i]}},
            "irradiance " + n);
        irradianceAndDiffusionFb.emplace_back(
            std::initializer_list<gl::Attachment>{{GL_COLOR_ATTACHMENT0, &irradiance[i]},
                                                  {GL_COLOR_ATTACHMENT1, &diffusion}},
            "irradiance " + n + " + diffusion");
    }
    stretchScratchFb =
        gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &stretchScratch}}, "stretch scratch");
    scratchFb = gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &scratch}}, "blur scratch");
    diffusionFb = gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &diffusion}}, "diffusion");
    irradianceRawFb =
        dilate ? gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &irradianceRaw}}, "irradiance raw")
               : gl::Framebuffer{};
}

uint64_t ShadowTargets::bytesFor(int size, int layers, bool withTranslucent) {
    // DEPTH32F, plus RGBA32UI and R32F for the translucent shadow maps.
    return uint64_t(size) * uint64_t(size) * uint64_t(std::max(layers, 1)) *
           (4 + (withTranslucent ? 20 : 0));
}

void ShadowTargets::ensure(int size, int layers, bool withTranslucent) {
    layers = std::max(layers, 1);
    if (maps && maps.width() == size && maps.layers() == layers &&
        bool(translucent) == withTranslucent)
        return;
    translucent =
        withTranslucent
            ? gl::Texture(
                  {.internalFormat = GL_RGBA32UI, .width = size, .height = size, .layers = layers},
                  "translucent shadow maps")
            : gl::Texture{};
    if (translucent) translucent.setFilter(GL_NEAREST, GL_NEAREST);  // integer: never filtered
    exits = withTranslucent
                ? gl::Texture(
                      {.internalFormat = GL_R32F, .width = size, .height = size, .layers = layers},
                      "tsm exits")
                : gl::Texture{};
    if (exits) exits.setFilter(GL_NEAREST, GL_NEAREST);
    maps = gl::Texture(
        {.internalFormat = GL_DEPTH_COMPONENT32F, .width = size, .height = size, .layers = layers},
        "shadow maps");
    glTextureParameteri(maps.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(maps.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    layerFb.clear();
    exitFb.clear();
    for (int i = 0; i < layers; ++i) {
        const std::string n = std::to_string(i);
        if (exits)
            exitFb.emplace_back(
                std::initializer_list<gl::Attachment>{{GL_COLOR_ATTACHMENT0, &exits, i}},
                "tsm exits " + n);
        if (translucent)
            layerFb.emplace_back(
                std::initializer_list<gl::Attachment>{{GL_COLOR_ATTACHMENT0, &translucent, i},
                                                      {GL_DEPTH_ATTACHMENT, &maps, i}},
                "shadow map + tsm " + n);
        else
            layerFb.emplace_back(
                std::initializer_list<gl::Attachment>{{GL_DEPTH_ATTACHMENT, &maps, i}},
                "shadow map " + n);
    }
}

void ScreenTargets::allocate(int w, int h, bool gammaOn) {
    checkTextureSize(w, "render.width");
    checkTextureSize(h, "render.height");
    width = w;
    height = h;
    gamma = gammaOn;
    generation = nextGeneration();
    hdr = gl::Texture({.internalFormat = GL_RGBA16F, .width = w, .height = h}, "scene hdr");
    depth = gl::Texture({.internalFormat = GL_DEPTH_COMPONENT32F, .width = w, .height = h},
                        "scene depth");
    output = gl::Texture(
        {.internalFormat = GLenum(gammaOn ? GL_SRGB8_ALPHA8 : GL_RGBA8), .width = w, .height = h},
        "output");
    hdrFb = gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &hdr}, {GL_DEPTH_ATTACHMENT, &depth}},
                            "scene hdr + depth");
    hdrColourFb = gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &hdr}}, "scene hdr");
    outputFb = gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &output}}, "output");
}

}  // namespace dermis
