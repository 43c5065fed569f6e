#pragma once
// An immutable-storage buffer object (glNamedBufferStorage), labelled.
#include <cstddef>
#include <string_view>

#include "dermis/gl/Object.h"

namespace dermis::gl {

class Buffer : public Object<detail::deleteBuffer> {
public:
    Buffer() = default;
    // `flags`: glNamedBufferStorage's (GL_DYNAMIC_STORAGE_BIT to allow update()).
    Buffer(size_t bytes, const void* data, GLbitfield flags, std::string_view label);
    size_t bytes() const { return mBytes; }
    void update(size_t offset, size_t bytes, const void* data);

private:
    size_t mBytes = 0;
};

}  // namespace dermis::gl
