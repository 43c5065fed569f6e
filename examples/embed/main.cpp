// Embedding dermis: the application owns the context, the mesh, the texture and the
// framebuffer; dermis renders skin into its own targets and hands back a texture.
//   dermis_embed OUT.png
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <stdexcept>

#include "dermis/gl/ShaderLibrary.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/render/Renderer.h"
#include "dermis/scene/SceneAssets.h"

namespace {

// A headless OpenGL 4.5 core context, as any application might make one.
struct EglContext {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EglContext() {
        auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (getPlatformDisplay)
            display =
                getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr))
            throw std::runtime_error("no EGL display");
        const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                        EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config;
        EGLint count = 0;
        eglChooseConfig(display, configAttribs, &config, 1, &count);
        eglBindAPI(EGL_OPENGL_API);
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         4,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
        context = eglCreateContext(display, count > 0 ? config : EGLConfig{}, EGL_NO_CONTEXT,
                                   contextAttribs);
        if (context == EGL_NO_CONTEXT ||
            !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
            throw std::runtime_error("no OpenGL 4.5 core context");
    }
    ~EglContext() {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        eglTerminate(display);
    }
};

// The application's own mesh: a dome 60 mm across, UVs spanning it.
dermis::Mesh makeDome() {
    dermis::Mesh mesh;
    mesh.name = "app dome";
    const int n = 64;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float u = float(i) / n, v = float(j) / n;
            const float x = (u - 0.5f) * 60.0f, y = (0.5f - v) * 60.0f;
            const float r2 = (x * x + y * y) / (30.0f * 30.0f);
            const float z = 12.0f * std::exp(-2.0f * r2);
            // Normal of z = h·exp(−2 r²/R²): (−∂z/∂x, −∂z/∂y, 1), normalised.
            const float dz = -4.0f * z / (30.0f * 30.0f);
            const glm::vec3 normal = glm::normalize(glm::vec3(-dz * x, -dz * y, 1.0f));
            mesh.vertices.push_back({{x, y, z}, normal, {u, v}, {1.0f, 0.0f, 0.0f, 1.0f}});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
    mesh.boundsMin = {-30.0f, -30.0f, 0.0f};
    mesh.boundsMax = {30.0f, 30.0f, 12.0f};
    return mesh;
}

// The application's own texture: freckled skin tones, sRGB-encoded RGB.
dermis::Image8 makeAlbedo() {
    const int size = 256;
    dermis::Image8 img{size, size, 3, std::vector<uint8_t>(size_t(size) * size * 3)};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const bool freckle = std::sin(x * 0.9f) * std::sin(y * 0.7f) > 0.93f;
            const uint8_t rgb[3] = {uint8_t(freckle ? 150 : 226), uint8_t(freckle ? 90 : 172),
                                    uint8_t(freckle ? 70 : 150)};
            for (int c = 0; c < 3; ++c) img.pixels[(size_t(y) * size + x) * 3 + c] = rgb[c];
        }
    return img;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: dermis_embed OUT.png\n");
        return 2;
    }
    try {
        EglContext context;
        const int width = 256, height = 256;

        // The scene as plain data; its asset names are keys into SceneAssets, not files.
        dermis::Scene scene;
        scene.unitsMm = 1.0;
        scene.camera.eye = {0.0f, -60.0f, 125.0f};
        scene.camera.target = {0.0f, 0.0f, 4.0f};
        scene.lights.push_back({.toLight = {0.6f, 0.3f, 0.75f}, .intensity = 1.2f});
        scene.ambient = {0.08f, 0.08f, 0.1f};
        scene.objects.push_back({.mesh = "app:dome", .material = "skin"});
        dermis::MaterialDesc skin;
        skin.albedoMap = "app:albedo";
        skin.mix = 0.5f;
        scene.materials["skin"] = skin;
        scene.render.width = width;
        scene.render.height = height;
        scene.render.irradianceSize = 512;
        scene.render.shadowSize = 512;

        dermis::SceneAssets assets;
        assets.meshes.emplace("app:dome", makeDome());
        assets.images.emplace("app:albedo", makeAlbedo());

        dermis::gl::ShaderLibrary library;
        dermis::Renderer renderer(scene, std::move(assets), library);
        renderer.render();

        // Copy dermis's output into the application's own framebuffer.
        GLuint appColour = 0, appFb = 0, dermisFb = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &appColour);
        glTextureStorage2D(appColour, 1, GL_RGBA8, width, height);
        glCreateFramebuffers(1, &appFb);
        glNamedFramebufferTexture(appFb, GL_COLOR_ATTACHMENT0, appColour, 0);
        glCreateFramebuffers(1, &dermisFb);
        glNamedFramebufferTexture(dermisFb, GL_COLOR_ATTACHMENT0, renderer.outputTexture().id(), 0);
        glBlitNamedFramebuffer(dermisFb, appFb, 0, 0, width, height, 0, 0, width, height,
                               GL_COLOR_BUFFER_BIT, GL_NEAREST);
        // The output texture holds sRGB-encoded bytes; the blit copies them unchanged
        // while GL_FRAMEBUFFER_SRGB is off (the default).
        dermis::Image8 image{width, height, 4, std::vector<uint8_t>(size_t(width) * height * 4)};
        std::vector<uint8_t> rows(image.pixels.size());
        glGetTextureImage(appColour, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                          static_cast<GLsizei>(rows.size()), rows.data());
        for (int y = 0; y < height; ++y)  // GL's row 0 is the bottom
            std::copy_n(&rows[size_t(height - 1 - y) * width * 4], size_t(width) * 4,
                        &image.pixels[size_t(y) * width * 4]);
        glDeleteFramebuffers(1, &dermisFb);
        glDeleteFramebuffers(1, &appFb);
        glDeleteTextures(1, &appColour);
        dermis::io::writePng(argv[1], image);
        const uint8_t* centre = &image.pixels[(size_t(height / 2) * width + width / 2) * 4];
        std::printf("dermis_embed: wrote %s (%dx%d), centre pixel %d %d %d\n", argv[1], width,
                    height, centre[0], centre[1], centre[2]);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dermis_embed: %s\n", e.what());
        return 1;
    }
}
