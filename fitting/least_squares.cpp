#include "least_squares.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kg::fitting {

namespace {

using Real = long double;
using MatrixR = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
using VectorR = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

// A power of two near `norm` (1 for a zero column): dividing by it is exact.
Real exactScale(Real norm)
{
    if (!(norm > 0))
        return 1;
    int e = 0;
    std::frexp(norm, &e);
    return std::ldexp(Real(1), e);
}

LinearFit solve(const MatrixR& A, const Eigen::VectorXd& yd, bool intercept)
{
    LinearFit fit;
    fit.n = int(A.rows());
    fit.p = int(A.cols());
    fit.intercept = intercept;
    if (yd.size() != A.rows()) {
        fit.error = QStringLiteral("%1 responses for %2 rows of predictors").arg(yd.size()).arg(A.rows());
        return fit;
    }
    if (!A.allFinite() || !yd.allFinite()) {
        fit.error = QStringLiteral("the data hold NaN or infinite values");
        return fit;
    }
    if (fit.p == 0) {
        fit.error = QStringLiteral("no coefficients to fit");
        return fit;
    }
    if (fit.n <= fit.p) {
        fit.error = QStringLiteral("%1 rows cannot determine %2 coefficients with a residual").arg(fit.n).arg(fit.p);
        return fit;
    }
    const VectorR y = yd.cast<Real>();
    const int p = fit.p;
    VectorR scale(p);
    MatrixR As = A;
    for (int j = 0; j < p; ++j) {
        scale(j) = exactScale(A.col(j).norm());
        As.col(j) /= scale(j);
    }
    Eigen::ColPivHouseholderQR<MatrixR> qr(As);
    qr.setThreshold(Real(1e-13));
    if (qr.rank() < p) {
        fit.error = QStringLiteral("the predictors are collinear (rank %1 of %2)").arg(qr.rank()).arg(p);
        fit.rankDeficient = true;
        return fit;
    }
    const VectorR b = qr.solve(y).cwiseQuotient(scale);
    if (!b.cast<double>().allFinite()) {
        fit.error = QStringLiteral("the fitted coefficients overflow a double: give the data in other units");
        return fit;
    }
    const VectorR fitted = A * b;
    const VectorR residuals = y - fitted;
    const Real rss = residuals.squaredNorm();
    const int dof = fit.n - p;
    const Real s = std::sqrt(rss / Real(dof));

    // Cov(b_scaled) = s^2 (R^T R)^-1 in pivoted order: invert the triangular R.
    const MatrixR R = qr.matrixR().topLeftCorner(p, p).template triangularView<Eigen::Upper>();
    const MatrixR Rinv = R.triangularView<Eigen::Upper>().solve(MatrixR::Identity(p, p));
    const auto& perm = qr.colsPermutation().indices();
    fit.stdErrors.resize(p);
    for (int k = 0; k < p; ++k) {
        const int j = perm(k);   // pivoted position k holds original column j
        fit.stdErrors(j) = double(s * Rinv.row(k).norm() / scale(j));
    }
    fit.coefficients = b.cast<double>();
    fit.fitted = fitted.cast<double>();
    fit.residuals = residuals.cast<double>();
    fit.rss = double(rss);
    fit.residualSd = double(s);

    const Real tss = intercept ? (y.array() - y.mean()).matrix().squaredNorm() : y.squaredNorm();
    fit.r2 = tss > 0 ? double(1 - rss / tss) : 0.0;
    const double base = intercept ? double(fit.n - 1) : double(fit.n);
    fit.adjR2 = 1.0 - (1.0 - fit.r2) * base / double(dof);
    fit.ok = true;
    return fit;
}

} // namespace

LinearFit fitLinear(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, bool intercept)
{
    MatrixR A(X.rows(), X.cols() + (intercept ? 1 : 0));
    if (intercept)
        A.col(0).setOnes();
    A.rightCols(X.cols()) = X.cast<Real>();
    return solve(A, y, intercept);
}

LinearFit fitPolynomial(const Eigen::VectorXd& x, const Eigen::VectorXd& y, int degree, bool intercept)
{
    if (degree < 0 || (degree == 0 && !intercept)) {
        LinearFit bad;
        bad.error = QStringLiteral("polynomial degree %1 %2").arg(degree).arg(intercept ? "is negative" : "without an intercept has no terms");
        return bad;
    }
    const int first = intercept ? 0 : 1;
    Real maxAbs = 0;
    for (Eigen::Index i = 0; i < x.size(); ++i)
        maxAbs = std::max(maxAbs, std::abs(Real(x(i))));
    if (std::isfinite(double(maxAbs)) && degree > 0
        && std::pow(maxAbs, Real(degree)) > Real(std::numeric_limits<double>::max())) {
        LinearFit bad;
        bad.error = QStringLiteral("x^%1 overflows for x = %2 (beyond %3): give x in a larger unit or lower the degree")
                        .arg(degree).arg(double(maxAbs), 0, 'g', 6).arg(std::numeric_limits<double>::max(), 0, 'g', 3);
        return bad;
    }
    MatrixR A(x.size(), degree + 1 - first);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        Real power = 1;
        for (int d = 0; d <= degree; ++d) {
            if (d >= first)
                A(i, d - first) = power;
            power *= Real(x(i));
        }
    }
    LinearFit fit = solve(A, y, intercept);
    if (fit.rankDeficient && x.size() > 1) {
        const double mean = x.mean();
        const double spread = std::sqrt((x.array() - mean).square().sum() / double(x.size() - 1));
        if (spread < 1e-3 * std::abs(mean))
            fit.error += QStringLiteral(": x sits far from 0 for its spread (mean %1, SD %2), so its powers are nearly "
                                        "proportional; subtract a centre from x first")
                             .arg(mean, 0, 'g', 6).arg(spread, 0, 'g', 3);
    }
    return fit;
}

double evaluatePolynomial(const Eigen::VectorXd& coefficients, double x)
{
    double v = 0.0;
    for (Eigen::Index k = coefficients.size() - 1; k >= 0; --k)
        v = v * x + coefficients(k);
    return v;
}

Eigen::VectorXd fullPolynomial(const LinearFit& fit)
{
    if (fit.intercept)
        return fit.coefficients;
    Eigen::VectorXd c(fit.coefficients.size() + 1);
    c << 0.0, fit.coefficients;
    return c;
}

} // namespace kg::fitting
