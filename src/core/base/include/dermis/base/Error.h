#pragma once
// Error policy (after Falcor): DERMIS_ASSERT for programmer mistakes,
// dermis::Error for bad input or environment (asset loads, shader builds, context
// creation), return values for failures that are expected.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace dermis {

// Thrown for bad input or a bad environment. The message is one line that names the
// file or object and the problem, e.g. "head.json: objects[0].mesh: file not found".
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
    template <typename... Args>
    explicit Error(fmt::format_string<Args...> f, Args&&... args)
        : std::runtime_error(fmt::format(f, std::forward<Args>(args)...)) {}
};

}  // namespace dermis

#define DERMIS_ASSERT(cond)                                                                   \
    do {                                                                                      \
        if (!(cond)) {                                                                        \
            std::fprintf(stderr, "%s:%d: assertion failed: %s\n", __FILE__, __LINE__, #cond); \
            std::abort();                                                                     \
        }                                                                                     \
    } while (0)
