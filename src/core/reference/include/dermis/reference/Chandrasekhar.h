#pragma once
// The exact reflection of a semi-infinite, index-matched, isotropically scattering medium
// (Chandrasekhar, "Radiative Transfer", 1950, ch. IV–V): the volume mode's validation
// target. Lengths drop out; only the single-scattering albedo α matters.
#include <vector>

namespace dermis::reference {

// Chandrasekhar's H-function for isotropic scattering of albedo α ∈ (0, 1]:
//   H(μ) = 1 + (α/2) μ H(μ) ∫₀¹ H(μ′)/(μ + μ′) dμ′,
// solved in the equivalent, better conditioned form
//   1/H(μ) = √(1 − α) + (α/2) ∫₀¹ μ′ H(μ′)/(μ + μ′) dμ′
// by damped fixed-point iteration on Gauss–Legendre nodes, and evaluated anywhere in [0, 1] by the
// same integral (Nyström interpolation). Accurate to ~1e-6 for μ ≥ 0.01.
class HFunction {
public:
    explicit HFunction(double albedo, int nodes = 96);
    double operator()(double mu) const;
    double albedo() const { return mAlbedo; }
    // The zeroth moment ∫₀¹ H dμ, by the quadrature (2(1 − √(1 − α))/α exactly).
    double zerothMoment() const;

private:
    double mAlbedo;
    std::vector<double> mNodes, mWeights, mValues;
};

// The fraction of a collimated beam at cosine μ0 that the half-space reflects (all exit
// directions): R(μ0) = 1 − H(μ0) √(1 − α).
double halfSpaceReflectance(const HFunction& h, double mu0);

// Chandrasekhar's law of diffuse reflection as a BRDF, sr⁻¹: the radiance leaving at
// cosine μ per unit irradiance of a beam at cosine μ0,
//   f(μ, μ0) = α H(μ) H(μ0) / (4π (μ + μ0)),
// independent of the azimuth for isotropic scattering; ∫ f μ dω = R(μ0).
double halfSpaceBrdf(const HFunction& h, double mu, double mu0);

// Gauss–Legendre nodes and weights on [0, 1].
void gaussLegendre01(int n, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace dermis::reference
