#include "dermis/scene/View.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "dermis/scene/Limits.h"
#include "dermis/scene/Suggest.h"

namespace dermis {

namespace {
struct Named {
    const char* name;
    View::Kind kind;
};
constexpr Named kFixed[] = {{"final", View::Kind::Final},
                            {"diffuse", View::Kind::Diffuse},
                            {"specular", View::Kind::Specular},
                            {"r", View::Kind::R},
                            {"g", View::Kind::G},
                            {"b", View::Kind::B},
                            {"transmission", View::Kind::Transmission},
                            {"thickness", View::Kind::Thickness},
                            {"irradiance", View::Kind::Irradiance},
                            {"stretch", View::Kind::Stretch}};
}  // namespace

std::string View::name() const {
    if (kind == Kind::Blur) return fmt::format("blur:{}", level);
    for (const auto& n : kFixed)
        if (n.kind == kind) return n.name;
    return "final";
}

const std::vector<std::string>& viewNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const auto& n : kFixed) v.emplace_back(n.name);
        v.emplace_back("blur:1");
        return v;
    }();
    return names;
}

const std::string& viewGrammar() {
    static const std::string g = fmt::format(
        "final, diffuse, specular, r, g, b, transmission, thickness, irradiance, blur:K (K = "
        "1 to {}), stretch",
        kMaxProfileGaussians);
    return g;
}

std::optional<View> parseView(std::string_view text, std::string* why) {
    for (const auto& n : kFixed)
        if (text == n.name) return View{n.kind, 0};
    if (text.starts_with("blur:")) {
        const std::string_view k = text.substr(5);
        const bool digits =
            !k.empty() && k.size() <= 2 && k[0] != '0' &&
            std::all_of(k.begin(), k.end(), [](char c) { return c >= '0' && c <= '9'; });
        const int level = digits ? std::stoi(std::string(k)) : 0;
        if (digits && level >= 1 && level <= kMaxProfileGaussians)
            return View{View::Kind::Blur, level};
    }
    if (why) {
        const std::string guess = closestMatch(text, viewNames());
        const bool clip = text.size() > 60;
        *why = fmt::format("unknown value '{}{}'{}; expected one of: {}",
                           text.substr(0, clip ? 57 : text.size()), clip ? "..." : "",
                           guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess),
                           viewGrammar());
    }
    return std::nullopt;
}

}  // namespace dermis
