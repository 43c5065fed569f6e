#include "OutputFile.h"

#include "dermis/base/Error.h"

namespace dermis::app {

void checkOutputFolder(const std::filesystem::path& path, const std::string& label) {
    const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(dir))
        throw Error("{}: {}folder '{}' does not exist", path.string(), label, dir.string());
}

}  // namespace dermis::app
