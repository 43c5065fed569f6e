#pragma once
// Importance sampling of an equirectangular environment (the reference renderer's
// environment light): each texel is a constant radiance over its patch of the sphere, and
// directions are drawn with probability ∝ its mean radiance × the patch's solid angle
// (a marginal CDF over rows, a conditional one along each row), so bright skies and small
// suns cost few samples. The map's axes are physics/SphericalHarmonics.h's
// (equirectDirection, equirectUv), turned by the scene's environment rotation.
#include <glm/vec3.hpp>
#include <vector>

#include "dermis/asset/Image.h"
#include "dermis/physics/SphericalHarmonics.h"

namespace dermis::reference {

class EnvironmentSampler {
public:
    // `radiance`: linear RGB(A), 3 or 4 channels, every value finite (negative values read
    // as 0); `scale` multiplies it (environment_intensity). Throws dermis::Error naming
    // `name` for another channel count or a size of 0.
    EnvironmentSampler(const ImageF& radiance, double scale, const physics::EquirectFrame& frame,
                       const char* name);

    struct Sample {
        glm::dvec3 direction{0.0, 1.0, 0.0};  // world, unit
        glm::dvec3 radiance{0.0};
        double pdf = 0.0;  // per steradian
    };
    // A direction from (u1, u2) ∈ [0, 1)²; pdf 0 when the map is black everywhere.
    Sample sample(double u1, double u2) const;
    // The density sample() draws `directionWorld` with, per steradian.
    double pdf(const glm::dvec3& directionWorld) const;
    glm::dvec3 radiance(const glm::dvec3& directionWorld) const;
    bool black() const { return mTotal <= 0.0; }

private:
    int texelOf(const glm::dvec3& directionWorld, int& column, int& row) const;

    int mWidth = 0, mHeight = 0;
    physics::EquirectFrame mFrame;
    std::vector<glm::vec3> mRadiance;  // scaled, clamped at 0; row 0 = top (+Y)
    std::vector<double> mRowCdf;       // mHeight + 1 entries, 0 … 1
    std::vector<double> mColumnCdf;    // per row, mWidth + 1 entries, 0 … 1
    std::vector<double> mTexelProbability;
    double mTotal = 0.0;
};

}  // namespace dermis::reference
