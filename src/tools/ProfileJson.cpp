#include "dermis/tools/ProfileJson.h"

#include <fmt/format.h>

#include <string>

namespace dermis::tools {

double roundSignificant(double v, int digits) {
    return std::stod(fmt::format("{:.{}g}", v, digits));
}

nlohmann::json profileJson(const physics::GaussianSum& sum) {
    nlohmann::json terms = nlohmann::json::array();
    for (const auto& t : sum.terms) {
        terms.push_back(
            {{"variance_mm2", roundSignificant(t.varianceMm2, 6)},
             {"weights", nlohmann::json::array({roundSignificant(t.weightsRgb.x, 6),
                                                roundSignificant(t.weightsRgb.y, 6),
                                                roundSignificant(t.weightsRgb.z, 6)})}});
    }
    return nlohmann::json{{"gaussians", terms}};
}

}  // namespace dermis::tools
