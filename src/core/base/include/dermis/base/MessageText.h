#pragma once
// Text quoted in dermis::Error messages, which are one line (README §Commands): file names
// and input (a value, a token from a file) with their control characters escaped, and
// input clipped so that a hostile file cannot turn one message into a megabyte.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace dermis::base {

// `text` with '\n', '\r' and '\t' written as \n, \r, \t and other control bytes as \xNN;
// longer than `maxChars`: the first `maxChars` characters and "...".
std::string oneLineText(std::string_view text, size_t maxChars = std::string_view::npos);

// 'text' for a message: oneLineText clipped to 80 characters, in single quotes.
std::string quotedInput(std::string_view text, size_t maxChars = 80);

// A file name for a message: whole (never shortened, the message must name the file),
// control characters escaped as oneLineText does.
std::string displayPath(const std::filesystem::path& path);

}  // namespace dermis::base
