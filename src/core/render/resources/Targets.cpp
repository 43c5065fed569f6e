#include "dermis/render/resources/Targets.h"

#include <algorithm>
#include <string>

#include "dermis/base/Error.h"
#include "dermis/render/layout/CullTiles.h"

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
    // + the culling stencil (1 byte per texel; the tile masks are negligible).
    const uint64_t perTexel = 1 + 8 + 4 * (uint64_t(levelCount) + 1) +
                              8 * (uint64_t(levelCount) + 2 + (dilate ? 1 : 0)) + 1;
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
    const int levelCount = p.levelCount();
    auto texture = [size](GLenum format, const std::string& label) {
        return gl::Texture({.internalFormat = format, .width = size, .height = size}, label);
    };

    // The culling first: the levels' framebuffers attach its stencil.
    cull = UvCull{};
    cull.stencil = texture(GL_STENCIL_INDEX8, "uv cull stencil");
    cull.stencilFb = gl::Framebuffer({{GL_STENCIL_ATTACHMENT, &cull.stencil}}, "uv cull stencil");
    cull.tilesPerSide = cullTilesPerSide(size);
    cull.tileTexels = (size + cull.tilesPerSide - 1) / cull.tilesPerSide;
    auto tiles = [this](const std::string& label) {
        gl::Texture t(
            {.internalFormat = GL_R8UI, .width = cull.tilesPerSide, .height = cull.tilesPerSide},
            label);
        t.setFilter(GL_NEAREST, GL_NEAREST);  // integer: never filtered
        const uint8_t zero = 0;
        glClearTexImage(t.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE, &zero);
        return t;
    };
    cull.tileMarked = tiles("uv tiles marked");
    cull.tileRowReach = tiles("uv tiles row reach");
    cull.tileNeeded = tiles("uv tiles needed");
    cull.tileComputed = tiles("uv tiles computed");
    cull.tileReach = tiles("uv tiles reach");
    const uint32_t zeroCount = 0;
    cull.cullCounter =
        gl::Buffer(sizeof(uint32_t), &zeroCount, GL_DYNAMIC_STORAGE_BIT, "uv cull counter");

    layout = UvLayout{};
    layout.coverage = texture(GL_R8, "uv coverage");
    layout.nearestCovered = texture(GL_RGBA16F, "uv nearest covered");
    layout.nearestCovered.setFilter(GL_NEAREST, GL_NEAREST);
    for (int i = 0; i < levelCount; ++i)
        layout.stretch.push_back(texture(GL_RG16F, "stretch " + std::to_string(i)));
    layout.stretchScratch = texture(GL_RG16F, "stretch scratch");
    layout.stretchAndCoverageFb = gl::Framebuffer(
        {{GL_COLOR_ATTACHMENT0, dilate ? &layout.stretchScratch : &layout.stretch[0]},
         {GL_COLOR_ATTACHMENT1, &layout.coverage}},
        "stretch + coverage");
    for (int i = 0; i < levelCount; ++i)
        layout.stretchFb.emplace_back(
            std::initializer_list<gl::Attachment>{{GL_COLOR_ATTACHMENT0, &layout.stretch[i]}},
            "stretch " + std::to_string(i));
    layout.stretchScratchFb =
        gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &layout.stretchScratch}}, "stretch scratch");

    // The irradiance chain's framebuffers carry the culling stencil (its test is enabled
    // only while that chain runs); the stretch chain's do not.
    levels = UvLevels{};
    const gl::Texture* stencil = &cull.stencil;
    levels.irradianceLevels = gl::Texture(
        {.internalFormat = GL_RGBA16F, .width = size, .height = size, .layers = levelCount},
        "irradiance levels");
    for (int i = 0; i < levelCount; ++i)
        levels.irradiance.push_back(
            gl::Texture::layerView(levels.irradianceLevels, i, "irradiance " + std::to_string(i)));
    levels.scratch = texture(GL_RGBA16F, "blur scratch");
    levels.diffusion = texture(GL_RGBA16F, "diffusion");
    levels.irradianceRaw = dilate ? texture(GL_RGBA16F, "irradiance raw") : gl::Texture{};
    for (int i = 0; i < levelCount; ++i) {
        const std::string n = std::to_string(i);
        levels.irradianceFb.emplace_back(
            std::initializer_list<gl::Attachment>{{GL_COLOR_ATTACHMENT0, &levels.irradiance[i]},
                                                  {GL_STENCIL_ATTACHMENT, stencil}},
            "irradiance " + n);
        levels.irradianceAndDiffusionFb.emplace_back(
            std::initializer_list<gl::Attachment>{{GL_COLOR_ATTACHMENT0, &levels.irradiance[i]},
                                                  {GL_COLOR_ATTACHMENT1, &levels.diffusion},
                                                  {GL_STENCIL_ATTACHMENT, stencil}},
            "irradiance " + n + " + diffusion");
    }
    levels.scratchFb =
        gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &levels.scratch}, {GL_STENCIL_ATTACHMENT, stencil}},
                        "blur scratch");
    levels.diffusionFb = gl::Framebuffer(
        {{GL_COLOR_ATTACHMENT0, &levels.diffusion}, {GL_STENCIL_ATTACHMENT, stencil}}, "diffusion");
    levels.irradianceRawFb = dilate
                                 ? gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &levels.irradianceRaw},
                                                    {GL_STENCIL_ATTACHMENT, stencil}},
                                                   "irradiance raw")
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

void ScreenTargets::allocate(int w, int h, bool gammaOn, int sampleCount) {
    checkTextureSize(w, "render.width");
    checkTextureSize(h, "render.height");
    if (sampleCount > 1) {
        GLint colourMax = 0, depthMax = 0;
        glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &colourMax);
        glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depthMax);
        const int most = std::min(colourMax, depthMax);
        if (sampleCount > most)
            throw Error(
                "render.msaa: {} samples per pixel is more than this OpenGL implementation "
                "gives ({}); use {} or fewer (1 turns anti-aliasing off)",
                sampleCount, most, most);
    }
    width = w;
    height = h;
    samples = sampleCount;
    gamma = gammaOn;
    generation = nextGeneration();
    hdr = gl::Texture({.internalFormat = GL_RGBA16F, .width = w, .height = h}, "scene hdr");
    depth = gl::Texture({.internalFormat = GL_DEPTH_COMPONENT32F, .width = w, .height = h},
                        "scene depth");
    output = gl::Texture(
        {.internalFormat = GLenum(gammaOn ? GL_SRGB8_ALPHA8 : GL_RGBA8), .width = w, .height = h},
        "output");
    if (samples > 1) {
        hdrFb = {};  // the composite draws into msaaFb and resolves into hdrColourFb
        msaaHdr =
            gl::Texture({.internalFormat = GL_RGBA16F, .width = w, .height = h, .samples = samples},
                        "scene hdr msaa");
        msaaDepth = gl::Texture(
            {.internalFormat = GL_DEPTH_COMPONENT32F, .width = w, .height = h, .samples = samples},
            "scene depth msaa");
        msaaFb =
            gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &msaaHdr}, {GL_DEPTH_ATTACHMENT, &msaaDepth}},
                            "scene hdr + depth msaa");
    } else {
        hdrFb = gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &hdr}, {GL_DEPTH_ATTACHMENT, &depth}},
                                "scene hdr + depth");
        msaaHdr = {};
        msaaDepth = {};
        msaaFb = {};
    }
    hdrColourFb = gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &hdr}}, "scene hdr");
    depthFb = gl::Framebuffer({{GL_DEPTH_ATTACHMENT, &depth}}, "scene depth");
    outputFb = gl::Framebuffer({{GL_COLOR_ATTACHMENT0, &output}}, "output");
}

void ScreenTargets::resolveComposite() const {
    if (samples <= 1) return;
    // A multisample blit averages the samples of each pixel (GL 4.5 §18.3.1): for a float
    // format that is the mean radiance over the pixel, the box-filtered integral.
    glBlitNamedFramebuffer(msaaFb.id(), hdrColourFb.id(), 0, 0, width, height, 0, 0, width, height,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

}  // namespace dermis
