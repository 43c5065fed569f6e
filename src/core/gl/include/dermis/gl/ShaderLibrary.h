#pragma once
// GLSL sources embedded at build time (cmake/EmbedShaders.cmake) or, for the viewer's
// hot reload, read from the source tree. `#include "path.glsl"` (relative to shaders/)
// is expanded here; every piece gets a `#line` directive that encodes the file in the
// line number (file K, line N → K·100000 + N, because Mesa ignores `#line N K`'s source
// number), so a driver message "0:100012(3): error" is rewritten to
// "common/material.glsl:12(3): error".
#include <filesystem>
#include <string>
#include <vector>

namespace dermis::gl {

struct EmbeddedShader {
    const char* path;  // relative to shaders/, e.g. "composite/composite.frag"
    const char* source;
};
const std::vector<EmbeddedShader>& embeddedShaders();  // generated

struct ExpandedSource {
    std::string text;                // ready for glShaderSource
    std::vector<std::string> files;  // files[K] is the file behind lines K·100000 + N
};

class ShaderLibrary {
public:
    // Uses the embedded copies; `overrideDir` (if non-empty) is searched first, which
    // is how the viewer reloads edited shaders without rebuilding. `extra`: a tool's own
    // embedded shaders (dermis_embed_shaders(... FUNCTION name), e.g. bench/shaders),
    // searched after `overrideDir` and before the library's; they may include the library's.
    explicit ShaderLibrary(std::filesystem::path overrideDir = {},
                           std::vector<EmbeddedShader> extra = {});
    // Expands includes and prepends `#version 450 core` plus `defines` (one per line,
    // "NAME VALUE"). Throws dermis::Error for a missing file or include cycle.
    ExpandedSource expand(const std::string& path,
                          const std::vector<std::string>& defines = {}) const;
    std::string source(const std::string& path) const;
    // Rewrites "S:LINE(COL)" (Mesa) / "S(LINE)" (NVIDIA) prefixes in a driver log to file:line.
    static std::string annotateLog(const std::string& log, const std::vector<std::string>& files);

private:
    std::filesystem::path mOverrideDir;
    std::vector<EmbeddedShader> mExtra;
};

}  // namespace dermis::gl
