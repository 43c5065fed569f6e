#pragma once
// Move-only ownership of one OpenGL object name (after Magnum's GL wrappers): the
// empty state holds 0, moving transfers the name, destruction deletes it. Only this
// layer calls glCreate*/glDelete*. Destructors never fail. The typed wrappers (one
// header each: Texture, Buffer, Framebuffer, Program, VertexArray, Sampler, Query) are
// built by their constructors; a default-constructed wrapper is empty.
#include <epoxy/gl.h>

#include <atomic>
#include <string_view>
#include <utility>

namespace dermis::gl {

namespace detail {
inline std::atomic<long> gLiveObjects{0};
}  // namespace detail
// GL objects currently owned by wrappers, all kinds together: what a leak check counts
// (a renderer that renders and re-sets scenes must keep it constant).
inline long liveObjectCount() {
    return detail::gLiveObjects.load(std::memory_order_relaxed);
}

// Attaches a KHR_debug label so RenderDoc and driver messages show our names.
void setLabel(GLenum identifier, GLuint id, std::string_view label);

template <void (*Delete)(GLuint)>
class Object {
public:
    Object() = default;
    ~Object() { reset(); }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    Object(Object&& other) noexcept : mId(std::exchange(other.mId, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            mId = std::exchange(other.mId, 0);
        }
        return *this;
    }
    GLuint id() const { return mId; }
    explicit operator bool() const { return mId != 0; }
    // Gives up ownership without deleting (for handing a name to foreign code).
    GLuint release() {
        if (mId) detail::gLiveObjects.fetch_sub(1, std::memory_order_relaxed);
        return std::exchange(mId, 0);
    }
    void reset() {
        if (mId) {
            Delete(mId);
            detail::gLiveObjects.fetch_sub(1, std::memory_order_relaxed);
        }
        mId = 0;
    }

protected:
    // Takes ownership of a name the derived constructor created.
    explicit Object(GLuint id) : mId(id) {
        if (mId) detail::gLiveObjects.fetch_add(1, std::memory_order_relaxed);
    }

private:
    GLuint mId = 0;
};

namespace detail {
inline void deleteTexture(GLuint id) {
    glDeleteTextures(1, &id);
}
inline void deleteBuffer(GLuint id) {
    glDeleteBuffers(1, &id);
}
inline void deleteFramebuffer(GLuint id) {
    glDeleteFramebuffers(1, &id);
}
inline void deleteProgram(GLuint id) {
    glDeleteProgram(id);
}
inline void deleteShader(GLuint id) {
    glDeleteShader(id);
}
inline void deleteVertexArray(GLuint id) {
    glDeleteVertexArrays(1, &id);
}
inline void deleteSampler(GLuint id) {
    glDeleteSamplers(1, &id);
}
inline void deleteQuery(GLuint id) {
    glDeleteQueries(1, &id);
}
}  // namespace detail

}  // namespace dermis::gl
