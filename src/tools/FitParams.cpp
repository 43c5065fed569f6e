// The `dermis fit --params` file (docs/profiles.md): parsed here, apart from the
// command, so that the fuzz target tests/fuzz/FuzzFitParams.cpp runs the same code.
#include "dermis/tools/FitParams.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/base/JsonDepth.h"
#include "dermis/base/MessageText.h"

namespace dermis::tools {

using json = nlohmann::json;
using namespace dermis::physics;

ProfileModel parseModel(const std::string& text, const std::string& what) {
    if (text == "dipole") return ProfileModel::Dipole;
    if (text == "multipole") return ProfileModel::Multipole;
    if (text == "layers") return ProfileModel::Layers;
    throw Error("{}: model must be dipole, multipole or layers, got '{}'", what, text);
}

namespace {

glm::dvec3 jsonRgb(const json& j, const std::string& what) {
    if (j.is_number()) return glm::dvec3(j.get<double>());
    if (j.is_array() && j.size() == 3 && j[0].is_number() && j[1].is_number() && j[2].is_number())
        return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
    throw Error("{}: expected a number or [r, g, b], got {}", what,
                base::oneLineText(j.dump(), 80));
}

double jsonNumber(const json& j, const std::string& what) {
    if (!j.is_number())
        throw Error("{}: expected a number, got {}", what, base::oneLineText(j.dump(), 80));
    return j.get<double>();
}

double jsonThickness(const json& j, const std::string& what) {
    if (j.is_string() && (j.get<std::string>() == "inf" || j.get<std::string>() == "infinite"))
        return kSemiInfinite;
    if (!j.is_number())
        throw Error("{}: expected a number (mm) or \"inf\", got {}", what,
                    base::oneLineText(j.dump(), 80));
    return j.get<double>();
}

void readMedium(const json& j, const std::string& where, const std::vector<std::string>& extra,
                std::optional<glm::dvec3>& sa, std::optional<glm::dvec3>& ss,
                std::optional<double>& eta, std::optional<double>& thickness) {
    static const std::vector<std::string> known = {"sigma_a", "sigma_s_prime", "eta",
                                                   "thickness_mm"};
    for (const auto& [key, value] : j.items()) {
        const bool ok = std::find(known.begin(), known.end(), key) != known.end() ||
                        std::find(extra.begin(), extra.end(), key) != extra.end();
        if (!ok)
            throw Error("{}: unknown key {} (expected sigma_a, sigma_s_prime, eta, thickness_mm{})",
                        where, base::quotedInput(key),
                        extra.empty() ? "" : ", model, dipole_pairs, layers");
        if (key == "sigma_a") sa = jsonRgb(value, where + ".sigma_a");
        if (key == "sigma_s_prime") ss = jsonRgb(value, where + ".sigma_s_prime");
        if (key == "eta") eta = jsonNumber(value, where + ".eta");
        if (key == "thickness_mm") thickness = jsonThickness(value, where + ".thickness_mm");
    }
}

}  // namespace

// Every message about the file starts with its name (`path` below is that name, made
// one line). The file is read with the limits of scene files: a regular file of at most
// base::kMaxDocumentFileBytes, JSON nested at most base::kMaxJsonDepth levels.
ModelParams readParamsFile(const std::string& fileName) {
    const std::string path = base::displayPath(fileName);
    const std::vector<uint8_t> bytes = base::readFileBytes(fileName, base::kMaxDocumentFileBytes);
    return parseParamsText(std::string(bytes.begin(), bytes.end()), path);
}

ModelParams parseParamsText(const std::string& text, const std::string& path) {
    json j;
    try {
        j = base::parseJsonBounded(text, path);
    } catch (const json::exception& e) {
        // "[json.exception.parse_error.101] parse error at …" without the tag, clipped.
        std::string msg = e.what();
        if (const size_t tag = msg.find("] ");
            msg.starts_with("[json.exception") && tag != std::string::npos)
            msg = msg.substr(tag + 2);
        throw Error("{}: not valid JSON ({})", path, base::oneLineText(msg, 300));
    }
    if (!j.is_object()) throw Error("{}: expected a JSON object, got {}", path, j.type_name());
    ModelParams p;
    p.source = path;
    json top = j;
    if (j.contains("model")) {
        if (!j["model"].is_string()) throw Error("{}: model: expected a string", path);
        p.model = parseModel(j["model"].get<std::string>(), path + ": model");
        top.erase("model");
    }
    if (j.contains("dipole_pairs")) {
        const json& d = j["dipole_pairs"];
        if (!d.is_number_integer()) throw Error("{}: dipole_pairs: expected an integer", path);
        const int64_t pairs = d.is_number_unsigned() && d.get<uint64_t>() > uint64_t(INT64_MAX)
                                  ? INT64_MAX
                                  : d.get<int64_t>();
        if (pairs != kAutoDipolePairs && (pairs < 0 || pairs > kMaxDipolePairs))
            throw Error("{}: dipole_pairs: must be -1 (automatic) or in [0, {}], got {}", path,
                        kMaxDipolePairs, base::oneLineText(d.dump(), 40));
        p.dipolePairs = int(pairs);
        top.erase("dipole_pairs");
    }
    if (j.contains("layers")) {
        const json& a = j["layers"];
        if (!a.is_array() || a.empty() || a.size() > size_t(kMaxLayers))
            throw Error("{}: layers: expected an array of 1 to {} objects", path, kMaxLayers);
        for (size_t i = 0; i < a.size(); ++i) {
            const std::string where = fmt::format("{}: layers[{}]", path, i);
            if (!a[i].is_object()) throw Error("{}: expected an object", where);
            std::optional<glm::dvec3> sa, ss;
            std::optional<double> eta, thickness;
            readMedium(a[i], where, {}, sa, ss, eta, thickness);
            if (!sa || !ss) throw Error("{}: sigma_a and sigma_s_prime are required", where);
            Layer l;
            l.medium = ScatteringMedium{*sa, *ss, eta.value_or(1.4)};
            if (thickness)
                l.thicknessMm = *thickness;
            else if (i + 1 == a.size())
                l.thicknessMm = kSemiInfinite;
            else
                throw Error("{}: thickness_mm is required for all but the last layer", where);
            p.layers.push_back(l);
        }
        top.erase("layers");
        if (!p.model) p.model = ProfileModel::Layers;
    }
    readMedium(top, path, {"model", "dipole_pairs", "layers"}, p.sigmaA, p.sigmaS, p.eta,
               p.thicknessMm);
    if (p.model == ProfileModel::Layers && (p.sigmaA || p.sigmaS || p.eta || p.thicknessMm))
        throw Error("{}: with model \"layers\", give the coefficients inside \"layers\" only",
                    path);
    if (p.model == ProfileModel::Layers && p.layers.empty())
        throw Error("{}: model \"layers\" needs a \"layers\" array", path);
    if (p.model != ProfileModel::Layers && p.model && !p.layers.empty())
        throw Error("{}: \"layers\" is only for model \"layers\"", path);
    return p;
}

}  // namespace dermis::tools
