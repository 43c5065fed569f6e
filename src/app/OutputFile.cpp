#include "OutputFile.h"

#include <unistd.h>

#include "dermis/base/Error.h"
#include "dermis/base/MessageText.h"

namespace dermis::app {

namespace {

// Linux's limits (PATH_MAX, NAME_MAX): past them the write fails after the work.
constexpr size_t kMaxPathBytes = 4095, kMaxNameBytes = 255;

}  // namespace

void checkOutputPathLength(const std::filesystem::path& path, const std::string& label) {
    // The path is clipped in the message, so that the reason stays on the line.
    if (path.native().size() > kMaxPathBytes)
        throw Error("{}{}: the path is longer than {} bytes", label,
                    base::quotedInput(path.native(), 120), kMaxPathBytes);
    for (const auto& part : path)
        if (part.native().size() > kMaxNameBytes)
            throw Error("{}{}: a name in the path is longer than {} bytes", label,
                        base::quotedInput(path.native(), 120), kMaxNameBytes);
}

void checkOutputFolder(const std::filesystem::path& path, const std::string& label) {
    checkOutputPathLength(path, label);
    const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(dir))
        throw Error("{}: {}folder '{}' does not exist", path.string(), label, dir.string());
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw Error("{}: {}folder '{}' is not writable", path.string(), label, dir.string());
}

}  // namespace dermis::app
