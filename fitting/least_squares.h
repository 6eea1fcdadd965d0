// Ordinary least squares, solved by Householder QR with column pivoting (Eigen),
// never by the normal equations. Shared by the pipeline (fitting sport regressions
// from mocap, body/fit_set.h) and the statistical workflow (stepwise, degree
// selection, the CLI's fit --csv).
//
// Numerics: the design matrix is built in long double (x86-64: 64-bit mantissa),
// each column is scaled by a power of two near its norm (an exact scaling: no
// rounding is introduced), and the pivoted QR, the solve, the residuals and the
// covariance (R^-1 R^-T, from the triangular factor) all run in long double. The
// results are rounded to double once, at the end. tests/tst_nist_strd.cpp measures
// the accuracy on every NIST StRD linear-regression dataset.
//
// Thread: pure functions, any thread; allocates (not for the frame path).
// Failure: never throws; LinearFit::ok = false with a readable error.
#pragma once

#include <Eigen/Dense>

#include <QString>

namespace kg::fitting {

struct LinearFit {
    bool ok = false;
    QString error;                      // why !ok (too few rows, rank deficient, non-finite data)
    Eigen::VectorXd coefficients;       // intercept first when fitted with one
    Eigen::VectorXd stdErrors;          // standard error of each coefficient
    Eigen::VectorXd fitted;
    Eigen::VectorXd residuals;
    double rss = 0.0;                   // residual sum of squares
    double residualSd = 0.0;            // sqrt(RSS / (n - p))
    double r2 = 0.0;                    // centred R^2 with an intercept, uncentred without (NIST's convention)
    double adjR2 = 0.0;                 // 1 - (1 - R^2) (n - i) / (n - p), i = 1 with an intercept, else 0
    int n = 0;                          // rows
    int p = 0;                          // fitted coefficients (the intercept included)
    bool intercept = true;
    bool rankDeficient = false;         // !ok because the columns are (numerically) collinear
};

// y ~ [1] X. X has one column per predictor. Needs n > p rows and finite values.
LinearFit fitLinear(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, bool intercept = true);

// y ~ c0 + c1 x + ... + cd x^d (coefficients ascending; without the intercept c0 is
// left out and coefficients start at c1). The powers are formed in long double.
// Powers beyond a double's range are refused as an overflow (naming the x and the
// power), not reported as collinear; collinear powers of an x far from 0 for its
// spread say so (centre x).
LinearFit fitPolynomial(const Eigen::VectorXd& x, const Eigen::VectorXd& y, int degree, bool intercept = true);

// c0 + c1 x + ... evaluated by Horner's rule (coefficients ascending, as fitted with
// an intercept).
double evaluatePolynomial(const Eigen::VectorXd& coefficients, double x);

// A polynomial fit's coefficients ascending from c0, for evaluatePolynomial (a zero
// c0 prepended when it was fitted without an intercept).
Eigen::VectorXd fullPolynomial(const LinearFit& fit);

} // namespace kg::fitting
