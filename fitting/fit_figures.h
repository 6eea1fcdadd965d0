// The two figures of every fitted formula in a report (the paper's Figs. 5-11):
// the response against the predictor with the fitted polynomial drawn over it, and
// the residuals against the predicted values with a zero line. Also the
// coefficient table of a fit. Thread: pure functions, any thread.
#pragma once

#include "least_squares.h"
#include "svg_plot.h"

#include <QStringList>

namespace kg::fitting {

// Scatter of (x, y) and the polynomial c0 + c1 x + ... (ascending; c0 included
// even when fitted without an intercept: pass 0) on 200 vertices over x's range.
PlotSpec polynomialFigure(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& coefficients,
                          const QString& title, const QString& xLabel, const QString& yLabel);

// Observed against predicted, with the identity line as the "curve" (multiple
// regressions, where there is no single x to plot against).
PlotSpec observedFigure(const LinearFit& fit, const Eigen::VectorXd& y, const QString& title, const QString& yLabel);

// Residuals against the predicted values, zero line.
PlotSpec residualFigure(const LinearFit& fit, const QString& title, const QString& yLabel);

// Markdown: term | coefficient | std. error, one row per coefficient (terms in the
// fit's order), numbers with 6 significant digits.
QString coefficientTable(const QStringList& terms, const LinearFit& fit);

// Polynomial term names: "intercept", "x", "x^2", ... (without the intercept when
// `intercept` is false).
QStringList polynomialTerms(const QString& x, int degree, bool intercept);

} // namespace kg::fitting
