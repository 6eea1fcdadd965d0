// Ridge regression (Tikhonov, L2 penalty on the slopes, not the intercept), for
// learned estimators with many correlated inputs (body/swivel_model_fit.h).
//
// Each column of X is centred and scaled to unit standard deviation over the rows
// with weight > 0; the penalised problem
//     min_b  sum_i w_i (y_i - c - z_i . b)^2 + lambda * n_w * |b|^2
// (z: standardised row, n_w = sum of weights) is solved by QR of the augmented
// system [sqrt(w) Z; sqrt(lambda n_w) I] (never the normal equations), and the
// result is returned in the original units: y ~ intercept + X . slopes. lambda is
// thus per row and unit-free: 0 is least squares, 1 shrinks a slope whose column
// explains everything to about half. A column with (near) zero spread gets slope 0.
//
// Thread: pure functions, any thread; allocates (not for the frame path).
// Failure: never throws; RidgeFit::ok = false with a readable error (no rows with
// weight, non-finite data, lambda < 0).
#pragma once

#include <Eigen/Dense>

#include <QString>

namespace kg::fitting {

struct RidgeFit {
    bool ok = false;
    QString error;
    double intercept = 0.0;
    Eigen::VectorXd slopes;      // one per column of X, original units
    double lambda = 0.0;
    int n = 0;                   // rows with weight > 0
};

// weights: empty (all 1) or one per row, each >= 0 (0 leaves the row out).
RidgeFit fitRidge(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, double lambda,
                  const Eigen::VectorXd& weights = {});

// The same problem from its weighted moments, for fitting many column subsets of
// the same rows (body/swivel_model_fit.h sums them per take): with v_i = (1, x_i,
// y_i) (k + 2 entries), M = sum_i w_i v_i v_i^T ((k + 2) x (k + 2), symmetric).
// Means, spreads and the standardised cross-products come from M; the penalised
// normal equations (C + lambda I) z = c_y (C the columns' correlation matrix) are
// solved by a Cholesky factorisation (LDLT), which with standardised columns and
// lambda > 0 is well conditioned; for lambda = 0 prefer fitRidge. The result
// equals fitRidge's on the same rows to rounding (tst_fitting). n is not known
// here and is left 0.
RidgeFit fitRidgeMoments(const Eigen::MatrixXd& moments, double lambda);

// intercept + x . slopes.
double evaluateRidge(const RidgeFit& fit, const Eigen::VectorXd& x);

} // namespace kg::fitting
