#include "dermis/gl/ShaderLibrary.h"

#include <fstream>
#include <regex>
#include <sstream>

#include "dermis/base/Error.h"

namespace dermis::gl {

ShaderLibrary::ShaderLibrary(std::filesystem::path overrideDir, std::vector<EmbeddedShader> extra)
    : mOverrideDir(std::move(overrideDir)), mExtra(std::move(extra)) {}

std::string ShaderLibrary::source(const std::string& path) const {
    if (!mOverrideDir.empty()) {
        std::ifstream in(mOverrideDir / path, std::ios::binary);
        if (in) {
            std::stringstream ss;
            ss << in.rdbuf();
            return ss.str();
        }
    }
    for (const auto& s : mExtra)
        if (path == s.path) return s.source;
    for (const auto& s : embeddedShaders())
        if (path == s.path) return s.source;
    throw Error("shader '{}' not found among the embedded shaders", path);
}

namespace {
// Mesa reports every error at source string 0, whatever `#line N K` said, so the file is
// encoded in the line number instead: file K, line N is reported as K·100000 + N.
constexpr int kLinesPerFile = 100000;
int lineBase(int fileIndex) {
    return fileIndex * kLinesPerFile;
}

void expandInto(const ShaderLibrary& lib, const std::string& path, ExpandedSource& out,
                std::vector<std::string>& stack) {
    for (const auto& s : stack)
        if (s == path) throw Error("shader '{}': #include cycle", path);
    stack.push_back(path);
    const int fileIndex = static_cast<int>(out.files.size());
    out.files.push_back(path);
    std::istringstream in(lib.source(path));
    std::string line;
    int lineNo = 0;
    static const std::regex kInclude(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
    out.text += fmt::format("#line {}\n", lineBase(fileIndex) + 1);
    while (std::getline(in, line)) {
        ++lineNo;
        std::smatch m;
        if (std::regex_match(line, m, kInclude)) {
            expandInto(lib, m[1].str(), out, stack);
            out.text += fmt::format("#line {}\n", lineBase(fileIndex) + lineNo + 1);
        } else {
            out.text += line;
            out.text += '\n';
        }
    }
    stack.pop_back();
}
}  // namespace

ExpandedSource ShaderLibrary::expand(const std::string& path,
                                     const std::vector<std::string>& defines) const {
    ExpandedSource out;
    out.text = "#version 450 core\n";
    for (const auto& d : defines) out.text += "#define " + d + "\n";
    std::vector<std::string> stack;
    expandInto(*this, path, out, stack);
    return out;
}

std::string ShaderLibrary::annotateLog(const std::string& log,
                                       const std::vector<std::string>& files) {
    // Mesa: "0:12(5): error: ...", NVIDIA: "0(12) : error ...". The source number is
    // dropped; the line carries file and line (see lineBase).
    static const std::regex kMesa(R"((^|\n)\d+:(\d+)\()");
    static const std::regex kNvidia(R"((^|\n)\d+\((\d+)\))");
    auto rewrite = [&files](const std::string& text, const std::regex& re, bool nvidia) {
        std::string out;
        size_t last = 0;
        for (auto it = std::sregex_iterator(text.begin(), text.end(), re);
             it != std::sregex_iterator(); ++it) {
            const auto& m = *it;
            const long encoded = std::stol(m[2].str());
            const size_t file = static_cast<size_t>(encoded / kLinesPerFile);
            const long line = encoded % kLinesPerFile;
            const std::string name = file < files.size() ? files[file] : "?";
            out += text.substr(last, static_cast<size_t>(m.position(0)) - last);
            out += m[1].str() + name +
                   (nvidia ? fmt::format("({})", line) : fmt::format(":{}(", line));
            last = static_cast<size_t>(m.position(0) + m.length(0));
        }
        return out + text.substr(last);
    };
    return rewrite(rewrite(log, kMesa, false), kNvidia, true);
}

}  // namespace dermis::gl
