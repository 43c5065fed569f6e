#include "dermis/scene/SceneDesc.h"

namespace dermis {

physics::GaussianSum ProfileDesc::gaussians() const {
    switch (kind) {
        case ProfileKind::GpuGems3:
            return physics::gpuGems3SkinProfile();  // technique §2.7, book
        case ProfileKind::Gdc2007:
            return physics::gdc2007SkinProfile();  // technique §2.7, talk
        case ProfileKind::None:
            return {};  // no diffusion: the composite uses level 0 only
        case ProfileKind::Custom:
            return custom;
    }
    return {};
}

}  // namespace dermis
