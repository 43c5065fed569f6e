// The rendered image behind the panels, and the probe: the values under the cursor.
#include <epoxy/gl.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>

#include "dermis/gl/Texture.h"
#include "dermis/render/Renderer.h"
#include "dermis/scene/View.h"
#include "viewer/panels/Panels.h"
#include "viewer/session/ViewerState.h"

namespace dermis::viewer::detail {

// The output's bytes (sRGB-encoded already) copied raw into an RGBA8 texture, which ImGui
// draws unconverted into the (non-sRGB-converting) default framebuffer: the window shows
// exactly the bytes a screenshot writes.
void drawImage(ViewerState& state, int fbWidth, int fbHeight) {
    const gl::Texture& out = state.renderer->outputTexture();
    if (!state.display || state.display.width() != out.width() ||
        state.display.height() != out.height()) {
        state.display =
            gl::Texture({.internalFormat = GL_RGBA8, .width = out.width(), .height = out.height()},
                        "viewer display");
        state.display.setFilter(GL_NEAREST, GL_NEAREST);
    }
    glCopyImageSubData(out.id(), GL_TEXTURE_2D, 0, 0, 0, 0, state.display.id(), GL_TEXTURE_2D, 0, 0,
                       0, 0, out.width(), out.height(), 1);
    const ImGuiIO& io = ImGui::GetIO();
    // Window coordinates (ImGui) vs framebuffer pixels (HiDPI): scale by the ratio.
    const float sx = io.DisplayFramebufferScale.x > 0 ? io.DisplayFramebufferScale.x : 1.0f;
    const float sy = io.DisplayFramebufferScale.y > 0 ? io.DisplayFramebufferScale.y : 1.0f;
    const float x0 = 0.5f * float(fbWidth - out.width()) / sx;
    const float y0 = 0.5f * float(fbHeight - out.height()) / sy;
    ImageRect& rect = state.imageRect;
    rect = {x0, y0, x0 + float(out.width()) / sx, y0 + float(out.height()) / sy};
    ImGui::GetBackgroundDrawList()->AddImage(
        reinterpret_cast<ImTextureID>(static_cast<intptr_t>(state.display.id())), ImVec2(x0, y0),
        ImVec2(rect.x1, rect.y1), ImVec2(0, 1), ImVec2(1, 0));

    // The probe: the linear value under the cursor (a one-texel read, only while hovering).
    state.probe.clear();
    const ImVec2 m = io.MousePos;
    if (io.WantCaptureMouse || m.x < rect.x0 || m.y < rect.y0 || m.x >= rect.x1 || m.y >= rect.y1)
        return;
    const int px = std::clamp(int((m.x - x0) * sx), 0, out.width() - 1);
    const int py = std::clamp(int((m.y - y0) * sy), 0, out.height() - 1);
    const int glY = out.height() - 1 - py;
    float v[4] = {};
    uint8_t b[4] = {};
    const ScreenTargets& screen = state.renderer->screen();
    glGetTextureSubImage(screen.hdr.id(), 0, px, glY, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof v, v);
    glGetTextureSubImage(out.id(), 0, px, glY, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sizeof b, b);
    const auto view = parseView(state.renderer->scene().render.view);
    if (view && view->isUvSpace()) {
        const float u = (float(px) + 0.5f) / float(out.width());
        const float vv = (float(glY) + 0.5f) / float(out.height());
        const int size = state.renderer->scene().render.irradianceSize;
        state.probe = fmt::format(
            "uv ({:.4f}, {:.4f})  texel ({}, {})\nvalue ({:.5g}, {:.5g}, {:.5g}, "
            "a {:.4g})  shown as sRGB ({}, {}, {})",
            u, vv, int(u * size), int(vv * size), v[0], v[1], v[2], v[3], b[0], b[1], b[2]);
    } else {
        state.probe = fmt::format(
            "pixel ({}, {})\nlinear radiance ({:.5g}, {:.5g}, {:.5g})  output "
            "sRGB ({}, {}, {})",
            px, py, v[0], v[1], v[2], b[0], b[1], b[2]);
    }
}

}  // namespace dermis::viewer::detail
