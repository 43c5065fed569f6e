#pragma once
// Checks every command makes on an output path before it does any work, so a bad path
// fails at once with one line instead of after a render, bake or fit.
#include <filesystem>
#include <string>

namespace dermis::app {

// Throws dermis::Error "<path>: <label>folder '<dir>' does not exist" when the folder the
// file would go into is missing (`label` names the option, e.g. "--json ", or is empty).
// Also refuses a path longer than the system takes (4095 bytes, or a name over 255) and a
// folder this process cannot write to.
void checkOutputFolder(const std::filesystem::path& path, const std::string& label = {});

// Throws dermis::Error "<label>'<path, clipped>': the path is longer than ..." for a path
// the system would refuse to create.
void checkOutputPathLength(const std::filesystem::path& path, const std::string& label = {});

}  // namespace dermis::app
