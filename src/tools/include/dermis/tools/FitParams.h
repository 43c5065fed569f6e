#pragma once
// The `dermis fit --params` file: a JSON object with model, sigma_a, sigma_s_prime, eta,
// thickness_mm, dipole_pairs and layers (docs/profiles.md). Shared by FitCommand.cpp and
// the fuzz target tests/fuzz/FuzzFitParams.cpp.
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dermis/physics/Layered.h"
#include "dermis/physics/MaterialPresets.h"

namespace dermis::tools {

// What a parameters file gives; every field is optional (command-line options override).
struct ModelParams {
    std::optional<physics::ProfileModel> model;
    std::optional<glm::dvec3> sigmaA, sigmaS;
    std::optional<double> eta, thicknessMm;
    std::optional<int> dipolePairs;
    std::vector<physics::Layer> layers;
    std::string source;  // for the table header
};

// "dipole", "multipole" or "layers"; anything else throws Error "<what>: model must be ...".
physics::ProfileModel parseModel(const std::string& text, const std::string& what);

// Reads and parses a parameters file: a regular file of at most base::kMaxDocumentFileBytes.
// Every message starts with the file's name (base::displayPath).
ModelParams readParamsFile(const std::string& fileName);

// As readParamsFile, for the file's text; `path` is the name messages start with.
// Throws dermis::Error for invalid JSON, nesting deeper than base::kMaxJsonDepth, unknown
// keys, wrong types and inconsistent models.
ModelParams parseParamsText(const std::string& text, const std::string& path);

}  // namespace dermis::tools
