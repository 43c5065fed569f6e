// The scene document's top-level keys (units, camera, lights, environment, objects,
// materials, render), and readScene / writeScene, which read and write a whole document.
#include "keys/SceneKeys.h"
#include "keys/Schemas.h"

namespace dermis::scene_detail {

const Schema<Scene>& sceneSchema() {
    static const Schema<Scene> s = [] {
        Schema<Scene> sc{
            {
                tagged(
                    Invalidates::Layout,
                    number(
                        "units_mm", &Scene::unitsMm, above(0), "mm per scene unit", "dermis",
                        "Millimetres per scene unit: converts mesh lengths for the profile's mm² "
                        "variances.")),
                object("camera", &Scene::camera, &cameraSchema, "dermis", "The view."),
                array("lights", &Scene::lights, &lightSchema, 0,
                      static_cast<size_t>(kMaxSceneLights), "dermis",
                      "Direct lights; their irradiance is summed in one irradiance pass."),
                vec3("ambient", &Scene::ambient, VecKind::Color, "linear RGB irradiance",
                     "technique §7", "Constant irradiance from all directions, times the AO map."),
                tagged(Invalidates::Environment,
                       asset("environment", &Scene::environment,
                             AssetRule{true, false, {".hdr", ".exr"}},
                             "an .hdr or .exr file; \"\": none", "technique §7",
                             "Equirectangular HDR environment (Radiance RGBE or OpenEXR, linear "
                             "RGB; a grey EXR is used as grey) for diffuse light, times the AO "
                             "map.")),
                tagged(Invalidates::Environment,
                       number("environment_intensity", &Scene::environmentIntensity, atLeast(0),
                              "—", "technique §7", "Scale of the environment's radiance.")),
                tagged(
                    Invalidates::Environment,
                    number(
                        "environment_rotation_deg", &Scene::environmentRotationDeg,
                        closed(-360, 360), "degrees", "docs/environment.md",
                        "Turns the environment about +Y (counter-clockwise seen from above); at 0 "
                        "the image centre faces -Z.")),
                tagged(Invalidates::Upload, array("objects", &Scene::objects, &objectSchema, 0,
                                                  SIZE_MAX, "dermis", "The meshes to render.")),
            },
            {}};
        sc.fields[1].defaultText = "see keys below";
        sc.fields[2].defaultText = "[] (no lights)";
        sc.fields[7].defaultText = "[] (parses; dermis render needs one)";

        auto materials = field<Scene>("materials", "object", "—", "NAME: material object", "dermis",
                                      "Materials by name; objects refer to them.");
        materials.defaultText = "{\"skin\": defaults below} when empty or absent";
        materials.read = [](const ParseContext& c, const json& j, const std::string& p, Scene& d) {
            if (!j.is_object())
                c.fail(p, fmt::format("expected an object of NAME: material, got {}",
                                      describeJson(j)));
            d.materials.clear();
            for (auto it = j.begin(); it != j.end(); ++it) {
                if (it.key().empty()) c.fail(p, "a material name must not be empty");
                readObject(c, it.value(), joinKey(p, it.key()), materialSchema(),
                           d.materials[it.key()]);
            }
        };
        materials.write = [](const Scene& d, const WriteOptions& w) -> std::optional<json> {
            json out = json::object();
            for (const auto& [name, m] : d.materials)
                out[name] = writeObject(materialSchema(), m, w);
            return out;
        };
        materials.describeChildren = [](const Scene&, const std::string& p,
                                        std::vector<SceneKeyDoc>& out) {
            describeSchema(materialSchema(), MaterialDesc{}, p + ".NAME", out);
        };
        // Matched by name (materialChanges); a material added counts as Upload.
        materials.invalidates = Invalidates::Upload;
        materials.changes = [](const Scene& a, const Scene& b, Invalidates) {
            Invalidates out = Invalidates::None;
            for (const auto& [name, what] : materialChanges(a, b)) out |= what;
            return out;
        };
        materials.resolve = [](const ParseContext& c, const std::string& p, Scene& d) {
            for (auto& [name, m] : d.materials)
                resolveObject(c, joinKey(p, name), materialSchema(), m);
        };
        sc.fields.push_back(std::move(materials));
        sc.fields.push_back(object("render", &Scene::render, &renderSchema, "dermis",
                                   "Output and technique switches."));

        sc.check = [](const ParseContext& c, const json&, const std::string&, Scene& d) {
            // A scene without materials still renders skin: the documented default material.
            if (d.materials.empty()) d.materials["skin"] = MaterialDesc{};
            std::vector<std::string> names;
            for (const auto& entry : d.materials) names.push_back(entry.first);
            for (size_t i = 0; i < d.objects.size(); ++i) {
                const std::string& m = d.objects[i].material;
                if (d.materials.count(m)) continue;
                const std::string guess = closestMatch(m, names);
                std::string defined;
                for (const auto& n : names) defined += (defined.empty() ? "" : ", ") + n;
                c.fail(joinKey(indexKey("objects", i), "material"),
                       fmt::format("{} is not defined in materials{} (defined: {})", quoted(m),
                                   guess.empty() ? "" : fmt::format(", did you mean '{}'?", guess),
                                   defined));
            }
        };
        return sc;
    }();
    return s;
}

std::map<std::string, Invalidates> materialChanges(const Scene& a, const Scene& b) {
    std::map<std::string, Invalidates> out;
    for (const auto& [name, m] : b.materials) {
        const auto it = a.materials.find(name);
        const Invalidates what = it == a.materials.end()
                                     ? Invalidates::Upload
                                     : changesOf(materialSchema(), it->second, m);
        if (any(what)) out[name] = what;
    }
    // A material dropped changes what the scene holds, not what its objects upload (they
    // all name materials that are still there).
    for (const auto& [name, m] : a.materials)
        if (!b.materials.count(name)) out[name] = Invalidates::UvWork;
    return out;
}

// ---------------------------------------------------------------------------------------
// Entry points

Scene readScene(const json& doc, const ParseContext& ctx) {
    Scene scene;
    readObject(ctx, doc, "", sceneSchema(), scene);
    return scene;
}

void resolveScene(const ParseContext& ctx, Scene& scene) {
    resolveObject(ctx, "", sceneSchema(), scene);
}

json writeScene(const Scene& scene, const std::filesystem::path& relativeTo) {
    return writeObject(sceneSchema(), scene, WriteOptions{relativeTo});
}

}  // namespace dermis::scene_detail
