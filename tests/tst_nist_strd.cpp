// fitting/least_squares and fitting/strd_file on every NIST StRD linear-regression
// dataset (../shared/data/nist-strd/): the project's fit against the certified
// estimates, their standard deviations, the residual SD and R-squared. The data
// are required: a missing file fails the test.
//
// Digits: -log10(|got - certified| / |certified|), capped at 15. Where the certified
// value is 0 (Wampler1/2 standard deviations and residual SD) the error is taken
// relative to a scale instead: the estimate's magnitude for a standard deviation,
// the RMS of y for the residual SD.
#include "support/nist_data.h"
#include "fitting/least_squares.h"
#include "fitting/strd_file.h"

#include <QTemporaryFile>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace kg::fitting;

namespace {

QString strdPath(const QString& name)
{
    return QStringLiteral(KG_NIST_DIR "/%1.dat").arg(name);
}

double digits(double got, double certified, double scale)
{
    const double ref = certified != 0.0 ? std::abs(certified) : scale;
    const double err = std::abs(got - certified) / ref;
    return err > 0 ? std::min(15.0, -std::log10(err)) : 15.0;
}

} // namespace

class TestNistStrd : public QObject {
    Q_OBJECT
private slots:
    void readerErrors();
    void certified_data();
    void certified();
};

void TestNistStrd::readerErrors()
{
    StrdDataset d;
    QString why;
    QVERIFY(!readStrdFile(QStringLiteral("/nonexistent/x.dat"), &d, &why));
    QVERIFY2(why.startsWith("/nonexistent/x.dat: cannot open"), qPrintable(why));   // io::readBoundedFile

    // A bad data cell is named by file and line.
    REQUIRE_NIST_DATA();
    QFile src(strdPath("Norris"));
    QVERIFY2(src.open(QIODevice::ReadOnly), qPrintable(strdPath("Norris") + " is required"));
    QList<QByteArray> lines = src.readAll().split('\n');
    lines[64] = "  1.2  abc";   // line 65
    QTemporaryFile tmp;
    QVERIFY(tmp.open());
    tmp.write(lines.join('\n'));
    tmp.flush();
    QVERIFY(!readStrdFile(tmp.fileName(), &d, &why));
    QVERIFY2(why.startsWith(tmp.fileName() + ":65: value 2 'abc' is not a number"), qPrintable(why));
}

void TestNistStrd::certified_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("required");   // significant digits
    for (const char* n : {"Norris", "Pontius", "NoInt1", "NoInt2", "Longley", "Wampler1", "Wampler2", "Wampler3"})
        QTest::newRow(n) << QString::fromLatin1(n) << 9.0;
    QTest::newRow("Filip") << QStringLiteral("Filip") << 7.0;
    QTest::newRow("Wampler4") << QStringLiteral("Wampler4") << 7.0;
    QTest::newRow("Wampler5") << QStringLiteral("Wampler5") << 6.0;
}

void TestNistStrd::certified()
{
    REQUIRE_NIST_DATA();
    QFETCH(QString, name);
    QFETCH(double, required);
    StrdDataset d;
    QString why;
    QVERIFY2(readStrdFile(strdPath(name), &d, &why), qPrintable(why));
    QCOMPARE(d.observations, int(d.y.size()));

    const int degree = d.polynomialDegree();
    const LinearFit fit = degree > 0 ? fitPolynomial(d.x.col(0), d.y, degree, d.intercept)
                                     : fitLinear(d.x, d.y, d.intercept);
    QVERIFY2(fit.ok, qPrintable(fit.error));
    QCOMPARE(int(fit.coefficients.size()), int(d.estimates.size()));

    const double yRms = d.y.norm() / std::sqrt(double(d.y.size()));
    double worst = 15.0;
    QString worstWhat;
    auto check = [&](const QString& what, double got, double certified, double scale) {
        const double dg = digits(got, certified, scale);
        if (dg < worst) {
            worst = dg;
            worstWhat = what;
        }
        if (dg < required)
            QFAIL(qPrintable(QStringLiteral("%1 %2: %3 vs certified %4: %5 digits, need %6")
                                 .arg(name, what).arg(got, 0, 'g', 17).arg(certified, 0, 'g', 15)
                                 .arg(dg, 0, 'f', 2).arg(required)));
    };
    for (size_t k = 0; k < d.estimates.size(); ++k) {
        const QString b = QStringLiteral("B%1").arg(d.parameterIndex[k]);
        check(b, fit.coefficients(Eigen::Index(k)), d.estimates[k], 1.0);
        check(b + " sd", fit.stdErrors(Eigen::Index(k)), d.standardDeviations[k], std::max(1.0, std::abs(d.estimates[k])));
    }
    check(QStringLiteral("residual SD"), fit.residualSd, d.residualSd, yRms);
    check(QStringLiteral("R2"), fit.r2, d.r2, 1.0);
    qDebug("%s: worst %.2f digits (%s), required %.0f", qPrintable(name), worst, qPrintable(worstWhat), required);
}

QTEST_GUILESS_MAIN(TestNistStrd)
#include "tst_nist_strd.moc"
