// Polynomial degree selection for a single regression y ~ poly(x) (METHOD.md
// section 5's "non-linear single regression").
//
// Each degree 1..maxDegree is scored by k-fold cross-validation: the rows are cut,
// in their given order, into k contiguous blocks of near-equal size (deterministic;
// no shuffling). Contiguous blocks because mocap samples are strongly
// autocorrelated: with random folds every held-out frame has its neighbours (one
// frame, 8 ms, away) in the training set, so the CV error is the interpolation
// error of a smooth signal and rewards over-fitting. Held-out blocks also make
// high degrees pay for wild extrapolation, which is what happens when a formula
// meets a pose a little outside its training range.
//
// Score: CV RMSE = sqrt(sum of held-out squared errors / n) (pooled over the
// folds), with its standard error = sd of the k per-fold RMSEs / sqrt(k). Rule:
// the lowest degree whose CV RMSE is within one standard error of the best
// degree's (the "one-standard-error rule": prefer the simpler formula when the
// data cannot tell them apart). Adjusted R^2 of the full-data fit is reported for
// every degree as well.
//
// Thread: pure functions, any thread; allocates. Failure: ok = false with error
// (non-finite data, too few rows for k folds of maxDegree + 2 training rows...).
#pragma once

#include "least_squares.h"

#include <QString>

#include <vector>

namespace kg::fitting {

// Fold (0..k-1) of each of n rows: contiguous blocks, sizes differing by at most 1.
std::vector<int> contiguousFolds(int n, int k);

struct DegreeOptions {
    int maxDegree = 5;
    int folds = 5;
    bool intercept = true;
};

struct DegreeScore {
    int degree = 0;
    bool ok = false;                       // false: the full fit or a fold's fit failed (rank deficient)
    double cvRmse = 0.0;
    double cvSe = 0.0;
    double r2 = 0.0, adjR2 = 0.0, residualSd = 0.0;   // full-data fit
};

struct DegreeSelection {
    bool ok = false;
    QString error;
    int best = 0;                          // lowest CV RMSE
    int chosen = 0;                        // the one-standard-error rule
    std::vector<DegreeScore> scores;       // degrees 1..maxDegree
};

DegreeSelection selectDegree(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const DegreeOptions& options = {});

} // namespace kg::fitting
