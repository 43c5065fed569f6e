// Scene files: JSON text (comments allowed, duplicate keys refused), the --set overrides,
// parsing and validation (dermis::parseSceneText, which calls parseScene on the parsed
// document), then sceneToJson on a scene that parses.
//
// Input: scene-file text. Leading lines of the form "//set key.path=value" are also
// passed as --set overrides, in order (they are comments to the JSON parser, so every
// seed stays a valid scene file).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "FuzzSupport.h"
#include "dermis/base/Error.h"
#include "dermis/scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::vector<std::string> overrides = dermis::fuzz::sceneOverrides(text);
    try {
        const dermis::Scene scene =
            dermis::parseSceneText(text, dermis::fuzz::workDir() / "scene.json", overrides);
        (void)dermis::sceneToJson(scene).dump();
    } catch (const dermis::Error&) {
    }
    return 0;
}
