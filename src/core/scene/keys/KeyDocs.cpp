// The scene keys' documentation: sceneKeys() and describeSceneKeys() (for --help and the
// table in docs/scene-format.md), generated from the key tables.
#include <fmt/format.h>

#include "dermis/scene/SceneLoader.h"
#include "keys/Schemas.h"

namespace dermis {

const std::vector<SceneKeyDoc>& sceneKeys() {
    static const std::vector<SceneKeyDoc> keys = [] {
        std::vector<SceneKeyDoc> out;
        scene_detail::describeSchema(scene_detail::sceneSchema(), Scene{}, "", out);
        return out;
    }();
    return keys;
}

static std::string markdownCell(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|')
            out += "\\|";
        else
            out += c;
    }
    return out;
}

std::string describeSceneKeys(KeyListFormat format) {
    std::string out;
    if (format == KeyListFormat::Markdown) {
        out += "| key | type | unit | range | default | source | meaning |\n";
        out += "|---|---|---|---|---|---|---|\n";
        for (const auto& k : sceneKeys()) {
            const std::string def = k.defaultIsValue ? "`" + k.defaultValue + "`" : k.defaultValue;
            out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", k.path,
                               markdownCell(k.type), markdownCell(k.unit), markdownCell(k.range),
                               markdownCell(def), k.source, markdownCell(k.meaning));
        }
        return out;
    }
    for (const auto& k : sceneKeys()) {
        out += fmt::format("{}  ({}{}; {}; default {}; {})\n    {}\n", k.path, k.type,
                           k.unit == "—" ? "" : ", " + k.unit, k.range, k.defaultValue, k.source,
                           k.meaning);
    }
    return out;
}

}  // namespace dermis
