#include "dermis/physics/Fit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "ParamChecks.h"

namespace dermis::physics {

// ---- targets ---------------------------------------------------------------------

namespace {
// Slowest exponential decay length of a model's tail, 1/min σtr (sets "∞" of the error
// integral: r R² decays like e^(−2σtr r), so 25/σtr leaves < e^(−50)).
double decayLength(double sigmaTrMinPerMm) {
    return 1.0 / sigmaTrMinPerMm;
}
}  // namespace

// The error radius travels in FitTarget::errorRadiusMm as a negative number: −decay
// length, to be turned into a radius once the fit range is known (see errorRadius()).
FitTarget dipoleTarget(const ScatteringMedium& medium, const std::string& name) {
    auto model = std::make_shared<const DipoleRgb>(medium, name);
    FitTarget t;
    t.name = name;
    t.totalReflectance = model->totalReflectance();
    double sigmaMin = 1e30;
    for (int c = 0; c < 3; ++c) sigmaMin = std::min(sigmaMin, model->channel(c).sigmaTrPerMm());
    t.errorRadiusMm = -decayLength(sigmaMin);
    t.profile = [model](const std::vector<double>& radii) {
        std::vector<glm::dvec3> out;
        out.reserve(radii.size());
        for (double r : radii) out.push_back(model->reflectance(r));
        return out;
    };
    return t;
}

FitTarget multipoleTarget(const ScatteringMedium& medium, double thicknessMm, int dipolePairs,
                          const std::string& name) {
    // A slab in air: the same index ratio at both faces.
    auto model =
        std::make_shared<const MultipoleRgb>(medium, thicknessMm, medium.eta, dipolePairs, name);
    FitTarget t;
    t.name = name;
    t.totalReflectance = model->totalReflectance();
    double sigmaMin = 1e30;
    for (int c = 0; c < 3; ++c) sigmaMin = std::min(sigmaMin, model->channel(c).sigmaTrPerMm());
    t.errorRadiusMm = -decayLength(sigmaMin);
    t.profile = [model](const std::vector<double>& radii) {
        std::vector<glm::dvec3> out;
        out.reserve(radii.size());
        for (double r : radii) out.push_back(model->reflectance(r));
        return out;
    };
    return t;
}

FitTarget layeredTarget(std::shared_ptr<const LayeredProfile> profile, const std::string& name) {
    DERMIS_ASSERT(profile);
    FitTarget t;
    t.name = name;
    t.totalReflectance = profile->totalReflectance();
    double sigmaMin = 1e30;
    for (const Layer& layer : profile->layers()) {
        const glm::dvec3 st = layer.medium.sigmaAPerMm + layer.medium.sigmaSPrimePerMm;
        for (int c = 0; c < 3; ++c)
            sigmaMin = std::min(sigmaMin, std::sqrt(3.0 * layer.medium.sigmaAPerMm[c] * st[c]));
    }
    t.errorRadiusMm = -decayLength(sigmaMin);
    t.profile = [profile](const std::vector<double>& radii) { return profile->reflectance(radii); };
    return t;
}

FitTarget gaussianSumTarget(const GaussianSum& sum, const std::string& name) {
    GaussianSum copy = sum;
    copy.validate(name);
    FitTarget t;
    t.name = name;
    t.totalReflectance = copy.totalReflectance();
    t.errorRadiusMm = 0.0;
    t.profile = [copy](const std::vector<double>& radii) {
        std::vector<glm::dvec3> out;
        out.reserve(radii.size());
        for (double r : radii) out.push_back(copy.evaluate(r));
        return out;
    };
    return t;
}

// ---- options ---------------------------------------------------------------------

void FitOptions::validate() const {
    if (count < 1 || count > kMaxGaussians)
        throw Error("fit: count must be in [1, {}], got {}", kMaxGaussians, count);
    if (!std::isfinite(rangeMm) || rangeMm <= 0.0 || rangeMm > 200.0)
        throw Error("fit: range must be a finite number in (0, 200] mm, got {}", rangeMm);
    if (!std::isfinite(stepMm) || stepMm <= 0.0)
        throw Error("fit: step must be a finite number > 0 mm, got {}", stepMm);
    const double samples = std::floor(rangeMm / stepMm + 1e-9);
    if (samples < 4.0)
        throw Error("fit: range / step must give at least 5 samples, got range {} mm, step {} mm",
                    rangeMm, stepMm);
    if (samples > 20000.0)
        throw Error(
            "fit: range / step must give at most 20001 samples, got range {} mm, "
            "step {} mm",
            rangeMm, stepMm);
    if (!fitChannel[0] && !fitChannel[1] && !fitChannel[2])
        throw Error("fit: at least one channel must drive the fit");
    if (maxIterations < 1 || maxIterations > 100000)
        throw Error("fit: max iterations must be in [1, 100000], got {}", maxIterations);
}

// ---- small dense linear algebra ----------------------------------------------------

namespace {

// Solves A x = b (n×n, row-major, copied) by Gaussian elimination with partial
// pivoting; false when A is singular to working precision.
bool solveLinear(std::vector<double> a, std::vector<double>& b, int n) {
    double scale = 0.0;
    for (double v : a) scale = std::max(scale, std::abs(v));
    if (!(scale > 0.0) || !std::isfinite(scale)) return false;
    for (int col = 0; col < n; ++col) {
        int pivot = col;
        for (int row = col + 1; row < n; ++row)
            if (std::abs(a[row * n + col]) > std::abs(a[pivot * n + col])) pivot = row;
        if (std::abs(a[pivot * n + col]) <= 1e-300 + 1e-15 * scale) return false;
        if (pivot != col) {
            for (int k = 0; k < n; ++k) std::swap(a[col * n + k], a[pivot * n + k]);
            std::swap(b[col], b[pivot]);
        }
        for (int row = col + 1; row < n; ++row) {
            const double f = a[row * n + col] / a[col * n + col];
            if (f == 0.0) continue;
            for (int k = col; k < n; ++k) a[row * n + k] -= f * a[col * n + k];
            b[row] -= f * b[col];
        }
    }
    for (int row = n - 1; row >= 0; --row) {
        double s = b[row];
        for (int k = row + 1; k < n; ++k) s -= a[row * n + k] * b[k];
        b[row] = s / a[row * n + row];
    }
    return true;
}

// The unconstrained (sum < 0) or sum-constrained least-squares solution on the free set.
// Returns false when the reduced system is singular.
bool solveOnFreeSet(const std::vector<double>& gram, const std::vector<double>& rhs, int n,
                    const std::vector<int>& freeSet, double sumTarget, std::vector<double>& z,
                    double& multiplier) {
    const int m = int(freeSet.size());
    const bool constrained = sumTarget >= 0.0;
    const int dim = constrained ? m + 1 : m;
    std::vector<double> a(size_t(dim) * dim, 0.0), b(size_t(dim), 0.0);
    for (int i = 0; i < m; ++i) {
        for (int j = 0; j < m; ++j) a[i * dim + j] = gram[freeSet[i] * n + freeSet[j]];
        b[i] = rhs[freeSet[i]];
        if (constrained) a[i * dim + m] = a[m * dim + i] = 1.0;
    }
    if (constrained) b[m] = sumTarget;
    if (!solveLinear(a, b, dim)) return false;
    z.assign(size_t(n), 0.0);
    for (int i = 0; i < m; ++i) z[freeSet[i]] = b[i];
    multiplier = constrained ? b[m] : 0.0;
    return true;
}

}  // namespace

std::vector<double> solveNonNegativeLeastSquares(const std::vector<double>& gramIn,
                                                 const std::vector<double>& rhs, double sumTarget) {
    const int n = int(rhs.size());
    DERMIS_ASSERT(n >= 1 && gramIn.size() == size_t(n) * n);
    // A whisper of ridge keeps nearly equal variances (nearly equal columns) solvable.
    std::vector<double> gram = gramIn;
    double maxDiag = 0.0;
    for (int i = 0; i < n; ++i) maxDiag = std::max(maxDiag, gram[i * n + i]);
    if (!(maxDiag > 0.0))
        return std::vector<double>(size_t(n), sumTarget > 0.0 ? sumTarget / n : 0.0);
    for (int i = 0; i < n; ++i) gram[i * n + i] += 1e-13 * maxDiag;
    double rhsScale = 0.0;
    for (double v : rhs) rhsScale = std::max(rhsScale, std::abs(v));
    const double tol = 1e-12 * std::max(rhsScale, 1e-300);

    auto gradient = [&](const std::vector<double>& x) {  // Gx − h
        std::vector<double> g(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) {
            double s = -rhs[i];
            for (int j = 0; j < n; ++j) s += gram[i * n + j] * x[j];
            g[i] = s;
        }
        return g;
    };

    const bool constrained = sumTarget >= 0.0;
    std::vector<double> x(size_t(n), constrained ? sumTarget / n : 0.0);
    std::vector<bool> isFree(size_t(n), constrained);
    if (constrained && sumTarget == 0.0) return x;  // the only feasible point

    std::vector<double> z;
    double multiplier = 0.0;
    for (int outer = 0; outer < 4 * n + 20; ++outer) {
        // Solve on the free set, stepping back to the feasible region while it has
        // negative entries (Lawson–Hanson inner loop).
        for (int inner = 0; inner < 2 * n + 4; ++inner) {
            std::vector<int> freeSet;
            for (int i = 0; i < n; ++i)
                if (isFree[i]) freeSet.push_back(i);
            if (freeSet.empty()) break;
            if (!solveOnFreeSet(gram, rhs, n, freeSet, sumTarget, z, multiplier)) {
                // Singular: drop the most recently freed, smallest variable and retry.
                isFree[freeSet.back()] = false;
                x[freeSet.back()] = 0.0;
                continue;
            }
            double alpha = 1.0;
            int blocking = -1;
            for (int i : freeSet) {
                if (z[i] < 0.0) {
                    const double a = x[i] / (x[i] - z[i]);
                    if (a < alpha) alpha = a, blocking = i;
                }
            }
            for (int i = 0; i < n; ++i) x[i] += alpha * (z[i] - x[i]);
            if (blocking < 0) break;
            // Leave the free set: the blocking variable and any that reached zero.
            for (int i : freeSet) {
                if (i == blocking || x[i] <= 1e-15 * std::max(sumTarget, 1.0)) {
                    isFree[i] = false;
                    x[i] = 0.0;
                }
            }
            if (constrained) {
                double s = 0.0;
                for (double v : x) s += v;
                if (s <= 0.0) break;
            }
        }
        // Optimality: every fixed variable's multiplier (Gx − h)_j + μ must be ≥ 0.
        const std::vector<double> g = gradient(x);
        int enter = -1;
        double most = -tol;
        for (int j = 0; j < n; ++j) {
            if (isFree[j]) continue;
            const double lambda = g[j] + multiplier;
            if (lambda < most) most = lambda, enter = j;
        }
        if (enter < 0) break;
        isFree[enter] = true;
    }
    for (double& v : x) v = std::max(v, 0.0);
    return x;
}

// ---- the fit ---------------------------------------------------------------------

namespace {

struct Grids {
    std::vector<double> fitRadii;    // r_j = j · step
    std::vector<double> errorRadii;  // Simpson nodes on [0, range] ∪ [range, errorRadius]
    std::vector<double> errorWeights;
    std::vector<size_t> fitIndex;  // fitRadii[j] == errorRadii[fitIndex[j]]
};

double errorRadius(const FitTarget& target, double rangeMm) {
    if (target.errorRadiusMm > 0.0) return std::max(target.errorRadiusMm, rangeMm);
    if (target.errorRadiusMm < 0.0)
        return std::clamp(25.0 * -target.errorRadiusMm, 2.0 * rangeMm, 10.0 * rangeMm);
    return 10.0 * rangeMm;
}

Grids makeGrids(const FitTarget& target, const FitOptions& o) {
    Grids g;
    const int samples = int(std::floor(o.rangeMm / o.stepMm + 1e-9));  // intervals
    const double range = samples * o.stepMm;
    // Simpson nodes on [0, range]: the fit samples and m − 1 points between each pair,
    // m even and h ≤ 0.01 mm.
    int m = std::max(2, int(std::ceil(o.stepMm / 0.01 - 1e-9)));
    if (m % 2) ++m;
    m = std::min(m, std::max(2, 200000 / samples / 2 * 2));
    const double h1 = o.stepMm / m;
    const int n1 = samples * m;
    for (int i = 0; i <= n1; ++i) {
        g.errorRadii.push_back(i * h1);
        g.errorWeights.push_back(h1 / 3.0 * (i == 0 || i == n1 ? 1.0 : (i % 2 ? 4.0 : 2.0)));
    }
    for (int j = 0; j <= samples; ++j) {
        g.fitRadii.push_back(j * o.stepMm);
        g.fitIndex.push_back(size_t(j) * m);
    }
    const double rEnd = errorRadius(target, range);
    if (rEnd > range) {
        // The tail is smooth and small: h ≈ 0.25 mm.
        int n2 = int(std::ceil((rEnd - range) / 0.25));
        n2 = std::clamp(n2 + (n2 % 2), 2, 4000);
        const double h2 = (rEnd - range) / n2;
        g.errorWeights.back() += h2 / 3.0;  // the shared end point
        for (int i = 1; i <= n2; ++i) {
            g.errorRadii.push_back(range + i * h2);
            g.errorWeights.push_back(h2 / 3.0 * (i == n2 ? 1.0 : (i % 2 ? 4.0 : 2.0)));
        }
    }
    return g;
}

std::vector<glm::dvec3> evaluateTarget(const FitTarget& target, const std::vector<double>& radii) {
    if (!target.profile) throw Error("{}: fit target has no profile", target.name);
    std::vector<glm::dvec3> v = target.profile(radii);
    if (v.size() != radii.size())
        throw Error("{}: the profile returned {} values for {} radii", target.name, v.size(),
                    radii.size());
    for (size_t i = 0; i < v.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(v[i][c]))
                throw Error("{}: the profile is not finite at r = {} mm ({} channel)", target.name,
                            radii[i], detail::channelName(c));
    return v;
}

glm::dvec3 relativeError(const Grids& g, const std::vector<glm::dvec3>& target,
                         const GaussianSum& sum) {
    glm::dvec3 num{0.0}, den{0.0};
    for (size_t i = 0; i < g.errorRadii.size(); ++i) {
        const double r = g.errorRadii[i], w = g.errorWeights[i] * r;
        const glm::dvec3 d = sum.evaluate(r) - target[i];
        num += w * d * d;
        den += w * target[i] * target[i];
    }
    glm::dvec3 e{0.0};
    for (int c = 0; c < 3; ++c) e[c] = den[c] > 0.0 ? std::sqrt(num[c] / den[c]) : 0.0;
    return e;
}

// Variable projection: the problem data on the fit samples, and for a vector of log
// variances the optimal non-negative weights and the residual of the driving channels.
class Projection {
public:
    Projection(const std::vector<double>& radii, const std::vector<glm::dvec3>& target,
               const FitOptions& o, const glm::dvec3& rd)
        : mK(o.count), mMatch(o.matchTotalReflectance), mRd(rd) {
        for (size_t j = 0; j < radii.size(); ++j) {
            if (radii[j] <= 0.0) continue;  // weight r = 0: no information
            mRadii.push_back(radii[j]);
            mSqrtR.push_back(std::sqrt(radii[j]));
        }
        for (int c = 0; c < 3; ++c) {
            std::vector<double> b;
            double norm = 0.0;
            for (size_t j = 0; j < radii.size(); ++j) {
                if (radii[j] <= 0.0) continue;
                b.push_back(std::sqrt(radii[j]) * target[j][c]);
                norm += b.back() * b.back();
            }
            mB[c] = std::move(b);
            mNorm[c] = norm;
            mDrive[c] = o.fitChannel[c] && norm > 0.0;
        }
        if (!mDrive[0] && !mDrive[1] && !mDrive[2]) {
            // Only zero channels were asked to drive: fall back to all non-zero ones.
            for (int c = 0; c < 3; ++c) mDrive[c] = mNorm[c] > 0.0;
        }
    }

    bool anyDriving() const { return mDrive[0] || mDrive[1] || mDrive[2]; }
    size_t residualSize() const {
        return mRadii.size() * size_t(int(mDrive[0]) + int(mDrive[1]) + int(mDrive[2]));
    }

    // Weights (channel-major: w[c][i]) for the variances exp(theta); fills `residual`
    // (driving channels only) when non-null. Returns the summed squared relative error.
    double evaluate(const std::vector<double>& theta, std::vector<double> weights[3],
                    std::vector<double>* residual) const {
        const size_t m = mRadii.size();
        std::vector<double> a(m * mK);  // column-major: a[i * m + j]
        for (int i = 0; i < mK; ++i) {
            const double v = std::exp(theta[i]);
            for (size_t j = 0; j < m; ++j)
                a[i * m + j] = mSqrtR[j] * GaussianSum::gaussian(v, mRadii[j]);
        }
        std::vector<double> gram(static_cast<size_t>(mK) * mK);
        for (int i = 0; i < mK; ++i) {
            for (int k = i; k < mK; ++k) {
                double s = 0.0;
                for (size_t j = 0; j < m; ++j) s += a[i * m + j] * a[k * m + j];
                gram[i * mK + k] = gram[k * mK + i] = s;
            }
        }
        if (residual) residual->clear();
        double cost = 0.0;
        for (int c = 0; c < 3; ++c) {
            std::vector<double> h(size_t(mK), 0.0);
            for (int i = 0; i < mK; ++i) {
                double s = 0.0;
                for (size_t j = 0; j < m; ++j) s += a[i * m + j] * mB[c][j];
                h[i] = s;
            }
            weights[c] = mNorm[c] > 0.0 || mMatch
                             ? solveNonNegativeLeastSquares(gram, h, mMatch ? mRd[c] : -1.0)
                             : std::vector<double>(size_t(mK), 0.0);
            if (!mDrive[c]) continue;
            const double inv = 1.0 / std::sqrt(mNorm[c]);
            for (size_t j = 0; j < m; ++j) {
                double fit = 0.0;
                for (int i = 0; i < mK; ++i) fit += a[i * m + j] * weights[c][i];
                const double e = (fit - mB[c][j]) * inv;
                cost += e * e;
                if (residual) residual->push_back(e);
            }
        }
        return cost;
    }

    // The effective variance Σ r³R / (2 Σ r R) of one channel (a Gaussian's own v).
    double momentVariance(int c) const {
        double num = 0.0, den = 0.0;
        for (size_t j = 0; j < mRadii.size(); ++j) {
            const double rR = mSqrtR[j] * mB[c][j];  // r R(r)
            num += mRadii[j] * mRadii[j] * rR;
            den += rR;
        }
        return den > 0.0 && num > 0.0 ? num / (2.0 * den) : 0.0;
    }
    bool driving(int c) const { return mDrive[c]; }

private:
    int mK;
    bool mMatch;
    glm::dvec3 mRd;
    std::vector<double> mRadii, mSqrtR, mB[3];
    double mNorm[3] = {0.0, 0.0, 0.0};
    bool mDrive[3] = {false, false, false};
};

struct LmResult {
    std::vector<double> theta;
    double cost = std::numeric_limits<double>::infinity();
    int iterations = 0;
};

LmResult levenbergMarquardt(const Projection& p, std::vector<double> theta, double lo, double hi,
                            int maxIterations) {
    const int k = int(theta.size());
    auto clampAll = [&](std::vector<double>& t) {
        for (double& v : t) v = std::clamp(v, lo, hi);
    };
    clampAll(theta);
    std::vector<double> w[3], r, rTrial;
    LmResult out;
    out.cost = p.evaluate(theta, w, &r);
    const size_t m = r.size();
    double mu = 1e-3;
    int stalls = 0;
    for (int iter = 0; iter < maxIterations; ++iter) {
        out.iterations = iter + 1;
        // Forward-difference Jacobian in log-variance (step 1e-6: ~1e-6 relative in v).
        std::vector<double> jac(m * k);  // column-major
        for (int i = 0; i < k; ++i) {
            std::vector<double> t = theta;
            double step = 1e-6;
            if (t[i] + step > hi) step = -step;
            t[i] += step;
            p.evaluate(t, w, &rTrial);
            for (size_t j = 0; j < m; ++j) jac[i * m + j] = (rTrial[j] - r[j]) / step;
        }
        std::vector<double> jtj(static_cast<size_t>(k) * k), jtr(static_cast<size_t>(k));
        for (int a = 0; a < k; ++a) {
            double s = 0.0;
            for (size_t j = 0; j < m; ++j) s += jac[a * m + j] * r[j];
            jtr[a] = s;
            for (int b = a; b < k; ++b) {
                double t = 0.0;
                for (size_t j = 0; j < m; ++j) t += jac[a * m + j] * jac[b * m + j];
                jtj[a * k + b] = jtj[b * k + a] = t;
            }
        }
        double maxDiag = 0.0;
        for (int a = 0; a < k; ++a) maxDiag = std::max(maxDiag, jtj[a * k + a]);
        if (!(maxDiag > 0.0)) break;  // flat: every term dead or pinned at a bound

        bool accepted = false;
        while (mu < 1e12) {
            std::vector<double> lhs = jtj, delta(static_cast<size_t>(k));
            for (int a = 0; a < k; ++a) {
                lhs[a * k + a] += mu * std::max(jtj[a * k + a], 1e-9 * maxDiag);
                delta[a] = -jtr[a];
            }
            if (!solveLinear(lhs, delta, k)) {
                mu *= 4.0;
                continue;
            }
            std::vector<double> trial = theta;
            double stepMax = 0.0;
            for (int a = 0; a < k; ++a) {
                // Keep one step within a factor e² in variance: the model is very
                // nonlinear in v far from the current point.
                trial[a] += std::clamp(delta[a], -2.0, 2.0);
                stepMax = std::max(stepMax, std::abs(delta[a]));
            }
            clampAll(trial);
            const double cost = p.evaluate(trial, w, &rTrial);
            if (cost < out.cost) {
                const double gain = out.cost - cost;
                theta = trial;
                r = rTrial;
                out.cost = cost;
                mu = std::max(mu / 3.0, 1e-12);
                accepted = true;
                stalls = (gain <= 1e-10 * cost || stepMax < 1e-8) ? stalls + 1 : 0;
                break;
            }
            mu *= 4.0;
        }
        if (!accepted || stalls >= 3) break;
    }
    out.theta = theta;
    return out;
}

}  // namespace

glm::dvec3 relativeRmsError(const FitTarget& target, const GaussianSum& sum,
                            const FitOptions& options) {
    options.validate();
    const Grids g = makeGrids(target, options);
    return relativeError(g, evaluateTarget(target, g.errorRadii), sum);
}

FitResult fitGaussians(const FitTarget& target, const FitOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    options.validate();
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(target.totalReflectance[c]) || target.totalReflectance[c] < 0.0)
            throw Error("{}: total reflectance R_d must be finite and >= 0, got {} ({} channel)",
                        target.name, target.totalReflectance[c], detail::channelName(c));

    const Grids g = makeGrids(target, options);
    const std::vector<glm::dvec3> onErrorGrid = evaluateTarget(target, g.errorRadii);
    std::vector<glm::dvec3> onFitGrid;
    for (size_t idx : g.fitIndex) onFitGrid.push_back(onErrorGrid[idx]);

    const Projection p(g.fitRadii, onFitGrid, options, target.totalReflectance);
    if (!p.anyDriving())
        throw Error("{}: the target profile is zero on the fit range", target.name);

    // Variances are kept within [(step/4)², (2 range)²]: narrower terms fall between the
    // samples, wider ones are flat over the whole range; either carries no information.
    const double lo = 2.0 * std::log(options.stepMm / 4.0);
    const double hi = 2.0 * std::log(2.0 * options.rangeMm);
    const int k = options.count;

    // Starting ladders (technique §2.6): geometric, centred on the profile's own moment
    // variance (and a quarter and four times it), ratios 2, 4 and 8; the notebook's
    // 0.04·2^i; and one ladder spanning every channel's scale.
    double vMin = 1e30, vMax = 0.0, logSum = 0.0;
    int drivers = 0;
    for (int c = 0; c < 3; ++c) {
        const double v = p.momentVariance(c);
        if (!p.driving(c) || !(v > 0.0)) continue;
        vMin = std::min(vMin, v);
        vMax = std::max(vMax, v);
        logSum += std::log(v);
        ++drivers;
    }
    const double vMean = drivers ? std::exp(logSum / drivers) : 0.1;
    std::vector<std::vector<double>> starts;
    auto ladder = [&](double centre, double ratio) {
        std::vector<double> t(static_cast<size_t>(k));
        for (int i = 0; i < k; ++i) t[i] = std::log(centre) + (i - 0.5 * (k - 1)) * std::log(ratio);
        starts.push_back(t);
    };
    for (double ratio : {2.0, 4.0, 8.0})
        for (double scale : {0.25, 1.0, 4.0}) ladder(vMean * scale, ratio);
    {
        std::vector<double> t(static_cast<size_t>(k));
        for (int i = 0; i < k; ++i) t[i] = std::log(0.04 * std::pow(2.0, i));
        starts.push_back(t);
    }
    if (drivers && k > 1) {
        const double a = std::log(vMin / 8.0), b = std::log(vMax * 8.0);
        std::vector<double> t(static_cast<size_t>(k));
        for (int i = 0; i < k; ++i) t[i] = a + (b - a) * i / (k - 1);
        starts.push_back(t);
    }

    // K = 1 makes several ladders identical: drop repeats.
    std::vector<std::vector<double>> unique;
    for (const auto& s : starts) {
        bool seen = false;
        for (const auto& u : unique) {
            double diff = 0.0;
            for (int i = 0; i < k; ++i) diff = std::max(diff, std::abs(u[i] - s[i]));
            seen = seen || diff < 1e-9;
        }
        if (!seen) unique.push_back(s);
    }

    FitResult result;
    LmResult best;
    for (const auto& s : unique) {
        const LmResult r = levenbergMarquardt(p, s, lo, hi, options.maxIterations);
        ++result.starts;
        result.iterations += r.iterations;
        if (r.cost < best.cost) best = r;
    }

    std::vector<double> w[3];
    p.evaluate(best.theta, w, nullptr);
    for (int i = 0; i < k; ++i)
        result.gaussians.terms.push_back(
            GaussianTerm{std::exp(best.theta[i]), glm::dvec3(w[0][i], w[1][i], w[2][i])});
    result.gaussians.sortByVariance();

    result.relativeRmsError = relativeError(g, onErrorGrid, result.gaussians);
    {
        glm::dvec3 num{0.0}, den{0.0};
        for (size_t j = 0; j < g.fitRadii.size(); ++j) {
            const double r = g.fitRadii[j];
            const glm::dvec3 d = result.gaussians.evaluate(r) - onFitGrid[j];
            num += r * d * d;
            den += r * onFitGrid[j] * onFitGrid[j];
        }
        for (int c = 0; c < 3; ++c)
            result.sampledRmsError[c] = den[c] > 0.0 ? std::sqrt(num[c] / den[c]) : 0.0;
    }
    result.errorRadiusMm = g.errorRadii.back();
    result.targetTotalReflectance = target.totalReflectance;
    result.fitTotalReflectance = result.gaussians.totalReflectance();
    result.radiiMm = g.fitRadii;
    result.target = std::move(onFitGrid);
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace dermis::physics
