// A custom diffusion profile's keys (materials.NAME.profile.*): the sum of Gaussians.
#include "keys/Schemas.h"

namespace dermis::scene_detail {

const Schema<physics::GaussianTerm>& gaussianTermSchema() {
    static const Schema<physics::GaussianTerm> s = [] {
        Schema<physics::GaussianTerm> g{
            {
                number("variance_mm2", &physics::GaussianTerm::varianceMm2, above(0), "mm²",
                       "technique §2.5", "Variance v of this Gaussian; sigma = sqrt(v)."),
                vec3("weights", &physics::GaussianTerm::weightsRgb, VecKind::Color, "—",
                     "technique §2.7",
                     "Per-channel weights; each channel is renormalised to sum 1 (technique §4.3), "
                     "so "
                     "each channel needs a weight > 0 in some term."),
            },
            {}};
        for (auto& f : g.fields) f.required = true;
        return g;
    }();
    return s;
}

// The object form of a profile: {"gaussians": [...]}.
const Schema<ProfileDesc>& profileObjectSchema() {
    static const Schema<ProfileDesc> s = [] {
        Schema<ProfileDesc> p{
            {}, [](const ParseContext&, const json&, const std::string&, ProfileDesc& d) {
                d.kind = ProfileKind::Custom;
                d.custom.sortByVariance();  // the blur chain walks up in variance
            }};
        auto f = field<ProfileDesc>(
            "gaussians", "array of objects", "—",
            fmt::format("1 to {} elements", kMaxProfileGaussians), "technique §2.7",
            "A custom sum of Gaussians, one blur level each; sorted by variance on load.");
        f.required = true;
        f.read = [](const ParseContext& c, const json& j, const std::string& path, ProfileDesc& d) {
            if (!j.is_array())
                c.fail(path, fmt::format("expected an array of objects, got {}", describeJson(j)));
            if (j.empty() || j.size() > static_cast<size_t>(kMaxProfileGaussians))
                c.fail(path, fmt::format("must have 1 to {} elements, got {}", kMaxProfileGaussians,
                                         j.size()));
            d.custom.terms.assign(j.size(), {});
            for (size_t i = 0; i < j.size(); ++i)
                readObject(c, j[i], indexKey(path, i), gaussianTermSchema(), d.custom.terms[i]);
            // A channel whose weights are all 0 cannot be renormalised to white: its
            // diffuse light would be 0, silently.
            for (int ch = 0; ch < 3; ++ch) {
                double sum = 0.0;
                for (const auto& t : d.custom.terms) sum += t.weightsRgb[ch];
                if (!(sum > 0.0))
                    c.fail(path, fmt::format("every {} weight is 0; each channel is renormalised "
                                             "to sum 1, so it needs a weight > 0 in some term",
                                             ch == 0   ? "red"
                                             : ch == 1 ? "green"
                                                       : "blue"));
            }
        };
        f.write = [](const ProfileDesc& d, const WriteOptions& w) -> std::optional<json> {
            json a = json::array();
            for (const auto& t : d.custom.terms)
                a.push_back(writeObject(gaussianTermSchema(), t, w));
            return a;
        };
        f.describeChildren = [](const ProfileDesc&, const std::string& path,
                                std::vector<SceneKeyDoc>& out) {
            describeSchema(gaussianTermSchema(), physics::GaussianTerm{}, path + "[]", out);
        };
        p.fields.push_back(std::move(f));
        return p;
    }();
    return s;
}

}  // namespace dermis::scene_detail
