// kinegraph-cli fit, run as a separate process: the --csv mode on NIST StRD data
// written out as CSV (JSON against the certified values), its one-line errors (a
// bad cell, a missing column), skipped NaN rows, and the sport mode's --report on a
// shared CMU take (skipped when the mocap files are absent).
#include "body/regression.h"
#include "fitting/strd_file.h"
#include "support/cli_process.h"
#include "support/mocap_data.h"
#include "support/nist_data.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <cmath>

namespace {

struct Run {
    int code = -1;
    QString out, err;
};

Run cli(const QStringList& args, int timeoutMs = 120000)
{
    const kg::test::CliProcessResult r = kg::test::runCliProcess(QStringList{"fit"} + args, timeoutMs);
    return {r.exitCode, QString::fromUtf8(r.out), QString::fromUtf8(r.err)};
}

bool writeFile(const QString& path, const QByteArray& text)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

QJsonObject readJson(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
}

// A StRD dataset as CSV with `sep` and a quoted header.
QByteArray strdCsv(const kg::fitting::StrdDataset& d, char sep)
{
    QByteArray text;
    for (int j = 0; j < d.columns.size(); ++j)
        text += (j ? QByteArray(1, sep) : QByteArray()) + '"' + d.columns[j].toUtf8() + '"';
    text += '\n';
    for (Eigen::Index i = 0; i < d.y.size(); ++i) {
        text += QByteArray::number(d.y(i), 'g', 17);
        for (Eigen::Index j = 0; j < d.x.cols(); ++j)
            text += sep + QByteArray::number(d.x(i, j), 'g', 17);
        text += '\n';
    }
    return text;
}

bool close(double got, double certified, double digits)
{
    return std::abs(got - certified) <= std::pow(10.0, -digits) * std::abs(certified);
}

} // namespace

class TestCliFit : public QObject {
    Q_OBJECT
private slots:
    void csvMatchesCertified_data();
    void csvMatchesCertified();
    void csvErrors();
    void sportReportOnMocap();
    void groupsFromDifferentSessions();
    void whereSelectsRows();
    void trainingGraphProbesReproduceTheSportFit();
};

void TestCliFit::csvMatchesCertified_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<char>("sep");
    QTest::addColumn<QString>("model");
    QTest::newRow("Norris linear") << "Norris" << ',' << "--linear";
    QTest::newRow("Norris poly 1") << "Norris" << '\t' << "--poly=1";
    QTest::newRow("Longley linear") << "Longley" << ';' << "--linear";
}

void TestCliFit::csvMatchesCertified()
{
    REQUIRE_NIST_DATA();
    QFETCH(QString, name);
    QFETCH(char, sep);
    QFETCH(QString, model);
    kg::fitting::StrdDataset d;
    QString why;
    QVERIFY2(kg::fitting::readStrdFile(QStringLiteral(KG_NIST_DIR "/%1.dat").arg(name), &d, &why),
             qPrintable(why));
    QTemporaryDir tmp;
    const QString csv = tmp.filePath(name + ".csv"), json = tmp.filePath("fit.json");
    QVERIFY(writeFile(csv, strdCsv(d, sep)));
    const Run r = cli({"--csv", csv, "--y", "y", "--x", d.columns.mid(1).join(','), model, "--json", json});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains("residual SD"));
    const QJsonObject o = readJson(json);
    const QJsonArray b = o["coefficients"].toArray(), se = o["std_errors"].toArray();
    QCOMPARE(int(b.size()), int(d.estimates.size()));
    QCOMPARE(int(se.size()), int(d.estimates.size()));
    QCOMPARE(o["n"].toInt(), d.observations);
    QCOMPARE(o["terms"].toArray().first().toString(), QStringLiteral("intercept"));
    for (int k = 0; k < b.size(); ++k) {
        QVERIFY2(close(b[k].toDouble(), d.estimates[size_t(k)], 9), qPrintable(QStringLiteral("B%1").arg(k)));
        QVERIFY2(close(se[k].toDouble(), d.standardDeviations[size_t(k)], 9), qPrintable(QStringLiteral("sd B%1").arg(k)));
    }
    QVERIFY(close(o["residual_sd"].toDouble(), d.residualSd, 9));
    QVERIFY(close(o["r2"].toDouble(), d.r2, 9));
    QVERIFY(o["adj_r2"].toDouble() < o["r2"].toDouble());
}

void TestCliFit::csvErrors()
{
    QTemporaryDir tmp;
    const QString bad = tmp.filePath("bad.csv");
    QVERIFY(writeFile(bad, "y,x\n1,2\n2,abc\n3,4\n"));
    Run r = cli({"--csv", bad, "--y", "y", "--x", "x", "--linear"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(bad + ":3:3: column 'x' (2): 'abc' is not a number"), qPrintable(r.err));
    QCOMPARE(r.err.count('\n'), 1);

    r = cli({"--csv", bad, "--y", "y", "--x", "speed", "--linear"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(bad + ":1: no column 'speed'; the columns are: y, x"), qPrintable(r.err));

    const QString gaps = tmp.filePath("gaps.csv");
    QVERIFY(writeFile(gaps, "y,x\n1,1\nnan,2\n3.1,3\n,4\n5,5\n6.2,6\n"));
    r = cli({"--csv", gaps, "--y", "y", "--x", "x", "--poly", "1"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("skipped 2 of 6 rows") && r.out.contains(gaps + ":3"), qPrintable(r.out));

    r = cli({"--csv", gaps, "--y", "y", "--x", "x"});
    QCOMPARE(r.code, 2);
    QVERIFY(r.err.contains("exactly one of"));
    r = cli({"--csv", gaps, "--y", "y", "--x", "x,y", "--poly", "2"});
    QCOMPARE(r.code, 2);

    // Issue 24: inputs that parse but cannot mean anything are refused in one line.
    // y among its own predictors (R^2 = 1 before: a fit of y on itself).
    r = cli({"--csv", gaps, "--y", "y", "--x", "x,y", "--linear"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--x names the response column 'y' too") && r.err.count('\n') == 1, qPrintable(r.err));
    r = cli({"--csv", gaps, "--y", "y", "--x", "x,x", "--linear"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("names the column 'x' twice"), qPrintable(r.err));
    // F thresholds are not negative; a correlation is at most 1.
    r = cli({"--csv", gaps, "--y", "y", "--x", "x", "--stepwise", "--f-enter", "-1", "--f-remove", "-2"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--f-enter -1 is outside 0 to"), qPrintable(r.err));
    r = cli({"--csv", gaps, "--y", "y", "--x", "x", "--stepwise", "--collinear", "1.5"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--collinear 1.5 is outside 0.5 to 1"), qPrintable(r.err));
    // More folds than rows: a fold with no row.
    r = cli({"--csv", gaps, "--y", "y", "--x", "x", "--poly", "auto", "--folds", "10"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--folds 10 is more than the 4 rows fitted"), qPrintable(r.err));
    // The legitimate neighbours still fit.
    r = cli({"--csv", gaps, "--y", "y", "--x", "x", "--stepwise", "--f-enter", "0", "--f-remove", "0"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    r = cli({"--csv", gaps, "--y", "y", "--x", "x", "--poly", "auto", "--folds", "4", "--max-degree", "1"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
}

void TestCliFit::sportReportOnMocap()
{
    REQUIRE_MOCAP_DATA(dir);
    QTemporaryDir tmp;
    const QString out = tmp.filePath("sword.json"), report = tmp.filePath("report");
    const Run r = cli({"--mocap", QDir(dir).filePath("02_07_iclone.bvh"), "--sport", "sword", "--out", out, "--report", report});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.err.isEmpty());   // no progress indicator: stderr is not a terminal

    kg::body::RegressionSet set;
    QString why;
    QVERIFY2(kg::body::RegressionSet::load(out, &set, &why), qPrintable(why));
    QVERIFY(!set.cases.empty());

    QFile md(QDir(report).filePath("report.md"));
    QVERIFY(md.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(md.readAll());
    for (const char* needle : {"## Summary", "| case | limb | n | x | degree |", "## Case 1:", "| tracker | Tx | Ty | Tz | Rx | Ry | Rz |",
                               "Stepwise regression (F-in 2.0, F-out 2.0)", "adjusted R²", "case's degree (in the set)",
                               "CV-selected degree", "residual SD (deg)", "_fit.svg", "_residuals.svg"})
        QVERIFY2(text.contains(QString::fromUtf8(needle)), needle);

    const QStringList svgs = QDir(report).entryList({"*.svg"}, QDir::Files);
    int formulas = 0;
    for (const kg::body::RegressionCase& c : set.cases)
        formulas += int(bool(c.limb[0])) + int(bool(c.limb[1]));
    QCOMPARE(int(svgs.size()), 2 * formulas);
    for (const QString& name : svgs) {
        QFile f(QDir(report).filePath(name));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QXmlStreamReader x(&f);
        int circles = 0, polylines = 0;
        while (!x.atEnd())
            if (x.readNext() == QXmlStreamReader::StartElement) {
                circles += x.name() == QLatin1String("circle") ? 1 : 0;
                polylines += x.name() == QLatin1String("polyline") ? 1 : 0;
            }
        QVERIFY2(!x.hasError(), qPrintable(name + ": " + x.errorString()));
        QVERIFY2(circles > 0, qPrintable(name));
        QCOMPARE(polylines, name.endsWith("_fit.svg") ? 1 : 0);
        QVERIFY2(text.contains(name), qPrintable(name));
    }
}

// The legs from one session, the arms from another: --group lower, then --group
// upper --base: the lower cases of the result are the first set's, unchanged.
void TestCliFit::groupsFromDifferentSessions()
{
    REQUIRE_MOCAP_DATA(dir);
    QTemporaryDir tmp;
    const QString lower = tmp.filePath("lower.json"), both = tmp.filePath("both.json");
    Run r = cli({"--mocap", QDir(dir).filePath("02_06_iclone.bvh"), "--frames", "all", "--frames-to", "400", "--sport",
                 "sword", "--group", "lower", "--out", lower});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    kg::body::RegressionSet legs, set;
    QString why;
    QVERIFY2(kg::body::RegressionSet::load(lower, &legs, &why), qPrintable(why));
    QVERIFY(!legs.cases.empty());
    for (const kg::body::RegressionCase& c : legs.cases)
        QCOMPARE(int(c.group), int(kg::body::Group::Lower));
    r = cli({"--mocap", QDir(dir).filePath("02_07_iclone.bvh"), "--frames-to", "400", "--sport", "sword", "--group",
             "upper", "--base", lower, "--out", both});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(kg::body::RegressionSet::load(both, &set, &why), qPrintable(why));
    int upper = 0;
    for (const kg::body::RegressionCase& c : set.cases)
        upper += c.group == kg::body::Group::Upper ? 1 : 0;
    QVERIFY(upper > 0);
    QCOMPARE(int(set.cases.size()) - upper, int(legs.cases.size()));
    const QJsonArray a = set.toJson().value("cases").toArray(), b = legs.toJson().value("cases").toArray();
    for (int i = 0; i < b.size(); ++i)
        QCOMPARE(a[upper + i].toObject(), b[i].toObject());
    QVERIFY(set.note.contains("lower.json"));
    // Misuse: --base without --group, a bad group.
    r = cli({"--mocap", QDir(dir).filePath("02_07_iclone.bvh"), "--sport", "sword", "--base", lower, "--out", both});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--base needs --group"), qPrintable(r.err));
    r = cli({"--mocap", QDir(dir).filePath("02_07_iclone.bvh"), "--sport", "sword", "--group", "arms", "--out", both});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--group 'arms'"), qPrintable(r.err));
}

// --where keeps the rows whose columns hold the values: two exact lines in one
// table, told apart by a state column.
void TestCliFit::whereSelectsRows()
{
    QTemporaryDir tmp;
    const QString csv = tmp.filePath("two.csv"), json = tmp.filePath("w.json");
    QByteArray text = "state,x,y\n";
    for (int i = 0; i < 20; ++i) {
        const double x = i * 0.1;
        text += QByteArray("0,") + QByteArray::number(x) + ',' + QByteArray::number(1.0 + 2.0 * x) + '\n';
        text += QByteArray("2,") + QByteArray::number(x) + ',' + QByteArray::number(-3.0 + 0.5 * x) + '\n';
    }
    QVERIFY(writeFile(csv, text));
    Run r = cli({"--csv", csv, "--y", "y", "--x", "x", "--linear", "--where", "state=2", "--json", json});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("where state=2: 20 of 40 rows"), qPrintable(r.out));
    const QJsonObject o = readJson(json);
    QCOMPARE(o.value("n").toInt(), 20);
    QVERIFY(std::abs(o.value("coefficients").toArray()[0].toDouble() + 3.0) < 1e-12);
    QVERIFY(std::abs(o.value("coefficients").toArray()[1].toDouble() - 0.5) < 1e-12);
    QCOMPARE(o.value("where").toArray()[0].toString(), QStringLiteral("state=2"));
    r = cli({"--csv", csv, "--y", "y", "--x", "x", "--linear", "--where", "state"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--where 'state': expected COLUMN=NUMBER"), qPrintable(r.err));
    r = cli({"--csv", csv, "--y", "y", "--x", "x", "--linear", "--where", "phase=1"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("no column 'phase'"), qPrintable(r.err));
}

// The training graph's saved probes, fitted with the general mode on the front
// state's rows, give the shipped sword set's front formula for the left arm (same
// variable, degree and frames; the set was fitted from the same mocap).
void TestCliFit::trainingGraphProbesReproduceTheSportFit()
{
    QTemporaryDir tmp;
    const QString csv = tmp.filePath("probes.csv"), json = tmp.filePath("front.json");
    const kg::test::CliProcessResult run = kg::test::runCliProcess(
        {"run", KG_SOURCE_DIR "/examples/graphs/fit-sword.kgraph", "--frames", "1126", "--quiet", "--probe-out", csv}, 120000);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const Run r = cli({"--csv", csv, "--y", "target_left_arm.ua", "--x", "inputs.tool_ty", "--poly", "3", "--where",
                       "upper_state.state=0", "--json", json});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    kg::body::RegressionSet set;
    QString why;
    QVERIFY2(kg::body::RegressionSet::load(KG_SOURCE_DIR "/examples/regressions/sword.json", &set, &why), qPrintable(why));
    const kg::body::Formula* front = nullptr;
    for (const kg::body::RegressionCase& c : set.cases)
        if (c.group == kg::body::Group::Upper && c.state == QLatin1String("front") && c.limb[0])
            front = &*c.limb[0];
    QVERIFY(front);
    const QJsonObject o = readJson(json);
    QVERIFY2(std::abs(o.value("r2").toDouble() - front->r2) < 0.01,
             qPrintable(QStringLiteral("probe fit R2 %1, set %2").arg(o.value("r2").toDouble()).arg(front->r2)));
    const QJsonArray c = o.value("coefficients").toArray();
    QCOMPARE(c.size(), qsizetype(front->coefficients.size()));
    for (qsizetype i = 0; i < c.size(); ++i)
        QVERIFY2(std::abs(c[i].toDouble() - front->coefficients[size_t(i)]) <= 0.02 * std::abs(front->coefficients[size_t(i)]) + 0.5,
                 qPrintable(QStringLiteral("coefficient %1: %2 vs %3").arg(i).arg(c[i].toDouble()).arg(front->coefficients[size_t(i)])));
}

QTEST_GUILESS_MAIN(TestCliFit)
#include "tst_cli_fit.moc"
