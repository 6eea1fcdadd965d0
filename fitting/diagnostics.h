// Regression diagnostics of a fit (METHOD.md section 5: the paper's residuals vs
// predicted values showed unequal variance and non-linearity, Fig. 5).
//
//   r2, adjR2, residualSd, the coefficients' standard errors: as in LinearFit.
//   predicted / residuals: the residual-vs-predicted series (for svg_plot.h).
//   spreadCorrelation: Pearson r of |residual| with the predicted value, a simple
//     heteroscedasticity indicator: near 0 for constant variance, clearly positive
//     when the scatter grows with the prediction (a funnel), negative when it
//     shrinks. NaN when either is constant. (Not a formal test: with autocorrelated
//     mocap samples no p-value would be honest.)
//   durbinWatson: sum (e_i - e_{i-1})^2 / sum e_i^2 in the rows' order: about 2 for
//     independent residuals, near 0 for strongly autocorrelated ones (consecutive
//     mocap frames); it says how far the n of a fit overstates the evidence. NaN
//     for a perfect fit.
// Thread: pure function, any thread.
#pragma once

#include "least_squares.h"

namespace kg::fitting {

struct Diagnostics {
    double r2 = 0.0, adjR2 = 0.0, residualSd = 0.0;
    Eigen::VectorXd stdErrors;
    Eigen::VectorXd predicted, residuals;
    double spreadCorrelation = 0.0;
    double durbinWatson = 0.0;
};

// `fit` must be ok.
Diagnostics diagnose(const LinearFit& fit);

} // namespace kg::fitting
