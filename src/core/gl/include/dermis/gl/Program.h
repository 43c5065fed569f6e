#pragma once
// A linked GLSL program built from ShaderLibrary sources. Compile and link errors throw
// dermis::Error with the shader's file name and the driver log. Setting a uniform that
// none of the program's shaders declares is a programming error: with strict uniform
// checks on (debug builds, and the GPU tests) it throws naming the program and the name;
// a declared uniform the compiler optimised away is silently skipped.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "dermis/gl/Object.h"
#include "dermis/gl/ShaderLibrary.h"

namespace dermis::gl {

struct ProgramDesc {
    std::string label{};
    std::string vertex{};    // path under shaders/, e.g. "irradiance/uv_space.vert"
    std::string fragment{};  // may be empty for depth-only programs
    std::string compute{};   // compute-only program when set
    std::vector<std::string> defines{};
};

// Strict uniform checks: on by default in builds without NDEBUG.
void setStrictUniformChecks(bool on);
bool strictUniformChecks();

class Program : public Object<detail::deleteProgram> {
public:
    Program() = default;
    Program(const ShaderLibrary& library, const ProgramDesc& desc);
    void use() const { glUseProgram(id()); }
    // -1 when the uniform is optimised away (setting it is then a no-op); see above for
    // names no shader declares.
    GLint location(const char* name) const;
    // Names declared with `uniform` in the program's expanded sources.
    const std::unordered_set<std::string>& declaredUniforms() const { return mDeclared; }
    void set(const char* name, int v) const { glProgramUniform1i(id(), location(name), v); }
    void set(const char* name, float v) const { glProgramUniform1f(id(), location(name), v); }
    void set(const char* name, const glm::vec2& v) const;
    void set(const char* name, const glm::vec3& v) const;
    void set(const char* name, const glm::vec4& v) const;
    void set(const char* name, const glm::mat4& v) const;
    void setArray(const char* name, const float* v, int count) const;
    void setArray(const char* name, const glm::vec3* v, int count) const;
    void setArray(const char* name, const glm::vec4* v, int count) const;
    void setArray(const char* name, const glm::mat4* v, int count) const;
    const std::string& label() const { return mLabel; }

private:
    std::string mLabel;
    std::unordered_set<std::string> mDeclared;
    mutable std::unordered_map<std::string, GLint> mLocations;
};

}  // namespace dermis::gl
