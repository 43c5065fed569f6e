#include "dermis/reference/Chandrasekhar.h"

#include <cmath>
#include <numbers>

#include "dermis/base/Error.h"

namespace dermis::reference {

void gaussLegendre01(int n, std::vector<double>& nodes, std::vector<double>& weights) {
    nodes.assign(size_t(n), 0.0);
    weights.assign(size_t(n), 0.0);
    for (int i = 0; i < n; ++i) {
        // Newton on P_n from Tricomi's first guess of the i-th root in (−1, 1).
        double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double dp = 0.0;
        for (int iter = 0; iter < 100; ++iter) {
            double p0 = 1.0, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1.0);
            const double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-15) break;
        }
        nodes[size_t(i)] = 0.5 * (1.0 - x);
        weights[size_t(i)] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2/((1−x²)P′²), halved
    }
}

HFunction::HFunction(double albedo, int nodes) : mAlbedo(albedo) {
    if (!(albedo > 0.0 && albedo <= 1.0))
        throw Error("H-function: the albedo is {}; it must lie in (0, 1]", albedo);
    if (nodes < 8) throw Error("H-function: {} nodes; at least 8 are needed", nodes);
    gaussLegendre01(nodes, mNodes, mWeights);
    mValues.assign(mNodes.size(), 1.0);
    const double root = std::sqrt(1.0 - albedo);
    std::vector<double> next(mNodes.size());
    for (int iter = 0; iter < 100000; ++iter) {
        double change = 0.0;
        for (size_t i = 0; i < mNodes.size(); ++i) {
            double s = 0.0;
            for (size_t j = 0; j < mNodes.size(); ++j)
                s += mWeights[j] * mNodes[j] * mValues[j] / (mNodes[i] + mNodes[j]);
            // Averaged with the last iterate: for α = 1 the plain map sends H to 1/H's
            // scale and back, and the average damps that mode.
            next[i] = 0.5 * (mValues[i] + 1.0 / (root + 0.5 * albedo * s));
            change = std::max(change, std::abs(next[i] - mValues[i]));
        }
        mValues.swap(next);
        if (change < 1e-14) return;
    }
    throw Error("H-function: no convergence for albedo {}", albedo);
}

double HFunction::operator()(double mu) const {
    double s = 0.0;
    for (size_t j = 0; j < mNodes.size(); ++j)
        s += mWeights[j] * mNodes[j] * mValues[j] / (mu + mNodes[j]);
    return 1.0 / (std::sqrt(1.0 - mAlbedo) + 0.5 * mAlbedo * s);
}

double HFunction::zerothMoment() const {
    double s = 0.0;
    for (size_t j = 0; j < mNodes.size(); ++j) s += mWeights[j] * mValues[j];
    return s;
}

double halfSpaceReflectance(const HFunction& h, double mu0) {
    return 1.0 - h(mu0) * std::sqrt(1.0 - h.albedo());
}

double halfSpaceBrdf(const HFunction& h, double mu, double mu0) {
    return h.albedo() * h(mu) * h(mu0) / (4.0 * std::numbers::pi * (mu + mu0));
}

}  // namespace dermis::reference
