#pragma once
// A vertex array object (glCreateVertexArrays), labelled. An empty one serves the
// full-screen triangle, whose vertices come from gl_VertexID.
#include <string_view>

#include "dermis/gl/Object.h"

namespace dermis::gl {

class VertexArray : public Object<detail::deleteVertexArray> {
public:
    VertexArray() = default;
    explicit VertexArray(std::string_view label);
};

}  // namespace dermis::gl
