#include "dermis/gl/Buffer.h"

#include "dermis/base/Error.h"

namespace dermis::gl {

namespace {
GLuint createBuffer(size_t bytes, const void* data, GLbitfield flags) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    glNamedBufferStorage(id, static_cast<GLsizeiptr>(bytes), data, flags);
    return id;
}
}  // namespace

Buffer::Buffer(size_t bytes, const void* data, GLbitfield flags, std::string_view label)
    : Object(createBuffer(bytes, data, flags)), mBytes(bytes) {
    setLabel(GL_BUFFER, id(), label);
}

void Buffer::update(size_t offset, size_t bytes, const void* data) {
    DERMIS_ASSERT(offset + bytes <= mBytes);
    glNamedBufferSubData(id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

}  // namespace dermis::gl
