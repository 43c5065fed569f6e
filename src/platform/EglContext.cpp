// Headless OpenGL through EGL. Order of attempts: Mesa's surfaceless platform (CI,
// llvmpipe), then EGL_EXT_platform_device (NVIDIA without a display), then the
// default display. Every path must give a 4.5 core context or we explain what to do.
#include <dlfcn.h>
#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <link.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/gl/DebugSink.h"
#include "dermis/platform/GlContext.h"

namespace dermis::platform {

std::string GlContext::rendererName() const {
    const auto* s = glGetString(GL_RENDERER);
    return s ? reinterpret_cast<const char*>(s) : "unknown";
}
std::string GlContext::versionString() const {
    const auto* s = glGetString(GL_VERSION);
    return s ? reinterpret_cast<const char*>(s) : "unknown";
}

bool debugOutputRequested() {
#ifndef NDEBUG
    return true;
#else
    const char* env = std::getenv("DERMIS_GL_DEBUG");
    return env && std::string(env) == "1";
#endif
}

GlContext::GlContext() = default;
GlContext::~GlContext() = default;

void GlContext::enableDebugOutput() {
    mDebugSink = std::make_unique<gl::DebugSink>(gl::printDebugMessage);
}

void GlContext::releaseDebugOutput() {
    mDebugSink.reset();
}

namespace {

constexpr const char* kInstallHint =
    "install Mesa's EGL and OpenGL drivers (Debian: apt-get install libegl1 libegl-mesa0 "
    "libgl1-mesa-dri) or a GPU driver with OpenGL 4.5 core";

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    }
    return false;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;  // GCC
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;  // clang
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// Under AddressSanitizer (DERMIS_SANITIZE=ON) only: marks every library loaded so far
// (after eglInitialize: the EGL vendor library, Mesa's swrast_dri.so, LLVM) RTLD_NODELETE,
// so that eglTerminate's dlclose no longer unmaps them. Mesa 22.3's driver keeps blocks
// for the life of the process that only its own static data points to (rtasm_execmem.c's
// exec heap: two 56-byte u_mm blocks); once that data was unmapped, LeakSanitizer's check
// at exit found them unreferenced and reported 112 bytes leaked, from a module that was
// gone, so no suppression could name it. Mapped, they stay reachable as in any process,
// and a real leak in the driver is still reported, with its frames named.
void keepLoadedLibrariesMappedUnderAsan() {
    if constexpr (kAddressSanitizer) {
        std::vector<std::string> names;
        dl_iterate_phdr(
            [](dl_phdr_info* info, size_t, void* out) {
                if (info->dlpi_name && info->dlpi_name[0])
                    static_cast<std::vector<std::string>*>(out)->emplace_back(info->dlpi_name);
                return 0;
            },
            &names);
        // The handles are never closed: that is the point.
        for (const std::string& name : names)
            (void)dlopen(name.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
    }
}

class EglContext final : public GlContext {
public:
    EglContext(EGLDisplay display, EGLContext context) : mDisplay(display), mContext(context) {}
    ~EglContext() override {
        releaseDebugOutput();
        eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(mDisplay, mContext);
        eglTerminate(mDisplay);
    }
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;
    using GlContext::enableDebugOutput;
    void makeCurrent() override {
        if (!eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, mContext))
            throw Error("EGL: eglMakeCurrent failed (0x{:x})", eglGetError());
    }

private:
    EGLDisplay mDisplay;
    EGLContext mContext;
};

std::vector<EGLDisplay> candidateDisplays() {
    std::vector<EGLDisplay> displays;
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (hasExtension(clientExts, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d =
            eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY) displays.push_back(d);
    }
    if (hasExtension(clientExts, "EGL_EXT_platform_device") &&
        hasExtension(clientExts, "EGL_EXT_device_enumeration")) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (eglQueryDevicesEXT(16, devices, &count)) {
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay d =
                    eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (d != EGL_NO_DISPLAY) displays.push_back(d);
            }
        }
    }
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (d != EGL_NO_DISPLAY) displays.push_back(d);
    return displays;
}

}  // namespace

std::unique_ptr<GlContext> createHeadlessContext(const ContextOptions& options) {
    // libepoxy loads libEGL lazily; without it every call below would abort.
    if (!epoxy_has_egl()) throw Error("EGL: libEGL could not be loaded; {}", kInstallHint);
    std::string reasons;
    for (EGLDisplay display : candidateDisplays()) {
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display, &major, &minor)) {
            reasons += " eglInitialize failed;";
            continue;
        }
        keepLoadedLibrariesMappedUnderAsan();
        const char* exts = eglQueryString(display, EGL_EXTENSIONS);
        if (!hasExtension(exts, "EGL_KHR_surfaceless_context") || !eglBindAPI(EGL_OPENGL_API)) {
            reasons += " display lacks surfaceless desktop GL;";
            eglTerminate(display);
            continue;
        }
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint numConfigs = 0;
        eglChooseConfig(display, configAttribs, &config, 1, &numConfigs);
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         4,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_CONTEXT_OPENGL_DEBUG,
                                         options.debug ? EGL_TRUE : EGL_FALSE,
                                         EGL_NONE};
        EGLContext context = eglCreateContext(display, numConfigs > 0 ? config : EGL_NO_CONFIG_KHR,
                                              EGL_NO_CONTEXT, contextAttribs);
        if (context == EGL_NO_CONTEXT) {
            reasons += fmt::format(" no 4.5 core context (EGL error 0x{:x});", eglGetError());
            eglTerminate(display);
            continue;
        }
        auto result = std::make_unique<EglContext>(display, context);
        result->makeCurrent();
        if (options.debug) result->enableDebugOutput();
        return result;
    }
    if (reasons.empty()) reasons = " no EGL display found;";
    throw Error("no OpenGL 4.5 core context could be created headless ({} ); {}", reasons,
                kInstallHint);
}

}  // namespace dermis::platform
