#pragma once
// Fitting a sum of K Gaussians with shared variances to an RGB diffusion profile
// (technique §2.6): R_c(r) ≈ Σ_i w_ci G(v_i, r), G as in GaussianSum.h.
//
// Objective (technique §2.6): the radially weighted squared error Σ_r r (Σ w G − R)² on
// r = 0, step, …, range (default 0.02 … 10 mm, 501 samples), summed over the channels
// that drive the fit, each divided by its Σ_r r R² so that every channel counts by its
// relative error (for one channel this is exactly the notebook's objective).
//
// Method: variable projection. The variances are the only nonlinear unknowns; for given
// variances the weights of each channel are the solution of a small non-negative least
// squares problem (optionally with Σ_i w_ci = R_d,c), so the optimiser only sees
// log v_1 … log v_K. Levenberg–Marquardt with forward-difference Jacobians runs from
// several geometric ladders of variances (technique §2.6 "starting values") and keeps the best.
//
// Quality (technique §2.6): relative RMS error √(∫₀^∞ r (G_sum − R)² dr / ∫₀^∞ r R² dr) per
// channel, integrated (Simpson) well past the fit range; this is the measure the
// notebook's 9.56 % / 1.25 % (marble, 2 / 4 Gaussians) are quoted in.
#include <functional>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "dermis/physics/Dipole.h"
#include "dermis/physics/GaussianSum.h"
#include "dermis/physics/Layered.h"
#include "dermis/physics/Multipole.h"

namespace dermis::physics {

inline constexpr int kMaxGaussians = 12;

// A profile to fit: evaluates all three channels (mm⁻²) at many radii (mm) at once.
using ProfileFunction = std::function<std::vector<glm::dvec3>(const std::vector<double>&)>;

struct FitTarget {
    std::string name;  // for messages and tables, e.g. "dipole (marble)"
    ProfileFunction profile;
    glm::dvec3 totalReflectance{0.0};  // R_d of the model per channel (the Σw target)
    // The error integral's upper limit ("∞" of technique §2.6). > 0: that radius, mm.
    // < 0: minus the tail's decay length 1/σtr (mm), which the model factories set; the
    // limit is then 25/σtr (r R² has fallen by e^(−50)), within [2, 10] × the fit range.
    // 0: 10 × the fit range.
    double errorRadiusMm = 0.0;
};

// Targets for the models of this library; the returned objects own copies of the model.
FitTarget dipoleTarget(const ScatteringMedium& medium, const std::string& name = "dipole");
FitTarget multipoleTarget(const ScatteringMedium& medium, double thicknessMm,
                          int dipolePairs = kAutoDipolePairs,
                          const std::string& name = "multipole");
FitTarget layeredTarget(std::shared_ptr<const LayeredProfile> profile,
                        const std::string& name = "layers");
FitTarget gaussianSumTarget(const GaussianSum& sum, const std::string& name = "gaussians");

struct FitOptions {
    int count = 4;          // K, number of Gaussians, 1 … kMaxGaussians
    double rangeMm = 10.0;  // fit samples r = 0 … range (technique §2.6), (0, 1000] mm
    double stepMm = 0.02;   // sample spacing, mm; range/step + 1 samples, 5 … 20001
    // Constrain Σ_i w_ci = R_d,c (technique §2.6 caution: the unconstrained fit loses the tail
    // beyond the range, e.g. marble green Σw = 0.748 vs R_d = 0.791).
    bool matchTotalReflectance = false;
    // Channels whose error drives the variances (technique §2.6 procedure: fit red, freeze the
    // variances, solve the other channels' weights by NNLS). The weights of every channel
    // are always solved for the final variances. At least one must be set.
    bool fitChannel[3] = {true, true, true};
    int maxIterations = 200;  // Levenberg–Marquardt iterations per start, ≥ 1
    // Throws dermis::Error naming the option.
    void validate() const;
};

struct FitResult {
    GaussianSum gaussians;                   // sorted by variance, weights ≥ 0
    glm::dvec3 relativeRmsError{0.0};        // technique §2.6 measure, integral to errorRadiusMm
    double errorRadiusMm = 0.0;              // where that integral stopped ("∞")
    glm::dvec3 sampledRmsError{0.0};         // the same on the fit samples only (what is minimised)
    glm::dvec3 targetTotalReflectance{0.0};  // R_d of the model
    glm::dvec3 fitTotalReflectance{0.0};     // Σ_i w_ci
    int starts = 0;                          // ladders tried
    int iterations = 0;                      // LM iterations, all starts together
    double seconds = 0.0;                    // wall time of the fit, target evaluation included
    std::vector<double> radiiMm;             // the fit samples…
    std::vector<glm::dvec3> target;          // …and the target there (for plots)
};

// Throws dermis::Error for bad options, a non-finite target or R_d, or a target that is
// zero on the fit range.
FitResult fitGaussians(const FitTarget& target, const FitOptions& options);

// The technique §2.6 relative RMS error of `sum` against `target`, per channel, by Simpson's
// rule on [0, range] (h = min(step/2, 0.01) mm) and [range, errorRadius] (h ≈ 0.25 mm).
glm::dvec3 relativeRmsError(const FitTarget& target, const GaussianSum& sum,
                            const FitOptions& options = {});

// Non-negative least squares in normal-equation form: minimise ½xᵀGx − hᵀx subject to
// x ≥ 0 and, when sumTarget ≥ 0, Σx = sumTarget (primal active set; Lawson–Hanson when
// unconstrained). G is n×n symmetric positive semi-definite, row-major. Exposed for tests.
std::vector<double> solveNonNegativeLeastSquares(const std::vector<double>& gram,
                                                 const std::vector<double>& rhs,
                                                 double sumTarget = -1.0);

}  // namespace dermis::physics
