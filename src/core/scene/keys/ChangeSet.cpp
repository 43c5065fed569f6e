// scene::changesBetween: two scenes compared through the key table, each key by its tag.
#include "dermis/scene/ChangeSet.h"

#include "keys/Schemas.h"

namespace dermis::scene {

ChangeSet ChangeSet::everything() {
    ChangeSet c;
    c.scene = Invalidates::View | Invalidates::Screen | Invalidates::UvWork |
              Invalidates::Environment | Invalidates::Upload | Invalidates::Layout;
    return c;
}

bool ChangeSet::has(Invalidates what) const {
    if (any(scene & what)) return true;
    for (const auto& [name, m] : materials)
        if (any(m & what)) return true;
    return false;
}

Invalidates ChangeSet::material(const std::string& name) const {
    const auto it = materials.find(name);
    return it == materials.end() ? Invalidates::None : it->second;
}

bool ChangeSet::viewOnly() const {
    return !has(Invalidates::UvWork | Invalidates::Environment | Invalidates::Upload |
                Invalidates::Layout);
}

ChangeSet changesBetween(const Scene& a, const Scene& b) {
    using namespace scene_detail;
    ChangeSet c;
    for (const auto& f : sceneSchema().fields) {
        if (f.key == "materials") continue;  // by name, below
        c.scene |= fieldChanges(f, a, b);
    }
    c.materials = materialChanges(a, b);
    return c;
}

}  // namespace dermis::scene
