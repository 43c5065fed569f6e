// A light's keys (lights[].*): type, position or direction, cones, colour, intensity, shadow.
#include "keys/Schemas.h"

namespace dermis::scene_detail {

namespace {

const EnumTable<LightType> kLightTypes{{"directional", LightType::Directional},
                                       {"point", LightType::Point},
                                       {"spot", LightType::Spot}};

}  // namespace

const Schema<LightDesc>& lightSchema() {
    static const Schema<LightDesc> s{
        {
            enumeration("type", &LightDesc::type, kLightTypes, "dermis",
                        "Light kind; the keys a kind does not use are kept but ignored."),
            vec3("to_light", &LightDesc::toLight, VecKind::Direction, "—", "dermis",
                 "Directional: from the surface toward the light."),
            vec3("position", &LightDesc::position, VecKind::Point, "scene units", "dermis",
                 "Point and spot: light position."),
            vec3("direction", &LightDesc::direction, VecKind::Direction, "—", "dermis",
                 "Spot: the direction the spot points to."),
            number("inner_cone_deg", &LightDesc::innerConeDeg, closedOpen(0, 90), "degrees",
                   "dermis", "Spot: full intensity inside this half-angle; <= outer_cone_deg."),
            number("outer_cone_deg", &LightDesc::outerConeDeg, open(0, 90), "degrees", "dermis",
                   "Spot: no light outside this half-angle."),
            vec3("color", &LightDesc::color, VecKind::Color, "linear RGB", "dermis",
                 "Light colour C."),
            number("intensity", &LightDesc::intensity, atLeast(0), "—", "dermis",
                   "I: directional lights deliver irradiance C*I facing the light; point and "
                   "spot lights C*I/d^2 at d scene units."),
            boolean("shadow", &LightDesc::shadow, "technique §7",
                    "Cast shadows (evaluated in the irradiance pass, so they are diffused)."),
            number("shadow_bias_texels", &LightDesc::shadowBiasTexels, closed(0, 16),
                   "shadow texels", "technique §7",
                   "Normal offset of the shadow lookup at grazing light (times sin of the "
                   "light's angle to the surface); raise it for acne, lower it for shadows that "
                   "leave their casters."),
            number("shadow_pcf_radius_texels", &LightDesc::shadowPcfRadiusTexels, closed(0, 4),
                   "shadow texels", "technique §7",
                   "Shadow softness: the radius of the percentage-closer filter (0 hard, 1 a 3x3 "
                   "grid, 4 a 9x9 grid)."),
        },
        [](const ParseContext& c, const json&, const std::string& p, LightDesc& l) {
            if (l.innerConeDeg > l.outerConeDeg)
                c.fail(joinKey(p, "inner_cone_deg"),
                       fmt::format("must be <= outer_cone_deg ({}), got {}", num(l.outerConeDeg),
                                   num(l.innerConeDeg)));
        }};
    return s;
}

}  // namespace dermis::scene_detail
