// fitting/: correlations, collinear pairs, stepwise selection, degree selection by
// contiguous-block cross-validation, diagnostics, delimited tables, markdown tables,
// SVG plots -- on constructed data with known answers.
#include "fitting/correlation.h"
#include "fitting/degree_selection.h"
#include "fitting/delimited_table.h"
#include "fitting/diagnostics.h"
#include "fitting/report.h"
#include "fitting/ridge.h"
#include "fitting/least_squares.h"
#include "fitting/stepwise.h"
#include "fitting/svg_plot.h"

#include <QTest>
#include <QXmlStreamReader>

#include <cmath>
#include <random>

using namespace kg::fitting;

namespace {

struct SvgCounts {
    bool wellFormed = false;
    int circles = 0, polylines = 0, lines = 0, texts = 0;
    QString error;
};

SvgCounts parseSvg(const QString& text)
{
    SvgCounts c;
    QXmlStreamReader r(text);
    while (!r.atEnd()) {
        if (r.readNext() != QXmlStreamReader::StartElement)
            continue;
        c.circles += r.name() == QLatin1String("circle") ? 1 : 0;
        c.polylines += r.name() == QLatin1String("polyline") ? 1 : 0;
        c.lines += r.name() == QLatin1String("line") ? 1 : 0;
        c.texts += r.name() == QLatin1String("text") ? 1 : 0;
    }
    c.wellFormed = !r.hasError();
    c.error = r.errorString();
    return c;
}

} // namespace

class TestFitting : public QObject {
    Q_OBJECT
private slots:
    void pearsonKnownValues();
    void collinearPairsAndEligibility();
    void stepwiseFindsTheModel();
    void stepwiseGuards();
    void contiguousFoldsAreBlocks();
    void degreeSelectionPicksCubic();
    void degreeSelectionIsDeterministic();
    void diagnosticsSpreadAndDurbinWatson();
    void errorsOnBadData();
    void ridgeMatchesItsDefinition();
    void delimitedTableFormats();
    void delimitedTableErrors();
    void markdownTable();
    void svgIsWellFormed();
    void svgDecimates();
};

void TestFitting::pearsonKnownValues()
{
    Eigen::VectorXd a(5), b(5);
    a << 1, 2, 3, 4, 5;
    b << 2, 4, 5, 4, 5;
    QCOMPARE(pearson(a, b), 6.0 / std::sqrt(60.0));   // 0.7745966692...
    QCOMPARE(pearson(a, 2.0 * a), 1.0);
    QCOMPARE(pearson(a, -3.0 * a + Eigen::VectorXd::Constant(5, 7.0)), -1.0);
    QVERIFY(std::isnan(pearson(a, Eigen::VectorXd::Constant(5, 1.0))));
    QVERIFY(std::isnan(pearson(a.head(1), b.head(1))));
}

void TestFitting::collinearPairsAndEligibility()
{
    Eigen::MatrixXd X(6, 3);
    X.col(0) << 1, 2, 3, 4, 5, 6;
    X.col(1) << 1.1, 2.0, 2.9, 4.1, 5.0, 6.1;   // ~ column 0
    X.col(2) << 1, -1, 1, -1, 1, -1;
    Eigen::VectorXd y(6);
    y << 1.2, 2.0, 2.9, 4.0, 5.0, 6.0;
    const CorrelationTable t = correlate(X, y, 0.95);
    QCOMPARE(int(t.collinear.size()), 1);
    QCOMPARE(t.collinear[0].a, 0);
    QCOMPARE(t.collinear[0].b, 1);
    QVERIFY(t.collinear[0].r > 0.99);
    QCOMPARE(t.between(0, 1), t.between(1, 0));
    const std::vector<bool> ok = eligibleColumns(t);
    // Of the pair, the one more correlated with y stays.
    const bool keep0 = std::abs(t.withTarget(0)) >= std::abs(t.withTarget(1));
    QCOMPARE(bool(ok[0]), keep0);
    QCOMPARE(bool(ok[1]), !keep0);
    QVERIFY(ok[2]);
    // A higher threshold flags nothing.
    QVERIFY(correlate(X, y, 0.9999).collinear.empty());
}

void TestFitting::stepwiseFindsTheModel()
{
    // y = 1 + 2 x1 - 3 x3 + noise; x2 irrelevant; x4 = x1 + small noise (r ~ 0.98).
    std::mt19937 rng(7);
    std::normal_distribution<double> N(0.0, 1.0);
    const int n = 400;
    Eigen::MatrixXd X(n, 4);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) {
        X(i, 0) = N(rng);
        X(i, 1) = N(rng);
        X(i, 2) = N(rng);
        X(i, 3) = N(rng);
        y(i) = N(rng);
    }
    // The noise is made exactly orthogonal to x1, x2, x3 in the sample: x2 then
    // adds nothing given x1 and x3 (partial F 0), by construction, not by luck.
    const Eigen::VectorXd noise = fitLinear(X.leftCols(3), y).residuals;
    y = (1.0 + 2.0 * X.col(0).array() - 3.0 * X.col(2).array() + 0.5 * noise.array()).matrix();
    // x4 = x1 + 0.2 e with e exactly uncorrelated with y and x1 in the sample, so
    // x1 is the member of the pair more correlated with y by construction.
    Eigen::MatrixXd yx1(n, 2);
    yx1 << y, X.col(0);
    X.col(3) = X.col(0) + 0.2 * fitLinear(yx1, X.col(3)).residuals;
    const StepwiseResult r = stepwise(X, y);
    QVERIFY2(r.ok, qPrintable(r.error));
    QCOMPARE(r.chosen, (std::vector<int>{0, 2}));
    QCOMPARE(int(r.correlations.collinear.size()), 1);
    QCOMPARE(r.correlations.collinear[0].a, 0);
    QCOMPARE(r.correlations.collinear[0].b, 3);
    QVERIFY(r.eligible[0] && !r.eligible[3]);
    QVERIFY(!r.stoppedByGuard);
    // Steps: x3 (the strongest) enters first, then x1.
    QCOMPARE(int(r.steps.size()), 2);
    QVERIFY(r.steps[0].entered && r.steps[0].variable == 2);
    QVERIFY(r.steps[1].entered && r.steps[1].variable == 0);
    QVERIFY(r.steps[1].f > 100);
    QCOMPARE(int(r.fit.coefficients.size()), 3);
    QVERIFY(std::abs(r.fit.coefficients(1) - 2.0) < 0.1);
    QVERIFY(std::abs(r.fit.coefficients(2) + 3.0) < 0.1);
    QVERIFY(r.fit.adjR2 > 0.95 && r.fit.adjR2 < r.fit.r2);
}

void TestFitting::stepwiseGuards()
{
    // Pure noise: nothing (or little) enters; the intercept-only model is a fit.
    std::mt19937 rng(3);
    std::normal_distribution<double> N(0.0, 1.0);
    Eigen::MatrixXd X(50, 3);
    Eigen::VectorXd y(50);
    for (int i = 0; i < 50; ++i) {
        for (int j = 0; j < 3; ++j)
            X(i, j) = N(rng);
        y(i) = N(rng);
    }
    StepwiseOptions o;
    o.fEnter = 1e9;   // nothing can enter
    const StepwiseResult none = stepwise(X, y, o);
    QVERIFY(none.ok);
    QVERIFY(none.chosen.empty() && none.steps.empty());
    QCOMPARE(int(none.fit.coefficients.size()), 1);
    QVERIFY(std::abs(none.fit.coefficients(0) - y.mean()) < 1e-12);
    o.fEnter = o.fRemove = 0.0;   // everything enters...
    o.maxSteps = 2;   // ...but only two steps are allowed
    const StepwiseResult capped = stepwise(X, y, o);
    QVERIFY(capped.ok);
    QCOMPARE(int(capped.steps.size()), 2);
    QVERIFY(capped.stoppedByGuard);
    o = {};
    o.fRemove = 3.0;   // > fEnter: refused (could cycle)
    QVERIFY(!stepwise(X, y, o).ok);
}

void TestFitting::contiguousFoldsAreBlocks()
{
    QCOMPARE(contiguousFolds(10, 3), (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 2, 2, 2}));
    QCOMPARE(contiguousFolds(4, 4), (std::vector<int>{0, 1, 2, 3}));
    const std::vector<int> f = contiguousFolds(1003, 5);
    for (size_t i = 1; i < f.size(); ++i)
        QVERIFY(f[i] == f[i - 1] || f[i] == f[i - 1] + 1);
    QCOMPARE(f.back(), 4);
}

namespace {

// A mocap-like series: x follows a slow oscillation in time; y a cubic of x plus noise.
void noisyCubic(int n, Eigen::VectorXd* x, Eigen::VectorXd* y)
{
    std::mt19937 rng(11);
    std::normal_distribution<double> N(0.0, 0.3);
    x->resize(n);
    y->resize(n);
    for (int i = 0; i < n; ++i) {
        const double xi = 2.0 * std::sin(i / 25.0) + 0.3 * std::sin(i / 7.0);
        (*x)(i) = xi;
        (*y)(i) = 1.0 + xi - 0.5 * xi * xi + 0.8 * xi * xi * xi + N(rng);
    }
}

} // namespace

void TestFitting::degreeSelectionPicksCubic()
{
    Eigen::VectorXd x, y;
    noisyCubic(600, &x, &y);
    const DegreeSelection s = selectDegree(x, y, {6, 5, true});
    QVERIFY2(s.ok, qPrintable(s.error));
    QCOMPARE(int(s.scores.size()), 6);
    QCOMPARE(s.chosen, 3);
    QVERIFY(s.best >= 3);
    QVERIFY(s.scores[1].cvRmse > 2 * s.scores[2].cvRmse);   // the quadratic misses
    QVERIFY(std::abs(s.scores[2].cvRmse - 0.3) < 0.05);      // the cubic's CV error is the noise
    QVERIFY(s.scores[2].adjR2 > s.scores[1].adjR2);
}

void TestFitting::degreeSelectionIsDeterministic()
{
    Eigen::VectorXd x, y;
    noisyCubic(300, &x, &y);
    const DegreeSelection a = selectDegree(x, y), b = selectDegree(x, y);
    QVERIFY(a.ok && b.ok);
    QCOMPARE(a.chosen, b.chosen);
    for (size_t k = 0; k < a.scores.size(); ++k) {
        QCOMPARE(a.scores[k].cvRmse, b.scores[k].cvRmse);
        QCOMPARE(a.scores[k].cvSe, b.scores[k].cvSe);
    }
}

void TestFitting::diagnosticsSpreadAndDurbinWatson()
{
    // Noise growing with x: |residual| correlates with the prediction.
    std::mt19937 rng(5);
    std::normal_distribution<double> N(0.0, 1.0);
    const int n = 500;
    Eigen::VectorXd x(n), y(n);
    for (int i = 0; i < n; ++i) {
        x(i) = double(i) / n;
        y(i) = 3.0 * x(i) + 0.05 * (0.1 + x(i)) * 4.0 * N(rng);
    }
    const LinearFit f = fitPolynomial(x, y, 1);
    QVERIFY(f.ok);
    const Diagnostics d = diagnose(f);
    QVERIFY(d.spreadCorrelation > 0.3);
    QVERIFY(std::abs(d.durbinWatson - 2.0) < 0.4);   // independent noise
    QCOMPARE(d.residuals.size(), Eigen::Index(n));
    // A smooth misfit: strongly autocorrelated residuals.
    for (int i = 0; i < n; ++i)
        y(i) = std::sin(6.0 * x(i));
    QVERIFY(diagnose(fitPolynomial(x, y, 1)).durbinWatson < 0.1);
}

void TestFitting::errorsOnBadData()
{
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(10, 0, 1), y = x;
    y(4) = std::nan("");
    QVERIFY(!fitPolynomial(x, y, 2).ok);
    QVERIFY(fitPolynomial(x, y, 2).error.contains("NaN"));
    QVERIFY(!fitPolynomial(x.head(3), x.head(3), 3).ok);
    QVERIFY(!selectDegree(x, y).ok);
    QVERIFY(!selectDegree(x.head(6), x.head(6), {5, 5, true}).ok);
    Eigen::MatrixXd X(10, 2);
    X.col(0) = x;
    X.col(1) = y;
    QVERIFY(!stepwise(X, x).ok);
    QVERIFY(!stepwise(X.topRows(2), x.head(2)).ok);
}

void TestFitting::delimitedTableFormats()
{
    NumericColumns c;
    QString why;
    // Semicolons, a quoted header with a separator inside, CR LF, a BOM, NaN rows.
    const QByteArray text = "\xEF\xBB\xBF\"frame\";\"ua; deg\";x\r\n0;1.5;2\r\n1;nan;3\r\n\r\n2;2.5;-4e-1\r\n3;;1\r\n";
    QVERIFY2(parseNumericColumns(text, "t.csv", {"x", "ua; deg"}, &c, &why), qPrintable(why));
    QCOMPARE(c.available, (QStringList{"frame", "ua; deg", "x"}));
    QCOMPARE(c.rowsRead, 4);
    QCOMPARE(c.skippedRows, 2);
    QCOMPARE(c.firstSkippedLine, 3);
    QCOMPARE(c.values.rows(), Eigen::Index(2));
    QCOMPARE(c.values(0, 0), 2.0);
    QCOMPARE(c.values(0, 1), 1.5);
    QCOMPARE(c.values(1, 0), -0.4);
    // Tabs; a probe CSV's plain commas.
    QVERIFY(parseNumericColumns("a\tb\n1\t2\n", "t.tsv", {"b"}, &c, &why));
    QCOMPARE(c.values(0, 0), 2.0);
    QVERIFY(parseNumericColumns("frame,time,osc.value\n0,0,0.5\n1,0.01,0.75\n", "p.csv", {"osc.value", "time"}, &c, &why));
    QCOMPARE(c.values(1, 0), 0.75);
    QCOMPARE(c.values(1, 1), 0.01);
}

void TestFitting::delimitedTableErrors()
{
    NumericColumns c;
    QString why;
    QVERIFY(!parseNumericColumns("a,b,c\n1,2,3\n4, abc,6\n", "d.csv", {"b"}, &c, &why));
    QCOMPARE(why, QStringLiteral("d.csv:3:3: column 'b' (2): 'abc' is not a number"));
    QVERIFY(!parseNumericColumns("a,b\n1,2\n", "d.csv", {"zz"}, &c, &why));
    QCOMPARE(why, QStringLiteral("d.csv:1: no column 'zz'; the columns are: a, b"));
    QVERIFY(!parseNumericColumns("a,b\n1,2,3\n", "d.csv", {"a"}, &c, &why));
    QCOMPARE(why, QStringLiteral("d.csv:2: 3 cells, the header has 2"));
    QVERIFY(!parseNumericColumns("a,b\n\"1,2\n", "d.csv", {"a"}, &c, &why));
    QCOMPARE(why, QStringLiteral("d.csv:2:1: unterminated quote"));
    QVERIFY(!parseNumericColumns("a\ninf\n", "d.csv", {"a"}, &c, &why));
    QVERIFY(why.startsWith("d.csv:2:1: column 'a'"));
    QVERIFY(!parseNumericColumns("\n\n", "d.csv", {"a"}, &c, &why));
    QVERIFY(!readNumericColumns("/nonexistent.csv", {"a"}, &c, &why));
    QVERIFY2(why.startsWith("/nonexistent.csv: cannot open"), qPrintable(why));   // io::readBoundedFile
}

void TestFitting::markdownTable()
{
    MarkdownTable t({"term", "value"}, "lr");
    t.addRow({"a|b", "1.5"});
    t.addRow({"c"});
    QCOMPARE(t.rowCount(), 2);
    QCOMPARE(t.toString(), QStringLiteral("| term | value |\n|---|---:|\n| a\\|b | 1.5 |\n| c |  |\n"));
    QCOMPARE(formatSignificant(std::nan("")), QStringLiteral("-"));
    QCOMPARE(formatSignificant(0.123456, 3), QStringLiteral("0.123"));
    QCOMPARE(formatFixed(2.0, 2), QStringLiteral("2.00"));
}

void TestFitting::svgIsWellFormed()
{
    PlotSpec s;
    s.title = "UA vs waist.ty <R² & more>";
    s.xLabel = "waist.ty (m)";
    s.yLabel = "UA (deg)";
    for (int i = 0; i < 10; ++i) {
        s.px.push_back(i * 0.1);
        s.py.push_back(i * i * 0.5 - 3);
    }
    s.px.push_back(std::nan(""));
    s.py.push_back(1.0);
    for (int i = 0; i <= 50; ++i) {
        s.cx.push_back(i * 0.018);
        s.cy.push_back(std::pow(i * 0.018 * 10, 2) * 0.5 - 3);
    }
    s.zeroLine = true;
    const SvgCounts c = parseSvg(renderSvg(s));
    QVERIFY2(c.wellFormed, qPrintable(c.error));
    QCOMPARE(c.circles, 10);
    QCOMPARE(c.polylines, 1);
    QVERIFY(c.texts >= 6);   // title, labels, ticks
    QVERIFY(c.lines >= 5);   // grid and the zero line
    QVERIFY(renderSvg(s).contains("&lt;R² &amp; more&gt;"));
    s.cx.clear();
    s.cy.clear();
    QCOMPARE(parseSvg(renderSvg(s)).polylines, 0);
    // Degenerate data (one point, constant) still renders.
    PlotSpec one;
    one.px = {1.0};
    one.py = {1.0};
    QVERIFY(parseSvg(renderSvg(one)).wellFormed);
    QCOMPARE(niceTicks(0, 1, 5), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0}));
}

void TestFitting::svgDecimates()
{
    PlotSpec s;
    for (int i = 0; i < 12000; ++i) {
        s.px.push_back(i);
        s.py.push_back(std::sin(i * 0.01));
    }
    const QString text = renderSvg(s);
    const SvgCounts c = parseSvg(text);
    QVERIFY(c.wellFormed);
    QCOMPARE(c.circles, 4000);   // every 3rd point
    QVERIFY(text.size() < 400000);
}

// Ridge: lambda 0 is least squares; otherwise the minimiser of the documented
// objective, checked against the normal equations solved here independently;
// zero-weight rows and constant columns change nothing.
void TestFitting::ridgeMatchesItsDefinition()
{
    std::mt19937 rng(4);
    std::normal_distribution<double> n(0.0, 1.0);
    const int rows = 200;
    Eigen::MatrixXd X(rows, 3);
    Eigen::VectorXd y(rows), w(rows);
    for (int i = 0; i < rows; ++i) {
        X(i, 0) = n(rng);
        X(i, 1) = 10.0 * n(rng) + 5.0;
        X(i, 2) = X(i, 0) + 0.1 * n(rng);   // nearly collinear with column 0
        y[i] = 2.0 + 3.0 * X(i, 0) - 0.2 * X(i, 1) + n(rng);
        w[i] = 0.5 + (i % 3);
    }
    const kg::fitting::RidgeFit ols = kg::fitting::fitRidge(X, y, 0.0);
    const kg::fitting::LinearFit ref = kg::fitting::fitLinear(X, y);
    QVERIFY(ols.ok && ref.ok);
    QVERIFY(std::abs(ols.intercept - ref.coefficients[0]) < 1e-8);
    for (int j = 0; j < 3; ++j)
        QVERIFY(std::abs(ols.slopes[j] - ref.coefficients[j + 1]) < 1e-8);

    const double lambda = 0.3;
    const kg::fitting::RidgeFit r = kg::fitting::fitRidge(X, y, lambda, w);
    QVERIFY2(r.ok, qPrintable(r.error));
    // Normal equations in the standardised space.
    const double sw = w.sum();
    const Eigen::RowVectorXd mean = (w.asDiagonal() * X).colwise().sum() / sw;
    Eigen::MatrixXd Z = X.rowwise() - mean;
    const Eigen::RowVectorXd sd = ((w.asDiagonal() * Z.cwiseAbs2()).colwise().sum() / sw).cwiseSqrt();
    Z = Z.array().rowwise() / sd.array();
    const double ym = w.dot(y) / sw;
    const Eigen::MatrixXd A = Z.transpose() * w.asDiagonal() * Z + lambda * sw * Eigen::MatrixXd::Identity(3, 3);
    const Eigen::VectorXd b = A.ldlt().solve(Z.transpose() * w.asDiagonal() * (y.array() - ym).matrix());
    for (int j = 0; j < 3; ++j)
        QVERIFY2(std::abs(r.slopes[j] - b[j] / sd[j]) < 1e-9, qPrintable(QString::number(j)));
    QVERIFY(std::abs(r.intercept - (ym - mean.dot(r.slopes))) < 1e-9);
    // Shrinkage: a larger lambda gives smaller standardised slopes.
    const kg::fitting::RidgeFit big = kg::fitting::fitRidge(X, y, 10.0, w);
    QVERIFY(big.slopes.cwiseProduct(sd.transpose()).norm() < r.slopes.cwiseProduct(sd.transpose()).norm());

    // Zero-weight rows are left out, whatever they hold.
    Eigen::MatrixXd X2(rows + 1, 3);
    X2 << X, Eigen::RowVector3d(1e6, -1e6, 1e6);
    Eigen::VectorXd y2(rows + 1), w2(rows + 1);
    y2 << y, -1e9;
    w2 << w, 0.0;
    const kg::fitting::RidgeFit r2 = kg::fitting::fitRidge(X2, y2, lambda, w2);
    QVERIFY(r2.ok && (r2.slopes - r.slopes).norm() < 1e-9 && r2.n == rows);
    // A constant column gets slope 0.
    Eigen::MatrixXd X3 = X;
    X3.col(1).setConstant(7.0);
    const kg::fitting::RidgeFit r3 = kg::fitting::fitRidge(X3, y, lambda);
    QVERIFY(r3.ok && r3.slopes[1] == 0.0);
    // Refusals.
    Eigen::VectorXd bad = y;
    bad[3] = std::nan("");
    QVERIFY(!kg::fitting::fitRidge(X, bad, lambda).ok);
    QVERIFY(kg::fitting::fitRidge(X, bad, lambda).error.contains("row 3"));
    QVERIFY(!kg::fitting::fitRidge(X, y, -1.0).ok);
    QVERIFY(!kg::fitting::fitRidge(X, y, 1.0, Eigen::VectorXd::Zero(rows)).ok);

    // From moments: the same fit as from the rows, summed in two parts (as the
    // swivel fit sums takes), for several lambdas and with the constant column.
    auto moments = [&](const Eigen::MatrixXd& Xm, const Eigen::VectorXd& ym_, const Eigen::VectorXd& wm, int from, int to) {
        Eigen::MatrixXd M = Eigen::MatrixXd::Zero(Xm.cols() + 2, Xm.cols() + 2);
        for (int i = from; i < to; ++i) {
            Eigen::VectorXd v(Xm.cols() + 2);
            v << 1.0, Xm.row(i).transpose(), ym_[i];
            M += wm[i] * v * v.transpose();
        }
        return M;
    };
    for (double l : {1e-4, 0.001, 0.3, 1.0}) {
        const kg::fitting::RidgeFit q = kg::fitting::fitRidge(X, y, l, w);
        const kg::fitting::RidgeFit m = kg::fitting::fitRidgeMoments(moments(X, y, w, 0, 80) + moments(X, y, w, 80, rows), l);
        QVERIFY2(m.ok, qPrintable(m.error));
        QVERIFY2((m.slopes - q.slopes).norm() < 1e-8 * (1.0 + q.slopes.norm()), qPrintable(QString::number(l)));
        QVERIFY(std::abs(m.intercept - q.intercept) < 1e-8 * (1.0 + std::abs(q.intercept)));
    }
    const kg::fitting::RidgeFit m3 = kg::fitting::fitRidgeMoments(moments(X3, y, Eigen::VectorXd::Ones(rows), 0, rows), lambda);
    QVERIFY(m3.ok && m3.slopes[1] == 0.0 && (m3.slopes - r3.slopes).norm() < 1e-8);
    QVERIFY(!kg::fitting::fitRidgeMoments(Eigen::MatrixXd::Zero(5, 5), lambda).ok);   // no rows
    QVERIFY(!kg::fitting::fitRidgeMoments(Eigen::MatrixXd::Zero(5, 4), lambda).ok);
    QVERIFY(!kg::fitting::fitRidgeMoments(moments(X, y, w, 0, rows), -1.0).ok);
}

QTEST_GUILESS_MAIN(TestFitting)
#include "tst_fitting.moc"
