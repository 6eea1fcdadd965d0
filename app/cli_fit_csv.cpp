// kinegraph-cli fit --csv: least squares on any exported signal (a probe CSV of
// `run`, a spreadsheet export) with fitting/: a polynomial of a given or
// cross-validated degree, a multiple linear regression, or stepwise selection.
// Prints the coefficients with standard errors, residual SD, R^2 and adjusted R^2;
// --json writes them (keys below), --report DIR a report.md with two SVG figures.
//
// JSON: {"model": "poly"|"linear"|"stepwise", "csv", "y", "x": [...], "intercept",
//   "terms": [...], "coefficients": [...] (intercept first), "std_errors": [...],
//   "residual_sd", "r2", "adj_r2", "n", "skipped_rows", "degree" (poly),
//   "degree_selection": {...} (poly auto), "steps": [...] (stepwise),
//   "spread_correlation", "durbin_watson"} -- the last two left out, and
//   "exact_fit": true written, when every residual is 0.
#include "cli_commands.h"
#include "cli_common.h"
#include "cli_fit.h"

#include "fitting/degree_selection.h"
#include "fitting/delimited_table.h"
#include "fitting/diagnostics.h"
#include "fitting/fit_figures.h"
#include "fitting/report.h"
#include "fitting/stepwise.h"
#include "io/bounded_file.h"

#include <QCommandLineParser>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <cstdio>

namespace kg::cli {

namespace {

QJsonValue num(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

QJsonArray array(const Eigen::VectorXd& v)
{
    QJsonArray a;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.append(num(v(i)));
    return a;
}

int intOption(const QCommandLineParser& p, const char* name, int lo, int hi)
{
    bool ok = false;
    const int v = p.value(name).toInt(&ok);
    if (!ok || v < lo || v > hi)
        throw CliError{QStringLiteral("fit: --%1 '%2': expected a whole number from %3 to %4").arg(name, p.value(name)).arg(lo).arg(hi), 2};
    return v;
}

// A number within [lo, hi], bounded by its meaning (an F threshold is not negative,
// a correlation is at most 1).
double doubleOption(const QCommandLineParser& p, const char* name, double lo, double hi)
{
    bool ok = false;
    const double v = p.value(name).toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw CliError{QStringLiteral("fit: --%1 '%2' is not a number").arg(name, p.value(name)), 2};
    if (v < lo || v > hi)
        throw CliError{QStringLiteral("fit: --%1 %2 is outside %3 to %4").arg(name, p.value(name)).arg(lo).arg(hi), 2};
    return v;
}

void writeText(const QString& path, const QByteArray& text)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit())
        throw CliError{QStringLiteral("%1: cannot write: %2").arg(path, f.errorString())};
}

void writeFigure(const QString& path, const fitting::PlotSpec& spec)
{
    QString why;
    if (!fitting::writeSvg(path, spec, &why))
        throw CliError{why};
}

} // namespace

namespace {

void addFitCsvOptions(QCommandLineParser& p)
{
    p.addHelpOption();
    p.addOption({"csv", "The table to read.", "FILE"});
    p.addOption({"y", "The response column.", "COLUMN"});
    p.addOption({"x", "The predictor column(s), comma separated.", "COLUMNS"});
    p.addOption({"poly", "A polynomial in the one --x of degree N, or 'auto': the degree chosen by cross-validation.", "N|auto"});
    p.addOption({"linear", "A multiple linear regression on every --x."});
    p.addOption({"stepwise", "Stepwise selection among the --x (F-to-enter / F-to-remove)."});
    p.addOption({"where", "Fit only the rows where COLUMN equals VALUE (a number: a probed state's index, a valid "
                          "flag); repeat for several conditions, all must hold.", "COLUMN=VALUE"});
    p.addOption({"no-intercept", "Fit without the constant term (R^2 is then the uncentred one)."});
    p.addOption({"max-degree", "Highest degree --poly auto tries (default 5).", "N", "5"});
    p.addOption({"folds", "Cross-validation folds, contiguous blocks of rows (default 5).", "K", "5"});
    p.addOption({"f-enter", "Stepwise F-to-enter (default 2.0).", "F", "2.0"});
    p.addOption({"f-remove", "Stepwise F-to-remove (default 2.0).", "F", "2.0"});
    p.addOption({"collinear", "|r| from which two predictors count as collinear (default 0.95).", "R", "0.95"});
    p.addOption({"json", "Write the fit as JSON.", "OUT.json"});
    p.addOption({"report", "Write report.md and SVG figures into this folder.", "DIR"});
}

// --poly auto: the degree chosen by contiguous-block cross-validation (one-SE rule),
// printed, in the JSON and in the report.
int selectCsvDegree(const QCommandLineParser& p, const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const QString& csv,
                    bool intercept, QJsonObject& json, QString& reportBody)
{
    int degree = 0;
    const int folds = intOption(p, "folds", 2, 100);
    if (folds > y.size())
        throw CliError{QStringLiteral("fit: --folds %1 is more than the %2 rows fitted: each fold needs a row").arg(folds).arg(y.size()), 2};
    const fitting::DegreeSelection sel = fitting::selectDegree(X.col(0), y, {intOption(p, "max-degree", 1, 20), folds, intercept});
    if (!sel.ok)
        throw CliError{QStringLiteral("fit: %1: %2").arg(csv, sel.error)};
    degree = sel.chosen;
    fitting::MarkdownTable t({"degree", "CV RMSE", "CV s.e.", "R²", "adj. R²"}, "rrrrr");
    QJsonArray scores;
    std::printf("degree selection (%s-fold contiguous CV, one-SE rule): chosen %d, lowest CV RMSE at %d\n",
                qPrintable(p.value("folds")), sel.chosen, sel.best);
    for (const fitting::DegreeScore& s : sel.scores) {
        t.addRow({QString::number(s.degree), fitting::formatSignificant(s.cvRmse, 5), fitting::formatSignificant(s.cvSe, 3),
                  fitting::formatFixed(s.r2, 5), fitting::formatFixed(s.adjR2, 5)});
        scores.append(QJsonObject{{"degree", s.degree}, {"ok", s.ok}, {"cv_rmse", num(s.cvRmse)}, {"cv_se", num(s.cvSe)},
                                  {"r2", num(s.r2)}, {"adj_r2", num(s.adjR2)}});
        std::printf("  degree %2d  CV RMSE %-12s  adj R2 %s\n", s.degree, qPrintable(fitting::formatSignificant(s.cvRmse, 5)),
                    qPrintable(fitting::formatFixed(s.adjR2, 5)));
    }
    json["degree_selection"] = QJsonObject{{"chosen", sel.chosen}, {"best", sel.best}, {"folds", intOption(p, "folds", 2, 100)}, {"scores", scores}};
    reportBody += QStringLiteral("## Degree selection\n\nContiguous-block cross-validation; the lowest degree within one "
                                 "standard error of the best CV RMSE: **%1** (lowest CV RMSE at %2).\n\n%3\n")
                      .arg(sel.chosen).arg(sel.best).arg(t.toString());
    return degree;
}

// --stepwise: the selection's steps and collinear pairs printed, in the JSON and in
// the report; the chosen terms in `terms`.
fitting::LinearFit fitCsvStepwise(const QCommandLineParser& p, const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                  const QStringList& xNames, const QString& yName, const QString& csv, bool intercept,
                                  QStringList& terms, QJsonObject& json, QString& reportBody)
{
    fitting::LinearFit lf;
    fitting::StepwiseOptions o;
    o.fEnter = doubleOption(p, "f-enter", 0.0, 1e6);
    o.fRemove = doubleOption(p, "f-remove", 0.0, 1e6);
    o.collinearR = doubleOption(p, "collinear", 0.5, 1.0);
    o.intercept = intercept;
    const fitting::StepwiseResult sw = fitting::stepwise(X, y, o);
    if (!sw.ok)
        throw CliError{QStringLiteral("fit: %1: %2").arg(csv, sw.error)};
    lf = sw.fit;
    if (intercept)
        terms << "intercept";
    for (int j : sw.chosen)
        terms << xNames[j];
    QJsonArray steps;
    fitting::MarkdownTable t({"step", "action", "variable", "partial F", "R²", "adj. R²"}, "rllrrr");
    for (size_t k = 0; k < sw.steps.size(); ++k) {
        const fitting::StepwiseStep& s = sw.steps[k];
        steps.append(QJsonObject{{"action", s.entered ? "enter" : "remove"}, {"variable", xNames[s.variable]},
                                 {"f", num(s.f)}, {"r2", num(s.r2)}, {"adj_r2", num(s.adjR2)}});
        t.addRow({QString::number(k + 1), s.entered ? "enter" : "remove", xNames[s.variable], fitting::formatSignificant(s.f, 5),
                  fitting::formatFixed(s.r2, 5), fitting::formatFixed(s.adjR2, 5)});
        std::printf("step %zu: %s %s (F = %s)\n", k + 1, s.entered ? "enter" : "remove", qPrintable(xNames[s.variable]),
                    qPrintable(fitting::formatSignificant(s.f, 5)));
    }
    QStringList flagged;
    for (const fitting::CollinearPair& c : sw.correlations.collinear)
        flagged << QStringLiteral("%1 ~ %2 (r = %3)").arg(xNames[c.a], xNames[c.b], fitting::formatFixed(c.r, 3));
    for (const QString& f : flagged)
        std::printf("collinear: %s: only the one more correlated with %s is eligible\n", qPrintable(f), qPrintable(yName));
    if (sw.stoppedByGuard)
        std::printf("note: the selection stopped at its cycle guard (a model recurred or the step limit was reached)\n");
    json["model"] = "stepwise";
    json["steps"] = steps;
    json["collinear"] = QJsonArray::fromStringList(flagged);
    reportBody += QStringLiteral("## Stepwise selection\n\nF-to-enter %1, F-to-remove %2; collinear (|r| ≥ %3): %4.\n\n%5\n")
                      .arg(o.fEnter).arg(o.fRemove).arg(o.collinearR)
                      .arg(flagged.isEmpty() ? QStringLiteral("none") : flagged.join(QLatin1String("; ")), t.toString());
    return lf;
}

// The --csv table's y and x columns, in the rows --where keeps (printed: the rows
// skipped for a missing value, the rows kept).
struct CsvRows {
    Eigen::VectorXd y;
    Eigen::MatrixXd X;
    int skippedRows = 0;
};

CsvRows readCsvRows(const QCommandLineParser& p, const QString& csv, const QString& yName, const QStringList& xNames)
{
    QStringList whereNames;
    std::vector<double> whereValues;
    for (const QString& w : p.values("where")) {
        const qsizetype eq = w.indexOf(QLatin1Char('='));
        bool ok = false;
        const double v = eq > 0 ? w.mid(eq + 1).toDouble(&ok) : 0.0;
        if (eq <= 0 || !ok)
            throw CliError{QStringLiteral("fit: --where '%1': expected COLUMN=NUMBER").arg(w), 2};
        whereNames << w.left(eq);
        whereValues.push_back(v);
    }

    fitting::NumericColumns table;
    QString why;
    if (!fitting::readNumericColumns(csv, QStringList{yName} + xNames + whereNames, &table, &why))
        throw CliError{QStringLiteral("fit: %1").arg(why)};
    if (table.skippedRows > 0)
        std::printf("note: skipped %d of %d rows with a missing value (NaN or empty; first at %s:%d)\n", table.skippedRows,
                    table.rowsRead, qPrintable(csv), table.firstSkippedLine);
    // --where: keep the rows whose condition columns hold the values.
    std::vector<Eigen::Index> kept;
    for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
        bool all = true;
        for (std::size_t k = 0; k < whereValues.size(); ++k)
            all = all && std::abs(table.values(r, 1 + xNames.size() + Eigen::Index(k)) - whereValues[k]) <= 1e-9;
        if (all)
            kept.push_back(r);
    }
    if (!whereNames.isEmpty())
        std::printf("where %s: %zu of %lld rows\n", qPrintable(p.values("where").join(QLatin1String(", "))), kept.size(),
                    static_cast<long long>(table.values.rows()));
    Eigen::MatrixXd rows(Eigen::Index(kept.size()), table.values.cols());
    for (std::size_t i = 0; i < kept.size(); ++i)
        rows.row(Eigen::Index(i)) = table.values.row(kept[i]);
    return {rows.col(0), rows.middleCols(1, xNames.size()), table.skippedRows};
}

// What a --csv fit writes with --report: report.md and the SVG figures.
struct CsvFitReport {
    QString csv, yName, model;
    QStringList xNames, terms;
    bool intercept = true, poly = false;
    int skippedRows = 0;
    QString body;
};

void writeFitCsvReport(const QString& dir, const CsvFitReport& r, const fitting::LinearFit& lf, const fitting::Diagnostics& dg,
                       const Eigen::MatrixXd& X, const Eigen::VectorXd& y)
{
    if (!QDir().mkpath(dir))
        throw CliError{QStringLiteral("%1: cannot make the folder").arg(dir)};
    const QString& model = r.model;
    const QString &yName = r.yName, &csv = r.csv;
    const QStringList &xNames = r.xNames, &terms = r.terms;
    const bool poly = r.poly, intercept = r.intercept;
    if (poly)
        writeFigure(QDir(dir).filePath("fit.svg"),
                    fitting::polynomialFigure(X.col(0), y, fitting::fullPolynomial(lf), QStringLiteral("%1 vs %2").arg(yName, xNames[0]), xNames[0], yName));
    else
        writeFigure(QDir(dir).filePath("fit.svg"), fitting::observedFigure(lf, y, QStringLiteral("%1: observed vs predicted").arg(yName), yName));
    writeFigure(QDir(dir).filePath("residuals.svg"), fitting::residualFigure(lf, QStringLiteral("%1: residuals vs predicted").arg(yName), yName));
    fitting::MarkdownTable stats({"n", "skipped rows", "residual SD", "R²", "adj. R²", "corr(|e|, ŷ)", "Durbin-Watson"}, "rrrrrrr");
    stats.addRow({QString::number(lf.n), QString::number(r.skippedRows), fitting::formatSignificant(lf.residualSd, 6),
                  fitting::formatFixed(lf.r2, 6), fitting::formatFixed(lf.adjR2, 6), fitting::formatFixed(dg.spreadCorrelation, 3),
                  fitting::formatFixed(dg.durbinWatson, 3)});
    const QString md = QStringLiteral("# Fit of %1\n\nData: `%2`. Model: %3%4.\n\n%5\n## Coefficients\n\n%6\n%7\n"
                                      "![%1 vs the fit](fit.svg)\n\n![residuals vs predicted](residuals.svg)\n")
                           .arg(yName, csv, model, intercept ? QString() : QStringLiteral(", no intercept"), r.body,
                                fitting::coefficientTable(terms, lf), stats.toString());
    writeText(QDir(dir).filePath("report.md"), md.toUtf8());
    std::printf("wrote %s\n", qPrintable(QDir(dir).filePath("report.md")));
}

} // namespace

int fitCsvCommand(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription("Fit a least-squares regression to columns of a CSV (a probe CSV of run, a spreadsheet "
                                "export: ',', ';' or tab separated, with a header row).");
    addFitCsvOptions(p);
    if (!p.parse(args))
        throw CliError{QStringLiteral("fit: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    for (const char* required : {"csv", "y", "x"})
        if (!p.isSet(required))
            throw CliError{QStringLiteral("fit: --csv mode needs --%1 (try fit --csv FILE --help)").arg(required), 2};
    const int models = int(p.isSet("poly")) + int(p.isSet("linear")) + int(p.isSet("stepwise"));
    if (models != 1)
        throw CliError{QStringLiteral("fit: give exactly one of --poly N, --poly auto, --linear, --stepwise"), 2};
    const bool intercept = !p.isSet("no-intercept");
    const QString csv = p.value("csv"), yName = p.value("y");
    const QStringList xNames = p.value("x").split(QLatin1Char(','), Qt::SkipEmptyParts);
    if (xNames.isEmpty())
        throw CliError{QStringLiteral("fit: --x names no column"), 2};
    // y among its own predictors fits itself (R² = 1), which means nothing.
    if (xNames.contains(yName))
        throw CliError{QStringLiteral("fit: --x names the response column '%1' too: a fit of y on itself means nothing").arg(io::quoteInput(yName, 40)), 2};
    for (const QString& x : xNames)
        if (xNames.count(x) > 1)
            throw CliError{QStringLiteral("fit: --x names the column '%1' twice").arg(io::quoteInput(x, 40)), 2};
    const bool poly = p.isSet("poly");
    const bool autoDegree = poly && p.value("poly") == QLatin1String("auto");
    int degree = 0;
    if (poly) {
        if (xNames.size() != 1)
            throw CliError{QStringLiteral("fit: --poly fits one --x column, not %1").arg(xNames.size()), 2};
        if (!autoDegree)
            degree = intOption(p, "poly", 1, 20);
    }

    const CsvRows rows = readCsvRows(p, csv, yName, xNames);
    const Eigen::VectorXd& y = rows.y;
    const Eigen::MatrixXd& X = rows.X;

    QJsonObject json{{"csv", csv}, {"y", yName}, {"x", QJsonArray::fromStringList(xNames)}, {"intercept", intercept},
                     {"skipped_rows", rows.skippedRows}};
    if (p.isSet("where"))
        json["where"] = QJsonArray::fromStringList(p.values("where"));
    QString reportBody;
    fitting::LinearFit lf;
    QStringList terms;
    if (poly) {
        if (autoDegree)
            degree = selectCsvDegree(p, X, y, csv, intercept, json, reportBody);
        lf = fitting::fitPolynomial(X.col(0), y, degree, intercept);
        terms = fitting::polynomialTerms(xNames[0], degree, intercept);
        json["model"] = "poly";
        json["degree"] = degree;
    } else if (p.isSet("linear")) {
        lf = fitting::fitLinear(X, y, intercept);
        terms = (intercept ? QStringList{"intercept"} : QStringList{}) + xNames;
        json["model"] = "linear";
    } else {
        lf = fitCsvStepwise(p, X, y, xNames, yName, csv, intercept, terms, json, reportBody);
    }
    if (!lf.ok)
        throw CliError{QStringLiteral("fit: %1: %2").arg(csv, lf.error)};
    const fitting::Diagnostics dg = fitting::diagnose(lf);

    std::printf("%-24s %22s %22s\n", "term", "coefficient", "std. error");
    for (Eigen::Index k = 0; k < lf.coefficients.size(); ++k)
        std::printf("%-24s %22.15g %22.15g\n", qPrintable(terms[k]), lf.coefficients(k), lf.stdErrors(k));
    std::printf("n %d, residual SD %.15g, R2 %.15g, adjusted R2 %.15g\n", lf.n, lf.residualSd, lf.r2, lf.adjR2);
    // An exact fit (every residual 0) has no residual statistics: they are left out,
    // and said so, rather than written as null.
    const bool exact = lf.rss == 0.0;
    if (exact)
        std::printf("diagnostics: the residuals are all 0 (an exact fit): no residual spread or Durbin-Watson\n");
    else
        std::printf("diagnostics: corr(|residual|, predicted) %s, Durbin-Watson %s\n",
                    qPrintable(fitting::formatFixed(dg.spreadCorrelation, 3)), qPrintable(fitting::formatFixed(dg.durbinWatson, 3)));

    json["terms"] = QJsonArray::fromStringList(terms);
    json["coefficients"] = array(lf.coefficients);
    json["std_errors"] = array(lf.stdErrors);
    json["residual_sd"] = num(lf.residualSd);
    json["r2"] = num(lf.r2);
    json["adj_r2"] = num(lf.adjR2);
    json["n"] = lf.n;
    if (exact) {
        json["exact_fit"] = true;
    } else {
        json["spread_correlation"] = num(dg.spreadCorrelation);
        json["durbin_watson"] = num(dg.durbinWatson);
    }
    if (p.isSet("json"))
        writeText(p.value("json"), QJsonDocument(json).toJson(QJsonDocument::Indented));

    if (p.isSet("report")) {
        const QString model = poly ? QStringLiteral("polynomial of degree %1 in %2").arg(degree).arg(xNames[0])
                                   : QStringLiteral("%1 regression on %2").arg(p.isSet("linear") ? "linear" : "stepwise", xNames.join(", "));
        writeFitCsvReport(p.value("report"), {csv, yName, model, xNames, terms, intercept, poly, rows.skippedRows, reportBody}, lf, dg, X, y);
    }
    return 0;
}

} // namespace kg::cli
