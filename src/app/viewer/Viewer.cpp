// The viewer's loop: input → scene edits → Renderer::render → the image and the panels.
// Every edit goes through the scene-file document: the GUI, the mouse and the script change
// the document, the viewer parses it as `dermis render` parses a file and hands the result
// to Renderer::setScene, which keeps the previous scene on an error. So the saved document
// renders the same image, and a camera-only edit is a view-only change that re-runs only
// the composite and output passes (Renderer::isViewOnlyChange).
#include "app/viewer/Viewer.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>

#include "app/AppScene.h"
#include "app/viewer/OrbitCamera.h"
#include "app/viewer/SceneEditor.h"
#include "app/viewer/ViewerScript.h"
#include "core/gl/Object.h"
#include "core/gl/Texture.h"
#include "core/io/Image.h"
#include "core/physics/Error.h"
#include "core/render/Renderer.h"
#include "core/scene/SceneLoader.h"
#include "core/scene/View.h"
#include "platform/GlfwWindow.h"

namespace dermis::viewer {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// GL debug messages of type error, counted for the stats (the "no GL errors" test) and
// printed as the platform's callback does.
struct GlErrorLog {
    int errors = 0;
    std::vector<std::string> first;  // the first few, for the stats file
};
GlErrorLog gGlErrors;

void GLAPIENTRY debugCallback(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                              const GLchar* message, const void*) {
    if (type != GL_DEBUG_TYPE_ERROR && severity != GL_DEBUG_SEVERITY_HIGH) return;
    ++gGlErrors.errors;
    if (gGlErrors.first.size() < 8) gGlErrors.first.emplace_back(message);
    std::fprintf(stderr, "dermis: GL error: %s\n", message);
}

// Names 1..kSweepNames that the driver says are live objects of each kind: a check on the
// wrapper registry (gl::liveObjectCount) that also sees objects made outside it (ImGui's
// backend). Names are small integers handed out from 1 on Mesa.
constexpr GLuint kSweepNames = 16384;
json sweepGlObjects() {
    json out = json::object();
    long total = 0;
    auto count = [&](const char* kind, GLboolean (*is)(GLuint)) {
        long n = 0;
        for (GLuint i = 1; i <= kSweepNames; ++i) n += is(i) ? 1 : 0;
        out[kind] = n;
        total += n;
    };
    count("textures", [](GLuint i) { return glIsTexture(i); });
    count("buffers", [](GLuint i) { return glIsBuffer(i); });
    count("framebuffers", [](GLuint i) { return glIsFramebuffer(i); });
    count("vertex_arrays", [](GLuint i) { return glIsVertexArray(i); });
    count("programs", [](GLuint i) { return glIsProgram(i); });
    count("shaders", [](GLuint i) { return glIsShader(i); });
    count("queries", [](GLuint i) { return glIsQuery(i); });
    count("samplers", [](GLuint i) { return glIsSampler(i); });
    out["total"] = total;
    return out;
}

struct FrameRecord {
    int index = 0;
    std::vector<std::string> passes;  // what ran (PassTimer::ran)
    double renderMs = 0.0;            // Renderer::render, with glFinish in scripts
    double frameMs = 0.0;             // start of the previous frame to the start of this one
    long liveObjects = 0;             // gl::liveObjectCount after the frame
    std::string step;                 // the script step this frame belongs to
};

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

constexpr const char* kShortcuts[][2] = {
    {"left drag", "orbit the camera about its target"},
    {"middle drag / shift + left drag", "pan"},
    {"wheel", "zoom"},
    {"right drag", "turn the selected light (Lights panel)"},
    {"R", "reset the camera to the scene's"},
    {"V", "vsync on / off"},
    {"G", "hide / show the panels"},
    {"F1 / H", "this list"},
    {"1 .. 6", "view: final, diffuse, specular, irradiance, stretch, transmission"},
    {"[ / ]", "previous / next blur level"},
    {"P", "screenshot (the path in Files)"},
    {"Ctrl+S", "save the scene (the path in Files)"},
    {"F5", "reload the scene file"},
    {"Ctrl+Q", "quit"},
};

class Viewer {
public:
    explicit Viewer(const ViewerOptions& o);
    ~Viewer();
    int run();

private:
    // Scene edits
    bool applyDoc(const std::string& what);
    void setKey(const std::string& assignment);
    void openFile(const std::string& path);
    void loadSceneFile(const fs::path& file, const std::vector<std::string>& overrides);
    void saveScene(const fs::path& file);
    void screenshot(const fs::path& file);
    void windowScreenshot(const fs::path& file);
    void writeStats(const fs::path& file);
    void reportError(const std::string& message);
    void setView(const std::string& view);

    // Frame
    void fitRenderSize(int fbWidth, int fbHeight);
    void handleInput();
    void drawImage(int fbWidth, int fbHeight);
    void drawPanels();
    void panelSettings();
    void panelViews();
    void panelTimings();
    void panelProfile();
    void panelFiles();
    void lightSphere(int light);
    void helpOverlay();
    void watchFile();

    // Script
    void scriptBeforeFrame();
    void scriptAfterRender();
    bool scriptPostSteps();

    ViewerOptions mOptions;
    std::unique_ptr<platform::GlfwWindow> mWindow;
    gl::ShaderLibrary mLibrary;
    std::unique_ptr<Renderer> mRenderer;
    std::unique_ptr<PassTimer> mTimer;
    SceneEditor mEditor;
    fs::path mSceneFile;  // empty: a built-in scene
    std::vector<std::string> mOverrides;
    json mDoc;             // the document the panels edit
    json mHomeCamera;      // the scene's camera, for reset
    gl::Texture mDisplay;  // RGBA8 copy of the output's bytes, what ImGui draws
    struct {
        float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    } mImageRect;  // where the image is on screen, in window pixels

    bool mShowGui = true, mShowHelp = false, mVsync = true, mWatch = true, mQuit = false;
    int mSelectedLight = 0;
    std::string mError;
    std::deque<std::string> mErrorLog;
    std::string mSavePath = "scene-saved.json", mShotPath = "screenshot.png", mOpenPath;
    std::string mFitPath;
    std::string mProfileMaterial;  // the material the Profile panel shows
    fs::file_time_type mSceneMtime{};
    Clock::time_point mLastWatch = Clock::now();
    std::string mProbe;  // the probe line under the cursor

    std::vector<float> mFrameMsHistory, mRenderMsHistory;
    std::vector<FrameRecord> mFrames;
    int mFrameIndex = 0;
    Clock::time_point mLastFrameStart{};

    std::vector<ScriptStep> mScript;
    size_t mStep = 0;
    int mStepFramesLeft = -1;
    bool mScripted = false;
};

Viewer::Viewer(const ViewerOptions& o) : mOptions(o), mVsync(o.vsync) {
    if (!o.script.empty()) {
        mScript = loadScript(o.script);
        mScripted = true;
    }
    mOverrides = o.overrides;
    app::LoadedScene loaded = app::loadCommandScene(o.scene, o.overrides);
    if (!o.scene.empty()) mSceneFile = fs::absolute(o.scene);
    mWindow = std::make_unique<platform::GlfwWindow>(o.windowWidth, o.windowHeight, "dermis view",
                                                     platform::ContextOptions{.debug = true});
    glDebugMessageCallback(debugCallback, nullptr);
    glfwSwapInterval(mVsync ? 1 : 0);
    glfwSetWindowUserPointer(mWindow->handle(), this);
    glfwSetDropCallback(mWindow->handle(), [](GLFWwindow* w, int count, const char** paths) {
        auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
        for (int i = 0; i < count; ++i) self->openFile(paths[i]);
    });

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the same layout every start (and in tests)
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(mWindow->handle(), true);
    if (!ImGui_ImplOpenGL3_Init("#version 450"))
        throw Error("ImGui: the OpenGL 3 backend did not initialise (libGL.so.1 not found?)");

    int fbW = 0, fbH = 0;
    glfwGetFramebufferSize(mWindow->handle(), &fbW, &fbH);
    Scene scene = loaded.scene;
    scene.render.width = std::max(fbW, 1);
    scene.render.height = std::max(fbH, 1);
    app::withSceneContext(loaded, [&] { mRenderer = std::make_unique<Renderer>(scene, mLibrary); });
    mTimer = std::make_unique<PassTimer>(PassTimer::Mode::Ring);
    mDoc = sceneToJson(mRenderer->scene());
    mHomeCamera = mDoc["camera"];
    if (!mSceneFile.empty()) mSceneMtime = fs::last_write_time(mSceneFile);
}

Viewer::~Viewer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void Viewer::reportError(const std::string& message) {
    mError = message;
    mErrorLog.push_back(message);
    if (mErrorLog.size() > 20) mErrorLog.pop_front();
    std::fprintf(stderr, "dermis view: %s\n", message.c_str());
}

bool Viewer::applyDoc(const std::string& what) {
    try {
        Scene scene = parseScene(mDoc, mSceneFile);
        mRenderer->setScene(scene);
        mError.clear();
        return true;
    } catch (const std::exception& e) {
        // dermis::Error for any bad value or file; anything else is reported the same way
        // rather than ending the session.
        reportError(fmt::format("{}: {} (not applied; the previous scene keeps rendering)", what,
                                e.what()));
        return false;
    }
}

void Viewer::setKey(const std::string& assignment) {
    json doc = mDoc;
    applyOverride(doc, assignment, "--script set");
    const json before = mDoc;
    mDoc = doc;
    if (!applyDoc("set " + assignment)) {
        mDoc = before;
        if (mScripted) throw Error("{}", mError);
    }
}

void Viewer::setView(const std::string& view) {
    const json before = mDoc;
    mDoc["render"]["view"] = view;
    if (!applyDoc("view " + view)) mDoc = before;
}

void Viewer::loadSceneFile(const fs::path& file, const std::vector<std::string>& overrides) {
    try {
        Scene scene = loadScene(file, overrides);
        scene.render.width = mRenderer->scene().render.width;
        scene.render.height = mRenderer->scene().render.height;
        mRenderer->setScene(scene);
        mSceneFile = fs::absolute(file);
        mOverrides = overrides;
        mDoc = sceneToJson(mRenderer->scene());
        mHomeCamera = mDoc["camera"];
        mSceneMtime = fs::last_write_time(mSceneFile);
        mError.clear();
    } catch (const Error& e) {
        reportError(fmt::format("{} (the previous scene keeps rendering)", e.what()));
    } catch (const fs::filesystem_error& e) {
        reportError(fmt::format("{}: {}", file.string(), e.what()));
    } catch (const std::exception& e) {
        // Reached from GLFW's C drop callback: nothing may escape (a crash), as applyDoc.
        reportError(fmt::format("{}: {}", file.string(), e.what()));
    }
}

// A dropped or opened file, by what it is: a scene (or a `dermis fit --json` profile) for
// .json, the first object's mesh for .glb/.gltf/.obj, the environment for .hdr.
void Viewer::openFile(const std::string& path) {
    const std::string ext = lower(fs::path(path).extension().string());
    const json before = mDoc;
    if (ext == ".json") {
        std::ifstream in(path, std::ios::binary);
        json j;
        try {
            j = json::parse(in, nullptr, true, true);
        } catch (const std::exception&) {
            j = nullptr;  // loadScene names the problem
        }
        if (j.is_object() && j.contains("gaussians") && !j.contains("objects")) {
            const std::string material = mRenderer->scene().objects.at(0).material;
            mDoc["materials"][material]["profile"] = j;
            if (!applyDoc(path + " (profile for material " + material + ")")) mDoc = before;
            return;
        }
        loadSceneFile(path, {});
        return;
    }
    if (ext == ".glb" || ext == ".gltf" || ext == ".obj") {
        mDoc["objects"][0]["mesh"] = fs::absolute(path).string();
    } else if (ext == ".hdr") {
        mDoc["environment"] = fs::absolute(path).string();
    } else {
        reportError(
            fmt::format("{}: not a scene (.json), mesh (.glb, .gltf, .obj) or environment "
                        "(.hdr)",
                        path));
        return;
    }
    if (!applyDoc(path)) mDoc = before;
}

void Viewer::saveScene(const fs::path& file) {
    try {
        const fs::path abs = fs::absolute(file);
        const std::string text = sceneToJson(mRenderer->scene(), abs.parent_path()).dump(2) + "\n";
        io::writeFileAtomic(abs,
                            std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
        std::fprintf(stderr, "dermis view: saved %s\n", file.string().c_str());
    } catch (const Error& e) {
        reportError(e.what());
        if (mScripted) throw;
    }
}

void Viewer::screenshot(const fs::path& file) {
    try {
        io::writePng(file, mRenderer->readOutput8());  // the encoding `dermis render` writes
        std::fprintf(stderr, "dermis view: wrote %s\n", file.string().c_str());
    } catch (const Error& e) {
        reportError(e.what());
        if (mScripted) throw;
    }
}

void Viewer::windowScreenshot(const fs::path& file) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(mWindow->handle(), &w, &h);
    std::vector<uint8_t> gl(size_t(w) * h * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, gl.data());
    io::Image8 img;
    img.width = w;
    img.height = h;
    img.channels = 4;
    img.pixels.resize(gl.size());
    const size_t row = size_t(w) * 4;
    for (int y = 0; y < h; ++y)
        std::copy_n(&gl[size_t(h - 1 - y) * row], row, &img.pixels[size_t(y) * row]);
    for (size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;
    io::writePng(file, img);
    std::fprintf(stderr, "dermis view: wrote %s (the window)\n", file.string().c_str());
}

void Viewer::writeStats(const fs::path& file) {
    json frames = json::array();
    for (const auto& f : mFrames)
        frames.push_back({{"index", f.index},
                          {"passes", f.passes},
                          {"render_ms", f.renderMs},
                          {"frame_ms", f.frameMs},
                          {"live_gl_objects", f.liveObjects},
                          {"step", f.step}});
    json errors = json::array();
    for (const auto& e : mErrorLog) errors.push_back(e);
    const json stats = {{"frames", frames},
                        {"gl_errors", gGlErrors.errors},
                        {"gl_error_messages", gGlErrors.first},
                        {"live_gl_objects", gl::liveObjectCount()},
                        {"gl_object_sweep", sweepGlObjects()},
                        {"gpu_timers_work", mTimer->gpuTimersWork()},
                        {"gui_errors", errors},
                        {"render_width", mRenderer->scene().render.width},
                        {"render_height", mRenderer->scene().render.height}};
    const std::string text = stats.dump(1) + "\n";
    io::writeFileAtomic(file,
                        std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

// The image takes the whole framebuffer; UV-space views render square (the texture
// fitted, not stretched) and are centred.
void Viewer::fitRenderSize(int fbWidth, int fbHeight) {
    if (fbWidth <= 0 || fbHeight <= 0) return;  // minimised
    const auto view = parseView(mRenderer->scene().render.view);
    int w = fbWidth, h = fbHeight;
    if (view && view->isUvSpace()) w = h = std::min(fbWidth, fbHeight);
    const RenderDesc& r = mRenderer->scene().render;
    if (r.width == w && r.height == h) return;
    const json before = mDoc;
    mDoc["render"]["width"] = w;
    mDoc["render"]["height"] = h;
    if (!applyDoc("window size")) mDoc = before;
}

void Viewer::handleInput() {
    ImGuiIO& io = ImGui::GetIO();
    GLFWwindow* win = mWindow->handle();
    int fbW = 0, fbH = 0;
    glfwGetFramebufferSize(win, &fbW, &fbH);
    if (!io.WantCaptureMouse) {
        const ImVec2 d = io.MouseDelta;
        Scene scene = mRenderer->scene();
        bool cameraMoved = false, lightMoved = false;
        const bool shift = io.KeyShift;
        if ((d.x != 0 || d.y != 0) && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f) &&
            !shift) {
            orbit(scene.camera, d.x * 0.3f, d.y * 0.3f);
            cameraMoved = true;
        } else if ((d.x != 0 || d.y != 0) &&
                   (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f) ||
                    (shift && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)))) {
            pan(scene.camera, d.x, d.y, fbH);
            cameraMoved = true;
        } else if ((d.x != 0 || d.y != 0) && ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) &&
                   mSelectedLight < int(scene.lights.size())) {
            LightDesc& l = scene.lights[mSelectedLight];
            if (l.type == LightType::Directional) {
                l.toLight = turnDirection(scene.camera, l.toLight, d.x * 0.3f, d.y * 0.3f);
            } else {
                const glm::vec3 off = l.position - scene.camera.target;
                l.position =
                    scene.camera.target +
                    turnDirection(scene.camera, off, d.x * 0.3f, d.y * 0.3f) * glm::length(off);
            }
            lightMoved = true;
        }
        if (io.MouseWheel != 0) {
            zoom(scene.camera, io.MouseWheel);
            cameraMoved = true;
        }
        if (cameraMoved || lightMoved) {
            const json s = sceneToJson(scene);
            const json before = mDoc;
            if (cameraMoved) mDoc["camera"] = s["camera"];
            if (lightMoved) mDoc["lights"] = s["lights"];
            if (!applyDoc(cameraMoved ? "camera" : "light")) mDoc = before;
        }
    }
    if (io.WantCaptureKeyboard) return;
    if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) {
        mDoc["camera"] = mHomeCamera;
        applyDoc("reset camera");
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_V, false)) {
        mVsync = !mVsync;
        glfwSwapInterval(mVsync ? 1 : 0);
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_G, false)) mShowGui = !mShowGui;
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false) || ImGui::IsKeyPressed(GLFW_KEY_H, false))
        mShowHelp = !mShowHelp;
    static const char* const kViewKeys[] = {"final",      "diffuse", "specular",
                                            "irradiance", "stretch", "transmission"};
    for (int i = 0; i < 6; ++i)
        if (ImGui::IsKeyPressed(GLFW_KEY_1 + i, false)) setView(kViewKeys[i]);
    const auto view = parseView(mRenderer->scene().render.view);
    const UvTargets* uv = mRenderer->uvTargets(0);
    if (view && uv &&
        (ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET, false) ||
         ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET, false))) {
        const int levels = uv->plan.levelCount();
        int level =
            view->isUvSpace() && view->kind != View::Kind::Stretch ? view->irradianceLevel() : 0;
        level += ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET, false) ? 1 : -1;
        level = std::clamp(level, 0, levels - 1);
        setView(level == 0 ? "irradiance" : fmt::format("blur:{}", level));
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_P, false)) screenshot(mShotPath);
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) saveScene(mSavePath);
    if (ImGui::IsKeyPressed(GLFW_KEY_F5, false) && !mSceneFile.empty())
        loadSceneFile(mSceneFile, mOverrides);
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Q, false)) mQuit = true;
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) mShowHelp = false;
}

void Viewer::watchFile() {
    if (!mWatch || mSceneFile.empty()) return;
    if (Clock::now() - mLastWatch < std::chrono::milliseconds(500)) return;
    mLastWatch = Clock::now();
    std::error_code ec;
    const auto t = fs::last_write_time(mSceneFile, ec);
    if (ec || t == mSceneMtime) return;
    mSceneMtime = t;
    std::fprintf(stderr, "dermis view: %s changed on disk; reloading\n",
                 mSceneFile.string().c_str());
    loadSceneFile(mSceneFile, mOverrides);
}

// The output's bytes (sRGB-encoded already) copied raw into an RGBA8 texture, which ImGui
// draws unconverted into the (non-sRGB-converting) default framebuffer: the window shows
// exactly the bytes a screenshot writes.
void Viewer::drawImage(int fbWidth, int fbHeight) {
    const gl::Texture& out = mRenderer->outputTexture();
    if (!mDisplay || mDisplay.width() != out.width() || mDisplay.height() != out.height()) {
        mDisplay =
            gl::Texture({.internalFormat = GL_RGBA8, .width = out.width(), .height = out.height()},
                        "viewer display");
        mDisplay.setFilter(GL_NEAREST, GL_NEAREST);
    }
    glCopyImageSubData(out.id(), GL_TEXTURE_2D, 0, 0, 0, 0, mDisplay.id(), GL_TEXTURE_2D, 0, 0, 0,
                       0, out.width(), out.height(), 1);
    const ImGuiIO& io = ImGui::GetIO();
    // Window coordinates (ImGui) vs framebuffer pixels (HiDPI): scale by the ratio.
    const float sx = io.DisplayFramebufferScale.x > 0 ? io.DisplayFramebufferScale.x : 1.0f;
    const float sy = io.DisplayFramebufferScale.y > 0 ? io.DisplayFramebufferScale.y : 1.0f;
    const float x0 = 0.5f * float(fbWidth - out.width()) / sx;
    const float y0 = 0.5f * float(fbHeight - out.height()) / sy;
    mImageRect = {x0, y0, x0 + float(out.width()) / sx, y0 + float(out.height()) / sy};
    ImGui::GetBackgroundDrawList()->AddImage(
        reinterpret_cast<ImTextureID>(static_cast<intptr_t>(mDisplay.id())), ImVec2(x0, y0),
        ImVec2(mImageRect.x1, mImageRect.y1), ImVec2(0, 1), ImVec2(1, 0));

    // The probe: the linear value under the cursor (a one-texel read, only while hovering).
    mProbe.clear();
    const ImVec2 m = io.MousePos;
    if (io.WantCaptureMouse || m.x < mImageRect.x0 || m.y < mImageRect.y0 || m.x >= mImageRect.x1 ||
        m.y >= mImageRect.y1)
        return;
    const int px = std::clamp(int((m.x - x0) * sx), 0, out.width() - 1);
    const int py = std::clamp(int((m.y - y0) * sy), 0, out.height() - 1);
    const int glY = out.height() - 1 - py;
    float v[4] = {};
    uint8_t b[4] = {};
    const ScreenTargets& screen = mRenderer->screen();
    glGetTextureSubImage(screen.hdr.id(), 0, px, glY, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof v, v);
    glGetTextureSubImage(out.id(), 0, px, glY, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sizeof b, b);
    const auto view = parseView(mRenderer->scene().render.view);
    if (view && view->isUvSpace()) {
        const float u = (float(px) + 0.5f) / float(out.width());
        const float vv = (float(glY) + 0.5f) / float(out.height());
        const int size = mRenderer->scene().render.irradianceSize;
        mProbe = fmt::format(
            "uv ({:.4f}, {:.4f})  texel ({}, {})\nvalue ({:.5g}, {:.5g}, {:.5g}, "
            "a {:.4g})  shown as sRGB ({}, {}, {})",
            u, vv, int(u * size), int(vv * size), v[0], v[1], v[2], v[3], b[0], b[1], b[2]);
    } else {
        mProbe = fmt::format(
            "pixel ({}, {})\nlinear radiance ({:.5g}, {:.5g}, {:.5g})  output "
            "sRGB ({}, {}, {})",
            px, py, v[0], v[1], v[2], b[0], b[1], b[2]);
    }
}

void Viewer::lightSphere(int i) {
    // The light's to_light in camera space on a disc: centre = towards the viewer; drag to
    // set it on the front hemisphere (shift: the back one, for backlighting).
    const Scene& scene = mRenderer->scene();
    const CameraDesc& c = scene.camera;
    const glm::vec3 forward = glm::normalize(c.target - c.eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::normalize(c.up)));
    const glm::vec3 up = glm::cross(right, forward);
    const LightDesc& l = scene.lights[i];
    const glm::vec3 dir =
        l.type == LightType::Directional ? l.toLight : glm::normalize(l.position - c.target);
    const float radius = ImGui::GetFontSize() * 3.0f;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 centre(p0.x + radius, p0.y + radius);
    ImGui::InvisibleButton("sphere", ImVec2(radius * 2, radius * 2));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddCircleFilled(centre, radius, IM_COL32(40, 40, 48, 255), 48);
    dl->AddCircle(centre, radius, IM_COL32(160, 160, 160, 255), 48);
    const float x = glm::dot(dir, right), y = glm::dot(dir, up), z = -glm::dot(dir, forward);
    const ImVec2 dot(centre.x + x * radius, centre.y - y * radius);
    if (z >= 0)
        dl->AddCircleFilled(dot, 5.0f, IM_COL32(255, 220, 120, 255));
    else
        dl->AddCircle(dot, 5.0f, IM_COL32(255, 220, 120, 255));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "drag: light direction seen from the camera (filled: in front)\n"
            "shift + drag: behind the object");
    if (ImGui::IsItemActive()) {
        const ImVec2 m = ImGui::GetIO().MousePos;
        float mx = (m.x - centre.x) / radius, my = -(m.y - centre.y) / radius;
        const float r2 = mx * mx + my * my;
        if (r2 > 0.999f) {
            const float s = std::sqrt(0.999f / r2);
            mx *= s;
            my *= s;
        }
        float mz = std::sqrt(std::max(0.0f, 1.0f - mx * mx - my * my));
        if (ImGui::GetIO().KeyShift) mz = -mz;
        const glm::vec3 world = glm::normalize(mx * right + my * up - mz * forward);
        Scene edited = scene;
        if (l.type == LightType::Directional)
            edited.lights[i].toLight = world;
        else
            edited.lights[i].position = c.target + world * glm::length(l.position - c.target);
        const json before = mDoc;
        mDoc["lights"] = sceneToJson(edited)["lights"];
        if (!applyDoc("light direction")) mDoc = before;
    }
}

void Viewer::panelSettings() {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, std::max(200.0f, io.DisplaySize.y - 196)),
                             ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Scene")) {
        ImGui::End();
        return;
    }
    if (ImGui::Checkbox("vsync", &mVsync)) glfwSwapInterval(mVsync ? 1 : 0);
    ImGui::SameLine();
    if (ImGui::Button("reset camera")) {
        mDoc["camera"] = mHomeCamera;
        applyDoc("reset camera");
    }
    ImGui::SameLine();
    ImGui::Checkbox("shortcuts", &mShowHelp);
    const auto& lights = mRenderer->scene().lights;
    if (!lights.empty() && ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (int i = 0; i < int(lights.size()); ++i) {
            ImGui::PushID(i);
            if (i % 3) ImGui::SameLine();
            ImGui::BeginGroup();
            ImGui::RadioButton(fmt::format("light {}", i).c_str(), &mSelectedLight, i);
            lightSphere(i);
            ImGui::EndGroup();
            ImGui::PopID();
        }
        ImGui::TextDisabled("right drag in the image turns the selected light");
    }
    if (ImGui::CollapsingHeader("Keys (from the scene key table)",
                                ImGuiTreeNodeFlags_DefaultOpen)) {
        json edited = mDoc;
        if (mEditor.draw(edited)) {
            // The image renders at the window's size: an edited render.width/height
            // resizes the window (a UV-space view stays square inside it).
            const RenderDesc& r = mRenderer->scene().render;
            const int w = edited["render"]["width"].get<int>();
            const int h = edited["render"]["height"].get<int>();
            if (w != r.width || h != r.height) glfwSetWindowSize(mWindow->handle(), w, h);
            mDoc = edited;
            // A failed parse keeps the edit in the panel (so it can be corrected) and the
            // previous scene on screen.
            applyDoc("edit");
        }
    }
    ImGui::End();
}

void Viewer::panelViews() {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 348, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 180), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Views")) {
        ImGui::End();
        return;
    }
    const std::string current = mRenderer->scene().render.view;
    auto button = [&](const std::string& name) {
        const bool on = name == current;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.8f, 0.45f, 0.2f, 1.0f));
        if (ImGui::SmallButton(name.c_str()) && !on) setView(name);
        if (on) ImGui::PopStyleColor();
        ImGui::SameLine();
    };
    ImGui::TextUnformatted("screen:");
    ImGui::SameLine();
    for (const char* v : {"final", "diffuse", "specular", "r", "g", "b"}) button(v);
    ImGui::NewLine();
    const Scene& scene = mRenderer->scene();
    const bool shadowed = std::any_of(scene.lights.begin(), scene.lights.end(),
                                      [](const LightDesc& l) { return l.shadow; });
    if (scene.render.transmission && shadowed) {
        ImGui::TextUnformatted("thin parts:");
        ImGui::SameLine();
        button("transmission");
        button("thickness");
        ImGui::NewLine();
    }
    // UV-space views show the full-resolution targets (LOD 0), whatever LOD the view uses.
    if (const auto lods = mRenderer->uvLods(0); !lods.empty()) {
        const UvTargets* uv = lods[0];
        ImGui::TextUnformatted("UV space:");
        ImGui::SameLine();
        button("irradiance");
        button("stretch");
        for (int k = 1; k < uv->plan.levelCount(); ++k) {
            if (k % 6 == 0) ImGui::NewLine();
            button(fmt::format("blur:{}", k));
        }
        ImGui::NewLine();
    } else {
        ImGui::TextDisabled("UV-space views: the first object's profile is none");
    }
    ImGui::Separator();
    ImGui::TextWrapped("%s", mProbe.empty() ? "probe: hover the image" : mProbe.c_str());
    ImGui::End();
}

void Viewer::panelTimings() {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 348, 196), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 350), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Timings")) {
        ImGui::End();
        return;
    }
    ImGui::TextWrapped("%s", mTimer->stalling()
                                 ? "CPU time around glFinish per pass (this driver's timer "
                                   "queries read 0; as dermis bench)"
                                 : "GL timer queries, a ring of 4 frames (read without waiting)");
    double total = 0.0;
    if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("ms");
        ImGui::TableSetupColumn("this frame");
        ImGui::TableHeadersRow();
        // The passes every full frame runs, and those only some frames need (animated
        // meshes, culling) when they ran.
        for (const char* pass : {"deform", "stretch", "shadow", "visibility", "irradiance",
                                 "blur chain", "composite", "output"}) {
            const auto& frame = mTimer->frame();
            const auto it =
                std::find_if(frame.begin(), frame.end(),
                             [&](const PassTimer::Sample& s) { return s.pass == pass; });
            const std::string_view name = pass;
            if ((name == "deform" || name == "stretch" || name == "visibility") &&
                !mTimer->ran(pass))
                continue;
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(pass);
            ImGui::TableNextColumn();
            if (it != frame.end()) {
                ImGui::Text("%.2f", it->ms());
                total += it->ms();
            } else {
                ImGui::TextDisabled("-");
            }
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(mTimer->ran(pass) ? "ran" : "reused");
        }
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted("total");
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", total);
        ImGui::EndTable();
    }
    // Culling and LOD of the first object as the last frame used them (a small readback).
    if (mRenderer->uvTargets(0)) {
        const Renderer::CullStats c = mRenderer->cullStats(0);
        ImGui::Text("object 0: irradiance %d², %.0f %% of its texels shaded", c.lodSizeTexels,
                    100.0 * c.shadedFraction);
    }
    if (!mFrameMsHistory.empty()) {
        const float last = mFrameMsHistory.back();
        const float maxMs = *std::max_element(mFrameMsHistory.begin(), mFrameMsHistory.end());
        ImGui::PlotLines(
            "##frame", mFrameMsHistory.data(), int(mFrameMsHistory.size()), 0,
            fmt::format("frame {:.1f} ms ({:.1f} fps)", last, last > 0 ? 1000.0f / last : 0.0f)
                .c_str(),
            0.0f, maxMs * 1.1f, ImVec2(ImGui::GetContentRegionAvail().x, 60));
        ImGui::PlotLines("##render", mRenderMsHistory.data(), int(mRenderMsHistory.size()), 0,
                         fmt::format("render {:.1f} ms", mRenderMsHistory.back()).c_str(), 0.0f,
                         maxMs * 1.1f, ImVec2(ImGui::GetContentRegionAvail().x, 40));
    }
    ImGui::Text("live GL objects (wrappers): %ld   GL errors: %d", gl::liveObjectCount(),
                gGlErrors.errors);
    ImGui::End();
}

void Viewer::panelProfile() {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 348, 554), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, std::max(160.0f, io.DisplaySize.y - 562)),
                             ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Profile")) {
        ImGui::End();
        return;
    }
    const Scene& scene = mRenderer->scene();
    std::string& material = mProfileMaterial;
    if (!scene.materials.count(material)) material = scene.objects.at(0).material;
    if (ImGui::BeginCombo("material", material.c_str())) {
        for (const auto& [name, m] : scene.materials)
            if (ImGui::Selectable(name.c_str(), name == material)) material = name;
        ImGui::EndCombo();
    }
    const physics::GaussianSum sum = scene.materials.at(material).profile.gaussians();
    if (sum.terms.empty()) {
        ImGui::TextDisabled("profile none: no subsurface blur");
    } else {
        // R(r) per channel (thick) and each term w_i G(v_i, r) (thin, its channel's colour),
        // log scale, r from 0 to 3 sigma of the widest term.
        const double rMax = 3.0 * std::sqrt(sum.terms.back().varianceMm2);
        const ImVec2 p0 = ImGui::GetCursorScreenPos();
        const ImVec2 size(ImGui::GetContentRegionAvail().x, 110);
        ImGui::InvisibleButton("plot", size);
        ImDrawList* dl = ImGui::GetWindowDrawList();
        dl->AddRectFilled(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(25, 25, 30, 255));
        const glm::dvec3 top = sum.evaluate(0.0);
        const double yMax = std::log10(std::max({top.x, top.y, top.z, 1e-12}));
        const double yMin = yMax - 5.0;
        auto toScreen = [&](double r, double value) {
            const double y = (std::log10(std::max(value, 1e-30)) - yMin) / (yMax - yMin);
            return ImVec2(p0.x + float(r / rMax) * size.x,
                          p0.y + size.y - float(std::clamp(y, 0.0, 1.0)) * size.y);
        };
        const ImU32 colours[3] = {IM_COL32(255, 90, 90, 255), IM_COL32(90, 230, 90, 255),
                                  IM_COL32(100, 140, 255, 255)};
        const int n = 96;
        for (int c = 0; c < 3; ++c) {
            for (const auto& t : sum.terms) {
                ImVec2 prev =
                    toScreen(0, t.weightsRgb[c] * physics::GaussianSum::gaussian(t.varianceMm2, 0));
                for (int i = 1; i <= n; ++i) {
                    const double r = rMax * i / n;
                    const ImVec2 p = toScreen(
                        r, t.weightsRgb[c] * physics::GaussianSum::gaussian(t.varianceMm2, r));
                    dl->AddLine(prev, p, (colours[c] & 0x00FFFFFF) | 0x50000000, 1.0f);
                    prev = p;
                }
            }
            ImVec2 prev = toScreen(0, sum.evaluate(0)[c]);
            for (int i = 1; i <= n; ++i) {
                const double r = rMax * i / n;
                const ImVec2 p = toScreen(r, sum.evaluate(r)[c]);
                dl->AddLine(prev, p, colours[c], 2.0f);
                prev = p;
            }
        }
        ImGui::Text("R(r), mm^-2, log10 %.1f .. %.1f; r 0 .. %.2f mm", yMin, yMax, rMax);
        const glm::dvec3 rd = sum.totalReflectance();
        ImGui::Text("R_d = (%.3f, %.3f, %.3f), %zu terms", rd.x, rd.y, rd.z, sum.terms.size());
    }
    json& profile = mDoc["materials"][material]["profile"];
    if (profile.is_object() && profile.contains("gaussians")) {
        bool changed = false;
        json& terms = profile["gaussians"];
        for (size_t i = 0; i < terms.size(); ++i) {
            ImGui::PushID(int(i));
            double v = terms[i]["variance_mm2"].get<double>();
            ImGui::SetNextItemWidth(80);
            const double lo = 1e-6, hi = 100.0;
            if (ImGui::DragScalar("v mm2", ImGuiDataType_Double, &v,
                                  float(std::max(v * 0.01, 1e-5)), &lo, &hi, "%.4g",
                                  ImGuiSliderFlags_AlwaysClamp)) {
                terms[i]["variance_mm2"] = v;
                changed = true;
            }
            ImGui::SameLine();
            double w[3] = {terms[i]["weights"][0].get<double>(),
                           terms[i]["weights"][1].get<double>(),
                           terms[i]["weights"][2].get<double>()};
            const double wlo = 0.0, whi = 10.0;
            if (ImGui::DragScalarN("w", ImGuiDataType_Double, w, 3, 0.002f, &wlo, &whi, "%.3f",
                                   ImGuiSliderFlags_AlwaysClamp)) {
                terms[i]["weights"] = {w[0], w[1], w[2]};
                changed = true;
            }
            ImGui::PopID();
        }
        if (changed) applyDoc("profile term");
    } else if (profile.is_string() && profile.get<std::string>() != "none") {
        if (ImGui::Button("edit the preset's terms")) {
            profile = profileToJson(sum);
            applyDoc("profile as terms");
        }
    }
    ImGui::InputText("##fit", &mFitPath);
    ImGui::SameLine();
    if (ImGui::Button("load fit --json")) {
        const json before = mDoc;
        try {
            std::ifstream in(mFitPath, std::ios::binary);
            if (!in) throw Error("{}: cannot open", mFitPath);
            json j = json::parse(in, nullptr, true, true);
            if (!j.is_object() || !j.contains("gaussians"))
                throw Error("{}: not a `dermis fit --json` profile (no \"gaussians\")", mFitPath);
            mDoc["materials"][material]["profile"] = j;
            if (!applyDoc(mFitPath)) mDoc = before;
        } catch (const std::exception& e) {
            reportError(e.what());
        }
    }
    ImGui::End();
}

void Viewer::panelFiles() {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(8, io.DisplaySize.y - 178), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 170), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Files")) {
        ImGui::End();
        return;
    }
    ImGui::TextWrapped("scene: %s", mSceneFile.empty() ? "built-in" : mSceneFile.string().c_str());
    ImGui::Checkbox("reload when the file changes", &mWatch);
    ImGui::InputText("##open", &mOpenPath);
    ImGui::SameLine();
    if (ImGui::Button("open") && !mOpenPath.empty()) openFile(mOpenPath);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "a scene or fit profile (.json), mesh (.glb .gltf .obj) or HDR\n"
            "(.hdr); or drop the file on the window");
    ImGui::InputText("##save", &mSavePath);
    ImGui::SameLine();
    if (ImGui::Button("save scene")) saveScene(mSavePath);
    ImGui::InputText("##shot", &mShotPath);
    ImGui::SameLine();
    if (ImGui::Button("screenshot")) screenshot(mShotPath);
    ImGui::End();
}

void Viewer::helpOverlay() {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("Shortcuts", &mShowHelp,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::BeginTable("keys", 2)) {
            for (const auto& [key, what] : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(key);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(what);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

void Viewer::drawPanels() {
    if (mShowHelp) helpOverlay();
    if (!mError.empty()) {
        const ImGuiIO& io = ImGui::GetIO();
        ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y - 8),
                                ImGuiCond_Always, ImVec2(0.5f, 1.0f));
        ImGui::SetNextWindowSize(ImVec2(std::min(io.DisplaySize.x - 16, 720.0f), 0));
        ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.45f, 0.08f, 0.08f, 0.92f));
        ImGui::Begin("Error", nullptr,
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
        ImGui::TextWrapped("%s", mError.c_str());
        if (ImGui::SmallButton("dismiss")) mError.clear();
        ImGui::End();
        ImGui::PopStyleColor();
    }
    if (!mShowGui) return;
    panelSettings();
    panelViews();
    panelTimings();
    panelProfile();
    panelFiles();
}

void Viewer::scriptBeforeFrame() {
    while (mStep < mScript.size()) {
        ScriptStep& s = mScript[mStep];
        switch (s.kind) {
            case ScriptStep::Kind::Set:
                for (const auto& a : s.assignments) setKey(a);
                ++mStep;
                continue;
            case ScriptStep::Kind::Gui:
                mShowGui = s.flag;
                ++mStep;
                continue;
            case ScriptStep::Kind::Open:
                // A bad file is reported in the GUI (and the stats), as a drop would be.
                openFile(s.path);
                ++mStep;
                continue;
            case ScriptStep::Kind::Vsync:
                mVsync = s.flag;
                glfwSwapInterval(mVsync ? 1 : 0);
                ++mStep;
                continue;
            case ScriptStep::Kind::Orbit:
            case ScriptStep::Kind::MoveLight:
            case ScriptStep::Kind::Wait: {
                if (mStepFramesLeft < 0) mStepFramesLeft = s.frames;
                if (mStepFramesLeft == 0) {
                    mStepFramesLeft = -1;
                    ++mStep;
                    continue;
                }
                if (s.kind == ScriptStep::Kind::Orbit) {
                    Scene scene = mRenderer->scene();
                    orbit(scene.camera, s.yawDeg, s.pitchDeg);
                    mDoc["camera"] = sceneToJson(scene)["camera"];
                    if (!applyDoc(s.label)) throw Error("{}", mError);
                } else if (s.kind == ScriptStep::Kind::MoveLight) {
                    Scene scene = mRenderer->scene();
                    if (s.light >= int(scene.lights.size()))
                        throw Error("{}: the scene has no light {}", s.label, s.light);
                    LightDesc& l = scene.lights[s.light];
                    if (l.type == LightType::Directional) {
                        l.toLight = turnDirection(scene.camera, l.toLight, s.yawDeg, s.pitchDeg);
                    } else {  // as the right drag: the position about the camera's target
                        const glm::vec3 off = l.position - scene.camera.target;
                        l.position = scene.camera.target +
                                     turnDirection(scene.camera, off, s.yawDeg, s.pitchDeg) *
                                         glm::length(off);
                    }
                    mDoc["lights"] = sceneToJson(scene)["lights"];
                    if (!applyDoc(s.label)) throw Error("{}", mError);
                }
                return;  // this frame belongs to the step
            }
            default:
                return;  // after-render steps
        }
    }
}

void Viewer::scriptAfterRender() {
    if (mStep >= mScript.size()) return;
    const ScriptStep& s = mScript[mStep];
    if ((s.kind == ScriptStep::Kind::Orbit || s.kind == ScriptStep::Kind::MoveLight ||
         s.kind == ScriptStep::Kind::Wait) &&
        mStepFramesLeft > 0 && --mStepFramesLeft == 0) {
        mStepFramesLeft = -1;
        ++mStep;
    }
}

// Steps that act on the frame just drawn (before the swap, so the window screenshot has
// the panels). Returns false when the script is over.
bool Viewer::scriptPostSteps() {
    while (mStep < mScript.size()) {
        const ScriptStep& s = mScript[mStep];
        switch (s.kind) {
            case ScriptStep::Kind::Screenshot:
                screenshot(s.path);
                break;
            case ScriptStep::Kind::WindowScreenshot:
                windowScreenshot(s.path);
                break;
            case ScriptStep::Kind::SaveScene:
                saveScene(s.path);
                break;
            case ScriptStep::Kind::Stats:
                writeStats(s.path);
                break;
            case ScriptStep::Kind::Quit:
                if (s.flag) return false;
                break;
            default:
                return true;
        }
        ++mStep;
    }
    return false;
}

int Viewer::run() {
    GLFWwindow* win = mWindow->handle();
    mLastFrameStart = Clock::now();
    while (!glfwWindowShouldClose(win) && !mQuit) {
        const auto frameStart = Clock::now();
        const double frameMs =
            std::chrono::duration<double, std::milli>(frameStart - mLastFrameStart).count();
        mLastFrameStart = frameStart;
        glfwPollEvents();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();

        int fbW = 0, fbH = 0;
        glfwGetFramebufferSize(win, &fbW, &fbH);
        std::string stepLabel;
        if (mScripted) {
            scriptBeforeFrame();
            if (mStep < mScript.size()) stepLabel = mScript[mStep].label;
        } else {
            handleInput();
            watchFile();
        }
        fitRenderSize(fbW, fbH);

        const auto renderStart = Clock::now();
        mRenderer->render(mTimer.get());
        // Scripts measure each frame's work to its end; interactively the timer's ring
        // reads the times without waiting.
        if (mScripted) glFinish();
        const double renderMs =
            std::chrono::duration<double, std::milli>(Clock::now() - renderStart).count();

        drawImage(fbW, fbH);
        drawPanels();
        ImGui::Render();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fbW, fbH);
        glDisable(GL_FRAMEBUFFER_SRGB);
        glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        FrameRecord rec;
        rec.index = mFrameIndex++;
        rec.passes = mTimer->ran();
        rec.renderMs = renderMs;
        rec.frameMs = rec.index == 0 ? 0.0 : frameMs;
        rec.liveObjects = gl::liveObjectCount();
        rec.step = stepLabel;
        mFrames.push_back(rec);
        mFrameMsHistory.push_back(float(rec.frameMs));
        mRenderMsHistory.push_back(float(renderMs));
        if (mFrameMsHistory.size() > 240) {
            mFrameMsHistory.erase(mFrameMsHistory.begin());
            mRenderMsHistory.erase(mRenderMsHistory.begin());
        }
        if (!mScripted && mFrames.size() > 4096) mFrames.erase(mFrames.begin());

        bool keepGoing = true;
        if (mScripted) {
            scriptAfterRender();
            keepGoing = scriptPostSteps();
        }
        glfwSwapBuffers(win);
        if (!keepGoing) break;
    }
    return 0;
}

}  // namespace

int runViewer(const ViewerOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace dermis::viewer
