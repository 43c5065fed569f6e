#pragma once
// Text escaped for XML and HTML content and attribute values (the fit plot's SVG, the
// gallery's page): & < > " become entities.
#include <string>

namespace dermis::tools {

inline std::string xmlEscape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '&':
                out += "&amp;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

}  // namespace dermis::tools
