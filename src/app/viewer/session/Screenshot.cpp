// The viewer's screenshots: the rendered image as `dermis render` writes it, and the window.
#include "viewer/session/Screenshot.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/base/MessageText.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/render/Renderer.h"
#include "viewer/session/ViewerActions.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer::detail {

namespace fs = std::filesystem;

void screenshot(ViewerState& state, const fs::path& file) {
    try {
        if (base::lowerExtension(file) != ".png")  // a .jpg name would hold PNG bytes
            throw Error("{}: screenshots are written as PNG; name the file .png",
                        base::displayPath(file));
        io::writePng(file, state.renderer->readOutput8());  // the encoding `dermis render` writes
        std::fprintf(stderr, "dermis view: wrote %s\n", file.string().c_str());
    } catch (const Error& e) {
        if (state.scripted) throw;  // the run ends with this message, printed once
        reportError(state, e.what());
    }
}

void windowScreenshot(GLFWwindow* window, const fs::path& file) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    std::vector<uint8_t> gl(size_t(w) * h * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, gl.data());
    Image8 img;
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

}  // namespace dermis::viewer::detail
