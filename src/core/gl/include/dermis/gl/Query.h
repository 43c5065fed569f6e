#pragma once
// A query object (timer queries for the pass timer).
#include <string_view>

#include "dermis/gl/Object.h"

namespace dermis::gl {

class Query : public Object<detail::deleteQuery> {
public:
    Query() = default;
    Query(GLenum target, std::string_view label);
};

}  // namespace dermis::gl
