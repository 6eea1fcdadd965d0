// Stepwise multiple regression (Efroymson's forward-backward selection), as the
// paper ran it (METHOD.md section 5: F-to-enter 2.0, F-to-remove 2.0).
//
// From the intercept-only model, each step either enters the eligible candidate
// with the largest partial F (if >= fEnter) or, before that, removes the model
// variable with the smallest partial F (if < fRemove). The partial F of one
// variable is (RSS_without - RSS_with) / (RSS_with / (n - p_with)), p counting the
// intercept. Collinear pairs (|r| >= collinearR, correlation.h) are flagged and only
// the member more correlated with y is eligible. Cycling is prevented twice over:
// a model (set of variables) never recurs (a step that would recreate one ends the
// search), and at most maxSteps steps are taken.
//
// Thread: pure function, any thread; allocates. Failure: ok = false with error
// (non-finite data, fewer than 3 rows); an empty selection is not a failure (the
// fit is then the intercept-only model).
#pragma once

#include "correlation.h"
#include "least_squares.h"

#include <QString>

#include <vector>

namespace kg::fitting {

struct StepwiseOptions {
    double fEnter = 2.0;
    double fRemove = 2.0;                  // must be <= fEnter
    double collinearR = 0.95;
    int maxSteps = 0;                      // 0: 2 x the number of candidates + 2
    bool intercept = true;
};

struct StepwiseStep {
    bool entered = true;                   // false: removed
    int variable = 0;                      // column of X
    double f = 0.0;                        // its partial F
    double r2 = 0.0, adjR2 = 0.0;          // of the model after the step
};

struct StepwiseResult {
    bool ok = false;
    QString error;
    std::vector<int> chosen;               // columns of X in the final model, ascending
    LinearFit fit;                         // the final model: intercept (if any), then `chosen` in order
    std::vector<StepwiseStep> steps;
    CorrelationTable correlations;
    std::vector<bool> eligible;            // per column
    bool stoppedByGuard = false;           // maxSteps reached or a model recurred
};

StepwiseResult stepwise(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const StepwiseOptions& options = {});

} // namespace kg::fitting
