#pragma once
// The nesting limit of every JSON document dermis reads: scene files, `--set` values,
// `dermis fit` parameter files and glTF files (docs/scene-format.md, "Limits").
// nlohmann::json parses iteratively, but copying, comparing and walking a document
// recurse, and memory per level adds up: a file of 100,000 '[' must fail at once with
// one line, not overflow the stack or run out of memory. The check runs in the parser's
// callback, so it fires before the deep levels are built.
#include <nlohmann/json.hpp>
#include <string>

#include "dermis/base/Error.h"

namespace dermis::base {

inline constexpr int kMaxJsonDepth = 256;  // arrays and objects, the outermost one is level 1

// For nlohmann::json::parse's callback (its `depth` argument counts the containers around
// the event): throws Error "<label>: arrays and objects are nested more than 256 levels
// deep" when `event` opens a container beyond kMaxJsonDepth.
inline void checkJsonDepth(int depth, nlohmann::json::parse_event_t event,
                           const std::string& label) {
    if ((event == nlohmann::json::parse_event_t::object_start ||
         event == nlohmann::json::parse_event_t::array_start) &&
        depth >= kMaxJsonDepth)
        throw Error("{}: arrays and objects are nested more than {} levels deep", label,
                    kMaxJsonDepth);
}

// JSON text parsed with the nesting limit (comments allowed when `ignoreComments`).
// Parse errors throw nlohmann::json::parse_error as json::parse does.
inline nlohmann::json parseJsonBounded(const std::string& text, const std::string& label,
                                       bool ignoreComments = false) {
    return nlohmann::json::parse(
        text,
        [&label](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
            checkJsonDepth(depth, event, label);
            return true;
        },
        /*allow_exceptions=*/true, ignoreComments);
}

}  // namespace dermis::base
