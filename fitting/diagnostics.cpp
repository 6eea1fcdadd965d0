#include "diagnostics.h"

#include "correlation.h"

#include <limits>

namespace kg::fitting {

Diagnostics diagnose(const LinearFit& fit)
{
    Diagnostics d;
    d.r2 = fit.r2;
    d.adjR2 = fit.adjR2;
    d.residualSd = fit.residualSd;
    d.stdErrors = fit.stdErrors;
    d.predicted = fit.fitted;
    d.residuals = fit.residuals;
    d.spreadCorrelation = pearson(fit.residuals.cwiseAbs(), fit.fitted);
    const Eigen::Index n = fit.residuals.size();
    const double ss = fit.residuals.squaredNorm();
    if (n >= 2 && ss > 0) {
        const Eigen::VectorXd diff = fit.residuals.tail(n - 1) - fit.residuals.head(n - 1);
        d.durbinWatson = diff.squaredNorm() / ss;
    } else {
        d.durbinWatson = std::numeric_limits<double>::quiet_NaN();
    }
    return d;
}

} // namespace kg::fitting
