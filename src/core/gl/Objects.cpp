// The small wrappers (vertex array, sampler, query) and the label helper.
#include "dermis/base/Error.h"
#include "dermis/gl/Debug.h"
#include "dermis/gl/Query.h"
#include "dermis/gl/Sampler.h"
#include "dermis/gl/VertexArray.h"

namespace dermis::gl {

void setLabel(GLenum identifier, GLuint id, std::string_view label) {
    if (id && !label.empty())
        glObjectLabel(identifier, id, static_cast<GLsizei>(label.size()), label.data());
}

void checkError(std::string_view what) {
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw Error("{}: OpenGL error 0x{:x}", what, err);
}

namespace {
GLuint createVertexArray() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    return id;
}
GLuint createSampler(GLenum minFilter, GLenum magFilter, GLenum wrap) {
    GLuint id = 0;
    glCreateSamplers(1, &id);
    glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
    glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
    return id;
}
GLuint createQuery(GLenum target) {
    GLuint id = 0;
    glCreateQueries(target, 1, &id);
    return id;
}
}  // namespace

VertexArray::VertexArray(std::string_view label) : Object(createVertexArray()) {
    setLabel(GL_VERTEX_ARRAY, id(), label);
}

Sampler::Sampler(GLenum minFilter, GLenum magFilter, GLenum wrap, std::string_view label)
    : Object(createSampler(minFilter, magFilter, wrap)) {
    setLabel(GL_SAMPLER, id(), label);
}

Query::Query(GLenum target, std::string_view label) : Object(createQuery(target)) {
    setLabel(GL_QUERY, id(), label);
}

}  // namespace dermis::gl
