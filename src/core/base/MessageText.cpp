#include "dermis/base/MessageText.h"

#include <fmt/format.h>

namespace dermis::base {

std::string oneLineText(std::string_view text, size_t maxChars) {
    std::string out;
    for (const unsigned char c : text) {
        if (out.size() >= maxChars) {
            out += "...";
            break;
        }
        if (c == '\n')
            out += "\\n";
        else if (c == '\r')
            out += "\\r";
        else if (c == '\t')
            out += "\\t";
        else if (c < 0x20 || c == 0x7f)
            out += fmt::format("\\x{:02x}", c);
        else
            out += static_cast<char>(c);
    }
    return out;
}

std::string quotedInput(std::string_view text, size_t maxChars) {
    return "'" + oneLineText(text, maxChars) + "'";
}

std::string displayPath(const std::filesystem::path& path) {
    return oneLineText(path.native());
}

}  // namespace dermis::base
