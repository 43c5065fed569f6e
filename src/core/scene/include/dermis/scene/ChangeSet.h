#pragma once
// What a change of scene makes stale in the renderer. Each key of the scene file's key table
// carries the work a change to it invalidates (core/scene/keys/), and changesBetween()
// compares two scenes key by key with that table (docs/architecture.md, "The frame").
#include <cstdint>
#include <map>
#include <string>

#include "dermis/scene/SceneDesc.h"

namespace dermis::scene {

// What a change to one key invalidates, as bits. A key tagged View changes the next frame
// only; every other tag also reruns the view-independent (UV-space) passes.
enum class Invalidates : uint8_t {
    None = 0,
    View = 1 << 0,         // camera, output exposure, tone curve, background, view: next frame only
    Screen = 1 << 1,       // output size: the screen targets reallocated (still view-only)
    UvWork = 1 << 2,       // the view-independent passes rerun (shadows, irradiance, blurs)
    Environment = 1 << 3,  // the environment map's SH reprojected
    Upload = 1 << 4,       // meshes, maps and materials uploaded again (and all below redone)
    Layout = 1 << 5,       // UV targets reallocated, stretch chains rerun
};

constexpr Invalidates operator|(Invalidates a, Invalidates b) {
    return static_cast<Invalidates>(static_cast<uint8_t>(a) | static_cast<uint8_t>(b));
}
constexpr Invalidates operator&(Invalidates a, Invalidates b) {
    return static_cast<Invalidates>(static_cast<uint8_t>(a) & static_cast<uint8_t>(b));
}
constexpr Invalidates& operator|=(Invalidates& a, Invalidates b) {
    return a = a | b;
}
constexpr bool any(Invalidates a) {
    return a != Invalidates::None;
}

// The keys that differ between two scenes, by what they invalidate.
struct ChangeSet {
    // The keys outside materials (objects, lights, camera, render, environment, ...).
    Invalidates scene = Invalidates::None;
    // Each material that changed, by name: what its changed keys invalidate. A material the
    // new scene adds counts as Upload, one it drops as UvWork.
    std::map<std::string, Invalidates> materials;

    // Every bit: what a first apply (nothing uploaded yet) has to do.
    static ChangeSet everything();

    // Whether any key, scene or material, invalidates `what`.
    bool has(Invalidates what) const;
    // What the keys of one material invalidate (None when it did not change).
    Invalidates material(const std::string& name) const;
    // Nothing but the next frame (and the screen targets) needs redoing.
    bool viewOnly() const;
    bool empty() const { return scene == Invalidates::None && materials.empty(); }
};

// The keys that differ from `a` to `b`, walked through the key table: each field's value
// compared, objects and arrays recursed (an array of another size counts for its own tag),
// materials matched by name.
ChangeSet changesBetween(const Scene& a, const Scene& b);

}  // namespace dermis::scene
