#include "app/OutputFile.h"

#include <cctype>

#include "core/physics/Error.h"

namespace dermis::app {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string e = path.extension().string();
    for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

void checkOutputFolder(const std::filesystem::path& path, const std::string& label) {
    const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(dir))
        throw Error("{}: {}folder '{}' does not exist", path.string(), label, dir.string());
}

}  // namespace dermis::app
