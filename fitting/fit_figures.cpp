#include "fit_figures.h"

#include "report.h"

namespace kg::fitting {

namespace {

std::vector<double> toStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

} // namespace

PlotSpec polynomialFigure(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& coefficients,
                          const QString& title, const QString& xLabel, const QString& yLabel)
{
    PlotSpec s;
    s.title = title;
    s.xLabel = xLabel;
    s.yLabel = yLabel;
    s.px = toStd(x);
    s.py = toStd(y);
    if (x.size() > 0) {
        const double lo = x.minCoeff(), hi = x.maxCoeff();
        constexpr int kVertices = 200;
        for (int i = 0; i < kVertices; ++i) {
            const double v = lo + (hi - lo) * i / (kVertices - 1);
            s.cx.push_back(v);
            s.cy.push_back(evaluatePolynomial(coefficients, v));
        }
    }
    return s;
}

PlotSpec observedFigure(const LinearFit& fit, const Eigen::VectorXd& y, const QString& title, const QString& yLabel)
{
    PlotSpec s;
    s.title = title;
    s.xLabel = QStringLiteral("predicted %1").arg(yLabel);
    s.yLabel = QStringLiteral("observed %1").arg(yLabel);
    s.px = toStd(fit.fitted);
    s.py = toStd(y);
    if (fit.fitted.size() > 0) {
        s.cx = {fit.fitted.minCoeff(), fit.fitted.maxCoeff()};
        s.cy = s.cx;
    }
    return s;
}

PlotSpec residualFigure(const LinearFit& fit, const QString& title, const QString& yLabel)
{
    PlotSpec s;
    s.title = title;
    s.xLabel = QStringLiteral("predicted %1").arg(yLabel);
    s.yLabel = QStringLiteral("residual %1").arg(yLabel);
    s.px = toStd(fit.fitted);
    s.py = toStd(fit.residuals);
    s.zeroLine = true;
    return s;
}

QString coefficientTable(const QStringList& terms, const LinearFit& fit)
{
    MarkdownTable t({QStringLiteral("term"), QStringLiteral("coefficient"), QStringLiteral("std. error")}, QStringLiteral("lrr"));
    for (Eigen::Index k = 0; k < fit.coefficients.size(); ++k)
        t.addRow({k < terms.size() ? terms[k] : QStringLiteral("b%1").arg(k), formatSignificant(fit.coefficients(k), 6),
                  formatSignificant(fit.stdErrors(k), 6)});
    return t.toString();
}

QStringList polynomialTerms(const QString& x, int degree, bool intercept)
{
    QStringList t;
    if (intercept)
        t << QStringLiteral("intercept");
    for (int d = 1; d <= degree; ++d)
        t << (d == 1 ? x : QStringLiteral("%1^%2").arg(x).arg(d));
    return t;
}

} // namespace kg::fitting
