#pragma once
// Checks every command makes on an output path before it does any work, so a bad path
// fails at once with one line instead of after a render, bake or fit.
#include <filesystem>
#include <string>

namespace dermis::app {

// Throws dermis::Error "<path>: <label>folder '<dir>' does not exist" when the folder the
// file would go into is missing (`label` names the option, e.g. "--json ", or is empty).
void checkOutputFolder(const std::filesystem::path& path, const std::string& label = {});

}  // namespace dermis::app
