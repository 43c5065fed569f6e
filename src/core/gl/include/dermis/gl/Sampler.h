#pragma once
// A sampler object: filtering and wrapping that override a texture's own while bound.
#include <string_view>

#include "dermis/gl/Object.h"

namespace dermis::gl {

class Sampler : public Object<detail::deleteSampler> {
public:
    Sampler() = default;
    Sampler(GLenum minFilter, GLenum magFilter, GLenum wrap, std::string_view label);
};

}  // namespace dermis::gl
