#include "ridge.h"

#include <cmath>
#include <vector>

namespace kg::fitting {

namespace {

// The columns with spread (the others get slope 0).
std::vector<Eigen::Index> columnsWithSpread(const Eigen::VectorXd& mean, const Eigen::VectorXd& sd)
{
    std::vector<Eigen::Index> used;
    for (Eigen::Index c = 0; c < mean.size(); ++c)
        if (sd[c] > 1e-12 * (1.0 + std::abs(mean[c])))
            used.push_back(c);
    return used;
}

// z, the standardised solution over `used`, back in the original units; false (with
// the error set) when the solve failed.
bool unstandardise(const Eigen::VectorXd& z, const std::vector<Eigen::Index>& used, const Eigen::VectorXd& mean,
                   const Eigen::VectorXd& sd, double ym, RidgeFit* fit)
{
    if (!z.allFinite()) {
        fit->error = QStringLiteral("ridge: the solve failed (collinear columns with lambda 0?)");
        return false;
    }
    for (size_t j = 0; j < used.size(); ++j)
        fit->slopes[used[j]] = z[Eigen::Index(j)] / sd[used[j]];
    fit->intercept = ym - mean.dot(fit->slopes);
    fit->ok = true;
    return true;
}

} // namespace

RidgeFit fitRidge(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, double lambda, const Eigen::VectorXd& weights)
{
    RidgeFit fit;
    fit.lambda = lambda;
    const Eigen::Index rows = X.rows(), cols = X.cols();
    fit.slopes = Eigen::VectorXd::Zero(cols);
    if (y.size() != rows || (weights.size() != 0 && weights.size() != rows)) {
        fit.error = QStringLiteral("ridge: %1 rows, %2 targets, %3 weights").arg(rows).arg(y.size()).arg(weights.size());
        return fit;
    }
    if (!(lambda >= 0) || !std::isfinite(lambda)) {
        fit.error = QStringLiteral("ridge: lambda %1 is not a finite value >= 0").arg(lambda);
        return fit;
    }
    const Eigen::VectorXd w = weights.size() ? weights : Eigen::VectorXd::Ones(rows);
    double sw = 0.0;
    for (Eigen::Index i = 0; i < rows; ++i) {
        if (!(w[i] >= 0) || !std::isfinite(w[i])) {
            fit.error = QStringLiteral("ridge: weight of row %1 is %2").arg(i).arg(w[i]);
            return fit;
        }
        if (w[i] == 0)
            continue;
        if (!std::isfinite(y[i]) || !X.row(i).allFinite()) {
            fit.error = QStringLiteral("ridge: row %1 has a non-finite value").arg(i);
            return fit;
        }
        sw += w[i];
        ++fit.n;
    }
    if (fit.n == 0) {
        fit.error = QStringLiteral("ridge: no rows");
        return fit;
    }
    // Weighted means and spreads.
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(cols), sd = Eigen::VectorXd::Zero(cols);
    double ym = 0.0;
    for (Eigen::Index i = 0; i < rows; ++i)
        if (w[i] > 0) {
            mean += w[i] * X.row(i).transpose();
            ym += w[i] * y[i];
        }
    mean /= sw;
    ym /= sw;
    for (Eigen::Index i = 0; i < rows; ++i)
        if (w[i] > 0)
            sd += w[i] * (X.row(i).transpose() - mean).cwiseAbs2();
    sd = (sd / sw).cwiseSqrt();

    const std::vector<Eigen::Index> used = columnsWithSpread(mean, sd);
    const Eigen::Index k = Eigen::Index(used.size());
    Eigen::VectorXd z;
    if (k > 0) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(fit.n + k, k);
        Eigen::VectorXd b = Eigen::VectorXd::Zero(fit.n + k);
        Eigen::Index r = 0;
        for (Eigen::Index i = 0; i < rows; ++i) {
            if (w[i] == 0)
                continue;
            const double s = std::sqrt(w[i]);
            for (Eigen::Index j = 0; j < k; ++j)
                A(r, j) = s * (X(i, used[size_t(j)]) - mean[used[size_t(j)]]) / sd[used[size_t(j)]];
            b[r] = s * (y[i] - ym);
            ++r;
        }
        const double penalty = std::sqrt(lambda * sw);
        for (Eigen::Index j = 0; j < k; ++j)
            A(fit.n + j, j) = penalty;
        z = A.colPivHouseholderQr().solve(b);
    }
    unstandardise(z, used, mean, sd, ym, &fit);
    return fit;
}

RidgeFit fitRidgeMoments(const Eigen::MatrixXd& M, double lambda)
{
    RidgeFit fit;
    fit.lambda = lambda;
    const Eigen::Index k = M.rows() - 2;
    if (k < 0 || M.cols() != M.rows()) {
        fit.error = QStringLiteral("ridge: moments of %1 x %2, expected (k + 2) square").arg(M.rows()).arg(M.cols());
        return fit;
    }
    fit.slopes = Eigen::VectorXd::Zero(k);
    if (!(lambda >= 0) || !std::isfinite(lambda)) {
        fit.error = QStringLiteral("ridge: lambda %1 is not a finite value >= 0").arg(lambda);
        return fit;
    }
    if (!M.allFinite()) {
        fit.error = QStringLiteral("ridge: the moments have a non-finite value");
        return fit;
    }
    const double sw = M(0, 0);
    if (!(sw > 0)) {
        fit.error = QStringLiteral("ridge: no rows");
        return fit;
    }
    const Eigen::Index yi = k + 1;
    const double ym = M(0, yi) / sw;
    Eigen::VectorXd mean(k), sd(k);
    for (Eigen::Index j = 0; j < k; ++j) {
        mean[j] = M(0, 1 + j) / sw;
        sd[j] = std::sqrt(std::max(0.0, M(1 + j, 1 + j) / sw - mean[j] * mean[j]));
    }
    const std::vector<Eigen::Index> used = columnsWithSpread(mean, sd);
    const Eigen::Index u = Eigen::Index(used.size());
    Eigen::VectorXd z;
    if (u > 0) {
        Eigen::MatrixXd A(u, u);
        Eigen::VectorXd b(u);
        for (Eigen::Index a = 0; a < u; ++a) {
            const Eigen::Index ja = used[size_t(a)];
            for (Eigen::Index c = 0; c < u; ++c) {
                const Eigen::Index jc = used[size_t(c)];
                A(a, c) = (M(1 + ja, 1 + jc) / sw - mean[ja] * mean[jc]) / (sd[ja] * sd[jc]);
            }
            A(a, a) += lambda;
            b[a] = (M(1 + ja, yi) / sw - mean[ja] * ym) / sd[ja];
        }
        z = A.ldlt().solve(b);
    }
    unstandardise(z, used, mean, sd, ym, &fit);
    return fit;
}

double evaluateRidge(const RidgeFit& fit, const Eigen::VectorXd& x) { return fit.intercept + x.dot(fit.slopes); }

} // namespace kg::fitting
