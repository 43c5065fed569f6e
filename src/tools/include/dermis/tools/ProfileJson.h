#pragma once
// A sum of Gaussians as the scene file's profile object (docs/scene-format.md,
// `materials.NAME.profile`): what `dermis fit --json` writes and the gallery passes to
// `--set`, rounded to 6 significant digits so the text is short and reproducible.
#include <nlohmann/json.hpp>

#include "dermis/physics/GaussianSum.h"

namespace dermis::tools {

// {"gaussians": [{"variance_mm2": v, "weights": [r, g, b]}, ...]}
nlohmann::json profileJson(const physics::GaussianSum& sum);

// v rounded to `digits` significant digits (as printed with %.{digits}g).
double roundSignificant(double v, int digits);

}  // namespace dermis::tools
