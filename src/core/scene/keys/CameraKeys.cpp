// The camera's keys (camera.*): projection, eye, target, up and the field of view.
#include <glm/geometric.hpp>

#include "keys/Schemas.h"

namespace dermis::scene_detail {

namespace {

const EnumTable<Projection> kProjections{{"perspective", Projection::Perspective},
                                         {"orthographic", Projection::Orthographic}};

}  // namespace

const Schema<CameraDesc>& cameraSchema() {
    static const Schema<CameraDesc> s{
        {
            tagged(
                Invalidates::View,
                enumeration("projection", &CameraDesc::projection, kProjections, "dermis",
                            "Perspective (uses fov_y_deg) or orthographic (uses ortho_height).")),
            tagged(Invalidates::View, vec3("eye", &CameraDesc::eye, VecKind::Point, "scene units",
                                           "dermis", "Camera position.")),
            tagged(Invalidates::View,
                   vec3("target", &CameraDesc::target, VecKind::Point, "scene units", "dermis",
                        "The point the camera looks at; must differ from eye.")),
            tagged(Invalidates::View,
                   vec3("up", &CameraDesc::up, VecKind::NonZero, "—", "dermis",
                        "Up direction of the image; must not be parallel to eye - target.")),
            tagged(Invalidates::View,
                   number("fov_y_deg", &CameraDesc::fovYDeg, open(0, 180), "degrees", "dermis",
                          "Full vertical field of view of the perspective camera.")),
            tagged(Invalidates::View,
                   number("ortho_height", &CameraDesc::orthoHeight, above(0), "scene units",
                          "dermis", "Full visible height of the orthographic camera.")),
        },
        [](const ParseContext& c, const json&, const std::string& p, CameraDesc& cam) {
            const glm::dvec3 view = glm::dvec3(cam.eye) - glm::dvec3(cam.target);
            if (!(glm::length(view) > 0.0))
                c.fail(joinKey(p, "eye"), "must differ from camera.target");
            const glm::dvec3 side =
                glm::cross(glm::normalize(glm::dvec3(cam.up)), glm::normalize(view));
            // sin of the angle between them; below 1e-4 (0.006°) the basis is degenerate.
            if (glm::length(side) < 1e-4)
                c.fail(joinKey(p, "up"), "must not be parallel to eye - target");
        }};
    return s;
}

}  // namespace dermis::scene_detail
