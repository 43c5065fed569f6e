#include "dermis/gl/Program.h"

#include <glm/gtc/type_ptr.hpp>
#include <regex>

#include "dermis/base/Error.h"

namespace dermis::gl {

namespace {
// A compiled shader stage, owned until the program links.
class ShaderObject : public Object<detail::deleteShader> {
public:
    explicit ShaderObject(GLuint id) : Object(id) {}
};

std::string oneLine(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\0')) s.pop_back();
    for (auto& c : s)
        if (c == '\n') c = ';';
    return s;
}

#ifdef NDEBUG
bool gStrictUniforms = false;
#else
bool gStrictUniforms = true;
#endif

// `uniform [type] name[...];` declarations, including those behind a layout qualifier.
void collectUniforms(const std::string& text, std::unordered_set<std::string>& names) {
    static const std::regex kUniform(R"(\buniform\s+\w+\s+(\w+)\s*(\[[^\]]*\])?\s*;)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), kUniform);
         it != std::sregex_iterator(); ++it)
        names.insert((*it)[1].str());
}

ShaderObject compile(const ShaderLibrary& lib, GLenum stage, const std::string& path,
                     const std::vector<std::string>& defines, const std::string& label,
                     std::unordered_set<std::string>& uniforms) {
    ExpandedSource src = lib.expand(path, defines);
    collectUniforms(src.text, uniforms);
    ShaderObject shader(glCreateShader(stage));
    const char* text = src.text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = 0;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &len);
        std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
        glGetShaderInfoLog(shader.id(), len, nullptr, log.data());
        throw Error("shader {} (program '{}') failed to compile: {}", path, label,
                    oneLine(ShaderLibrary::annotateLog(log, src.files)));
    }
    setLabel(GL_SHADER, shader.id(), path);
    return shader;
}
}  // namespace

void setStrictUniformChecks(bool on) {
    gStrictUniforms = on;
}
bool strictUniformChecks() {
    return gStrictUniforms;
}

Program::Program(const ShaderLibrary& library, const ProgramDesc& desc)
    : Object(glCreateProgram()), mLabel(desc.label) {
    Program& p = *this;
    std::vector<ShaderObject> shaders;
    if (!desc.compute.empty()) {
        shaders.push_back(
            compile(library, GL_COMPUTE_SHADER, desc.compute, desc.defines, desc.label, mDeclared));
    } else {
        shaders.push_back(
            compile(library, GL_VERTEX_SHADER, desc.vertex, desc.defines, desc.label, mDeclared));
        if (!desc.fragment.empty())
            shaders.push_back(compile(library, GL_FRAGMENT_SHADER, desc.fragment, desc.defines,
                                      desc.label, mDeclared));
    }
    for (auto& s : shaders) glAttachShader(p.id(), s.id());
    glLinkProgram(p.id());
    for (auto& s : shaders) glDetachShader(p.id(), s.id());
    GLint ok = 0;
    glGetProgramiv(p.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(p.id(), GL_INFO_LOG_LENGTH, &len);
        std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
        glGetProgramInfoLog(p.id(), len, nullptr, log.data());
        throw Error("program '{}' ({} + {}) failed to link: {}", desc.label,
                    desc.compute.empty() ? desc.vertex : desc.compute, desc.fragment, oneLine(log));
    }
    setLabel(GL_PROGRAM, p.id(), desc.label);
}

GLint Program::location(const char* name) const {
    auto it = mLocations.find(name);
    if (it != mLocations.end()) return it->second;
    if (gStrictUniforms && !mDeclared.contains(name))
        throw Error("program '{}': sets uniform '{}', which none of its shaders declares", mLabel,
                    name);
    GLint loc = glGetUniformLocation(id(), name);
    mLocations.emplace(name, loc);
    return loc;
}

void Program::set(const char* n, const glm::vec2& v) const {
    glProgramUniform2fv(id(), location(n), 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::vec3& v) const {
    glProgramUniform3fv(id(), location(n), 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::vec4& v) const {
    glProgramUniform4fv(id(), location(n), 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::mat4& v) const {
    glProgramUniformMatrix4fv(id(), location(n), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::setArray(const char* n, const float* v, int c) const {
    glProgramUniform1fv(id(), location(n), c, v);
}
void Program::setArray(const char* n, const glm::vec3* v, int c) const {
    glProgramUniform3fv(id(), location(n), c, glm::value_ptr(v[0]));
}
void Program::setArray(const char* n, const glm::vec4* v, int c) const {
    glProgramUniform4fv(id(), location(n), c, glm::value_ptr(v[0]));
}
void Program::setArray(const char* n, const glm::mat4* v, int c) const {
    glProgramUniformMatrix4fv(id(), location(n), c, GL_FALSE, glm::value_ptr(v[0]));
}

}  // namespace dermis::gl
