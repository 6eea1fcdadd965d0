// The sport report of kinegraph-cli fit (fit_report.h).
#include "fit_report.h"

#include "run_error.h"

#include "fitting/degree_selection.h"
#include "fitting/diagnostics.h"
#include "fitting/fit_figures.h"
#include "fitting/report.h"
#include "fitting/stepwise.h"

#include <QDir>
#include <QSaveFile>

namespace kg::runs {

namespace {

constexpr int kCandidates = body::kTrackerCount * body::kChannelCount;

body::Variable candidate(int j) { return {body::Tracker(j / body::kChannelCount), body::Channel(j % body::kChannelCount)}; }

QString unitOf(const body::Variable& v) { return int(v.channel) < 3 ? QStringLiteral("m") : QStringLiteral("deg"); }

const char* limbName(body::Group g, int side)
{
    static const char* names[] = {"left_arm", "right_arm", "left_leg", "right_leg"};
    return names[(g == body::Group::Upper ? 0 : 2) + side];
}

QString caseTitle(const body::CaseSpec& c)
{
    return QStringLiteral("%1 %2, %3 (%4)").arg(c.group == body::Group::Upper ? "upper" : "lower", c.state,
                                                body::travelName(c.travel), c.motion);
}

void figure(const QString& path, const fitting::PlotSpec& spec)
{
    QString why;
    if (!fitting::writeSvg(path, spec, &why))
        throw RunError{why};
}

// The 3 x 6 grid of r(UA, channel), the collinear pairs, the eligible channels.
QString correlationSection(const fitting::CorrelationTable& t, const std::vector<bool>& eligible)
{
    fitting::MarkdownTable grid({"tracker", "Tx", "Ty", "Tz", "Rx", "Ry", "Rz"}, "lrrrrrr");
    for (int tr = 0; tr < body::kTrackerCount; ++tr) {
        QStringList row{candidate(tr * body::kChannelCount).name().section('.', 0, 0)};
        for (int ch = 0; ch < body::kChannelCount; ++ch) {
            const int j = tr * body::kChannelCount + ch;
            row << fitting::formatFixed(t.withTarget(j), 3) + (eligible[size_t(j)] ? QString() : QStringLiteral("*"));
        }
        grid.addRow(row);
    }
    QStringList pairs;
    for (const fitting::CollinearPair& c : t.collinear)
        pairs << QStringLiteral("%1 ~ %2 (r = %3)").arg(candidate(c.a).name(), candidate(c.b).name(), fitting::formatFixed(c.r, 3));
    return QStringLiteral("Correlation of UA with each channel (* = not eligible for the stepwise regression: constant, "
                          "or the less correlated member of a collinear pair):\n\n%1\nCollinear pairs (|r| ≥ 0.95): %2.\n\n")
        .arg(grid.toString(), pairs.isEmpty() ? QStringLiteral("none") : pairs.join(QLatin1String("; ")));
}

QString stepwiseSection(const fitting::StepwiseResult& sw)
{
    if (!sw.ok)
        return QStringLiteral("Stepwise regression: not fitted (%1).\n\n").arg(sw.error);
    QStringList steps;
    for (const fitting::StepwiseStep& s : sw.steps)
        steps << QStringLiteral("%1 %2 (F %3)").arg(s.entered ? "+" : "−", candidate(s.variable).name(), fitting::formatSignificant(s.f, 4));
    QStringList terms{QStringLiteral("intercept")};
    for (int j : sw.chosen)
        terms << candidate(j).name();
    return QStringLiteral("Stepwise regression (F-in 2.0, F-out 2.0): steps %1; chosen **%2**; R² %3, adjusted R² **%4**, "
                          "residual SD %5 deg%6.\n\n%7\n")
        .arg(steps.isEmpty() ? QStringLiteral("none") : steps.join(QLatin1String(", ")),
             sw.chosen.empty() ? QStringLiteral("nothing") : terms.mid(1).join(QLatin1String(", ")),
             fitting::formatFixed(sw.fit.r2, 3), fitting::formatFixed(sw.fit.adjR2, 3), fitting::formatSignificant(sw.fit.residualSd, 4),
             sw.stoppedByGuard ? QStringLiteral(" (stopped by the cycle guard)") : QString(), fitting::coefficientTable(terms, sw.fit));
}

// The report's section on one case and limb fitted from `rows` of `frames`: stepwise
// and correlations on every channel, the case's polynomial and the CV-selected one,
// coefficients and figures (written into `dir`); appends the summary's cells to `row`.
QString fittedLimbSection(const std::vector<body::FitFrame>& frames, const std::vector<int>& rows, const body::CaseSpec& c,
                          size_t k, const QString& limb, int limbIndex, const SportReportSetup& setup, const QDir& dir,
                          QStringList& row)
{
    const int n = int(rows.size());
    QString sections;
    Eigen::MatrixXd X(n, kCandidates);
    Eigen::VectorXd y(n), x(n);
    for (int i = 0; i < n; ++i) {
        const body::FitFrame& f = frames[size_t(rows[size_t(i)])];
        for (int j = 0; j < kCandidates; ++j)
            X(i, j) = f.x.get(candidate(j));
        y(i) = f.ua[size_t(limbIndex)];
        x(i) = f.x.get(c.variable);
    }
    sections += QStringLiteral("%1 frames.\n\n").arg(n);

    // Correlations and stepwise on all 18 channels.
    const fitting::StepwiseResult sw = fitting::stepwise(X, y);
    const fitting::CorrelationTable corr = sw.ok ? sw.correlations : fitting::correlate(X, y);
    sections += correlationSection(corr, sw.ok ? sw.eligible : fitting::eligibleColumns(corr));
    sections += stepwiseSection(sw);

    // The case's polynomial and the CV choice.
    const fitting::LinearFit given = fitting::fitPolynomial(x, y, c.degree);
    const fitting::DegreeSelection sel = fitting::selectDegree(x, y, {setup.maxDegree, setup.folds, true});
    const fitting::LinearFit chosen = sel.ok ? fitting::fitPolynomial(x, y, sel.chosen) : fitting::LinearFit{};
    fitting::MarkdownTable formulas({"formula", "degree", "R²", "adj. R²", "residual SD (deg)", "corr(|e|, ŷ)", "Durbin-Watson"},
                                "lrrrrrr");
    auto formulaRow = [&](const QString& what, int degree, const fitting::LinearFit& f) {
        if (!f.ok) {
            formulas.addRow({what, QString::number(degree), QStringLiteral("not fitted: %1").arg(f.error)});
            return;
        }
        const fitting::Diagnostics d = fitting::diagnose(f);
        formulas.addRow({what, QString::number(degree), fitting::formatFixed(f.r2, 3), fitting::formatFixed(f.adjR2, 3),
                         fitting::formatSignificant(f.residualSd, 4), fitting::formatFixed(d.spreadCorrelation, 3),
                         fitting::formatFixed(d.durbinWatson, 3)});
    };
    formulaRow(QStringLiteral("case's degree (in the set)"), c.degree, given);
    if (sel.ok)
        formulaRow(QStringLiteral("CV-selected degree"), sel.chosen, chosen);
    sections += QStringLiteral("Polynomial on %1 (%2):\n\n%3\n").arg(c.variable.name(), unitOf(c.variable), formulas.toString());
    if (sel.ok) {
        QStringList cv;
        for (const fitting::DegreeScore& s : sel.scores)
            cv << QStringLiteral("%1: %2").arg(s.degree).arg(s.ok ? fitting::formatSignificant(s.cvRmse, 4) : QStringLiteral("-"));
        sections += QStringLiteral("CV RMSE by degree (%1 contiguous folds; lowest at %2, chosen %3 by the one-SE rule): %4.\n\n")
                        .arg(setup.folds).arg(sel.best).arg(sel.chosen).arg(cv.join(QLatin1String(", ")));
    } else {
        sections += QStringLiteral("CV degree selection: %1.\n\n").arg(sel.error);
    }
    if (given.ok) {
        sections += fitting::coefficientTable(fitting::polynomialTerms(c.variable.name(), c.degree, true), given) + "\n";
        const QString stem = QStringLiteral("case%1_%2").arg(k + 1).arg(limb);
        const QString title = QStringLiteral("case %1 %2: UA vs %3, degree %4").arg(k + 1).arg(limb, c.variable.name()).arg(c.degree);
        figure(dir.filePath(stem + "_fit.svg"),
               fitting::polynomialFigure(x, y, given.coefficients, title,
                                     QStringLiteral("%1 (%2)").arg(c.variable.name(), unitOf(c.variable)), "UA (deg)"));
        figure(dir.filePath(stem + "_residuals.svg"),
               fitting::residualFigure(given, QStringLiteral("case %1 %2: residuals vs predicted").arg(k + 1).arg(limb), "UA (deg)"));
        sections += QStringLiteral("![UA vs %1](%2_fit.svg) ![residuals](%2_residuals.svg)\n\n").arg(c.variable.name(), stem);
    }
    QStringList swVars;
    for (int j : sw.chosen)
        swVars << candidate(j).name();
    row << (given.ok ? fitting::formatFixed(given.r2, 3) : "-") << (given.ok ? fitting::formatFixed(given.adjR2, 3) : "-")
        << (given.ok ? fitting::formatSignificant(given.residualSd, 4) : "-") << (sel.ok ? QString::number(sel.chosen) : "-")
        << (chosen.ok ? fitting::formatFixed(chosen.adjR2, 3) : "-") << (sw.ok ? swVars.join(", ") : "-")
        << (sw.ok ? fitting::formatFixed(sw.fit.adjR2, 3) : "-");
    return sections;
}

} // namespace

void writeSportReport(const std::vector<body::FitFrame>& frames, const std::vector<body::CaseSpec>& cases,
                      const SportReportSetup& setup, const std::function<void(int, int)>& progress)
{
    if (!QDir().mkpath(setup.dir))
        throw RunError{QStringLiteral("%1: cannot make the folder").arg(setup.dir)};
    const QDir dir(setup.dir);
    fitting::MarkdownTable summary({"case", "limb", "n", "x", "degree", "R²", "adj. R²", "res. SD (deg)", "CV degree",
                                "CV adj. R²", "stepwise", "stepwise adj. R²"},
                               "lllllrrrrrlr");
    QString sections;
    const int total = int(cases.size()) * 2;
    int done = 0;
    for (size_t k = 0; k < cases.size(); ++k) {
        const body::CaseSpec& c = cases[k];
        sections += QStringLiteral("## Case %1: %2\n\n").arg(k + 1).arg(caseTitle(c));
        for (int side = 0; side < 2; ++side) {
            const QString limb = QString::fromLatin1(limbName(c.group, side));
            const int limbIndex = (c.group == body::Group::Upper ? 0 : 2) + side;
            sections += QStringLiteral("### %1\n\n").arg(limb);
            const std::vector<int> rows = body::caseFrameIndices(frames, c, side);
            const int n = int(rows.size());
            QStringList row{QString::number(k + 1), limb, QString::number(n), c.variable.name(), QString::number(c.degree)};
            if (n < body::minimumFitFrames(c.degree, setup.minFrames)) {
                sections += QStringLiteral("Not fitted: %1 usable frames (need %2); the set holds a constant there "
                                           "(their mean UA, or the calibration swivel when there are none).\n\n")
                                .arg(n).arg(body::minimumFitFramesText(c.degree, setup.minFrames));
                summary.addRow(row << "-" << "-" << "-" << "-" << "-" << "-" << "-");
                if (progress)
                    progress(++done, total);
                continue;
            }
            sections += fittedLimbSection(frames, rows, c, k, limb, limbIndex, setup, dir, row);
            summary.addRow(row);
            if (progress)
                progress(++done, total);
        }
    }
    const QString md = QStringLiteral("# Regression analysis: %1\n\nTraining data: %2; %3 frames. UA in degrees; channels relative "
                                      "to each take's first frame (Tx, Ty, Tz in m; Rx, Ry, Rz in degrees). Method: METHOD.md "
                                      "section 5. Consecutive frames are strongly autocorrelated, so n overstates the evidence "
                                      "(see the Durbin-Watson column).\n\n## Summary\n\n%4\n%5")
                           .arg(setup.sport, setup.sources.join(QLatin1String(", "))).arg(frames.size())
                           .arg(summary.toString(), sections);
    QSaveFile f(dir.filePath("report.md"));
    const QByteArray text = md.toUtf8();
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit())
        throw RunError{QStringLiteral("%1: cannot write: %2").arg(dir.filePath("report.md"), f.errorString())};
}

} // namespace kg::runs
