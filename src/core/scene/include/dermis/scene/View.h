#pragma once
// What `render.view` / `--view` selects: the one definition of the views' grammar, used
// by the key table (parsing, validation, docs), the CLI help and the renderer.
//   final | diffuse | specular | r | g | b           the composite (r/g/b: one channel as grey)
//   transmission | thickness                          the composite's light through thin parts
//                                                     alone, and the thickness it used (technique
//                                                     §6)
//   irradiance | blur:K | stretch                    UV-space textures of the first object
// K runs from 1 to kMaxProfileGaussians here; whether the scene's profile has level K is
// checked when a renderer takes the scene (Renderer::setScene), never mid-frame.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dermis {

struct View {
    enum class Kind {
        Final,
        Diffuse,
        Specular,
        R,
        G,
        B,
        Transmission,
        Thickness,
        Irradiance,
        Stretch,
        Blur
    };
    Kind kind = Kind::Final;
    int level = 0;  // blur:K; 0 for the other views (irradiance is level 0)

    // True for the views that show a UV-space texture instead of the composite.
    bool isUvSpace() const {
        return kind == Kind::Irradiance || kind == Kind::Stretch || kind == Kind::Blur;
    }
    // The irradiance level a UV-space view shows (irradiance: 0, blur:K: K).
    int irradianceLevel() const { return kind == Kind::Blur ? level : 0; }
    std::string name() const;
};

// Parses a view name; on failure returns nothing and, if `why` is set, the reason
// (without the key or file: "unknown value 'x' (did you mean 'y'?); one of: ...").
std::optional<View> parseView(std::string_view text, std::string* why = nullptr);
// "final, diffuse, specular, r, g, b, transmission, thickness, irradiance, blur:K (K = 1
// to 16), stretch".
const std::string& viewGrammar();
// Names to suggest from (blur:K shown as blur:1).
const std::vector<std::string>& viewNames();

}  // namespace dermis
