// body/regression and fitting/least_squares: the paper's Table 3 preset evaluated at
// sample points, regression-set files, mirrored lookup, and polynomial fitting.
#include "body/euler.h"
#include "fitting/least_squares.h"
#include "body/fit_set.h"
#include "body/regression.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace kg;
using namespace kg::body;
using namespace kg::fitting;

namespace {
ChannelValues withValue(Tracker t, Channel c, double x)
{
    ChannelValues v;
    v.v[size_t(t)][size_t(c)] = x;
    return v;
}
} // namespace

class TestRegression : public QObject {
    Q_OBJECT

private slots:
    void paperFormulasAtSamplePoints_data()
    {
        QTest::addColumn<int>("limb");
        QTest::addColumn<QString>("state");
        QTest::addColumn<int>("travel");
        QTest::addColumn<int>("tracker");
        QTest::addColumn<int>("channel");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("expected");
        auto row = [](const char* name, Limb l, const char* st, Travel tr, Tracker t, Channel c, double x, double y) {
            QTest::newRow(name) << int(l) << QString(st) << int(tr) << int(t) << int(c) << x << y;
        };
        // Values computed by hand from METHOD.md's Table 3.
        row("squat", Limb::LeftLeg, "front", Travel::Any, Tracker::Waist, Channel::Ty, -0.2,
            -10.412 * 0.04 - 65.179 * -0.2 - 54.439);
        row("waist left turn", Limb::LeftLeg, "left", Travel::Any, Tracker::Waist, Channel::Ry, 45.0,
            -0.7684 * 45 - 63.658);
        row("waist right turn", Limb::LeftLeg, "right", Travel::Any, Tracker::Waist, Channel::Ry, -40.0,
            -0.0047 * 1600 + 0.5727 * -40 - 95.569);
        row("chudan-jodan", Limb::LeftArm, "front", Travel::Any, Tracker::Tool, Channel::Ty, 0.3,
            -4.1574 * 0.027 - 35.239 * 0.09 - 65.317 * 0.3 + 49.134);
        row("waki right front->side", Limb::LeftArm, "right", Travel::TowardSide, Tracker::Shoulder, Channel::Ry, -50.0,
            -0.0235 * 2500 + 3.346 * -50 - 2.8933);
        row("waki left side->front", Limb::LeftArm, "left", Travel::TowardFront, Tracker::Shoulder, Channel::Ry, 40.0,
            0.0316 * 1600 + 1.6472 * 40 + 26.664);
        row("waki left front->side", Limb::LeftArm, "left", Travel::TowardSide, Tracker::Shoulder, Channel::Ry, 40.0,
            -0.0233 * 1600 - 2.9061 * 40 + 34.779);
        row("waki right side->front", Limb::LeftArm, "right", Travel::TowardFront, Tracker::Shoulder, Channel::Ry, -35.0,
            0.0192 * 1225 + 0.1673 * -35 + 13.929);
        // Right limbs mirror: the right arm turning right is the left arm turning left, Ry negated.
        row("mirrored right arm", Limb::RightArm, "right", Travel::TowardSide, Tracker::Shoulder, Channel::Ry, -40.0,
            -0.0233 * 1600 - 2.9061 * 40 + 34.779);
        row("mirrored right leg front", Limb::RightLeg, "front", Travel::Any, Tracker::Waist, Channel::Ty, -0.2,
            -10.412 * 0.04 - 65.179 * -0.2 - 54.439);
    }

    void paperFormulasAtSamplePoints()
    {
        QFETCH(int, limb);
        QFETCH(QString, state);
        QFETCH(int, travel);
        QFETCH(int, tracker);
        QFETCH(int, channel);
        QFETCH(double, x);
        QFETCH(double, expected);
        const RegressionSet set = paperTable3();
        bool mirrored = false;
        const Formula* f = set.find(Limb(limb), state, Travel(travel), &mirrored);
        QVERIFY(f);
        QCOMPARE(mirrored, Limb(limb) == Limb::RightArm || Limb(limb) == Limb::RightLeg);
        ChannelValues v = withValue(Tracker(tracker), Channel(channel), x);
        if (mirrored)
            v = v.mirrored();
        QVERIFY2(std::abs(f->evaluate(v) - expected) < 1e-9, qPrintable(QString::number(f->evaluate(v))));
    }

    void fileRoundTripAndErrors()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("paper.json");
        QString why;
        QVERIFY(paperTable3().save(path, &why));
        RegressionSet back;
        QVERIFY2(RegressionSet::load(path, &back, &why), qPrintable(why));
        QCOMPARE(back.cases.size(), paperTable3().cases.size());
        QCOMPARE(back.toJson(), paperTable3().toJson());

        QJsonObject o = paperTable3().toJson();
        QJsonArray cases = o["cases"].toArray();
        QJsonObject c = cases[3].toObject();
        QJsonObject left = c["left"].toObject();
        left["coefficients"] = QJsonArray{1.0, "two"};
        c["left"] = left;
        cases[3] = c;
        o["cases"] = cases;
        QVERIFY(!RegressionSet::fromJson(o, &back, &why));
        QVERIFY2(why.startsWith("$.cases[3].left.coefficients[1]"), qPrintable(why));
        left["coefficients"] = QJsonArray{1.0};
        left["x"] = "elbow.ty";
        c["left"] = left;
        cases[3] = c;
        o["cases"] = cases;
        QVERIFY(!RegressionSet::fromJson(o, &back, &why));
        QVERIFY2(why.contains("$.cases[3].left.x") && why.contains("elbow.ty"), qPrintable(why));
        QVERIFY(!RegressionSet::load(dir.filePath("missing.json"), &back, &why));
        QVERIFY(why.contains("missing.json"));
    }

    void channelsAreRelativeToCalibration()
    {
        constexpr double d = M_PI / 180.0;
        std::array<Transform, 3> cal{}, now{};
        cal[1] = Transform{Vec3(0, 1.0, 0), quatFromEulerYXZ({0, 170 * d, 0})};
        now = cal;
        now[1].position.y() = 0.8;
        now[1].rotation = quatFromEulerYXZ({0, -160 * d, 0});   // turned 30 deg further left, across +-180
        const ChannelValues rel = channelsOf(now, &cal);
        QVERIFY(std::abs(rel.get({Tracker::Waist, Channel::Ty}) + 0.2) < 1e-12);
        QVERIFY(std::abs(rel.get({Tracker::Waist, Channel::Ry}) - 30.0) < 1e-9);
        const ChannelValues viaAbsolute = relativeChannels(channelsOf(now, nullptr), channelsOf(cal, nullptr));
        for (int t = 0; t < 3; ++t)
            for (int c = 0; c < 6; ++c)
                QVERIFY(std::abs(viaAbsolute.v[size_t(t)][size_t(c)] - rel.v[size_t(t)][size_t(c)]) < 1e-9);
        const ChannelValues abs = channelsOf(now, nullptr);
        QVERIFY(std::abs(abs.get({Tracker::Waist, Channel::Ry}) + 160.0) < 1e-9);
    }

    void polynomialFitRecoversCoefficients()
    {
        std::mt19937 rng(1);
        std::normal_distribution<double> noise(0.0, 0.01);
        Eigen::VectorXd x(200), y(200);
        for (int i = 0; i < 200; ++i) {
            x(i) = -1.0 + 2.0 * i / 199.0;
            y(i) = 49.134 - 65.317 * x(i) - 35.239 * x(i) * x(i) - 4.1574 * x(i) * x(i) * x(i) + noise(rng);
        }
        const LinearFit f = fitPolynomial(x, y, 3);
        QVERIFY2(f.ok, qPrintable(f.error));
        QCOMPARE(f.coefficients.size(), 4);
        QVERIFY(std::abs(f.coefficients(0) - 49.134) < 0.01);
        QVERIFY(std::abs(f.coefficients(3) + 4.1574) < 0.05);
        QVERIFY(f.r2 > 0.9999);
        QVERIFY(std::abs(f.residualSd - 0.01) < 0.003);
        QVERIFY((f.stdErrors.array() > 0).all());
        // Exact data: residual ~0; collinear predictors are refused.
        Eigen::MatrixXd X(5, 2);
        X << 1, 2, 2, 4, 3, 6, 4, 8, 5, 10;
        const LinearFit bad = fitLinear(X, Eigen::VectorXd::LinSpaced(5, 0, 1));
        QVERIFY(!bad.ok);
        QVERIFY(bad.error.contains("collinear"));
        const LinearFit few = fitPolynomial(x.head(3), y.head(3), 3);
        QVERIFY(!few.ok);
    }

    // fitRegressionSet: a case with enough frames gets its polynomial; a sparse or
    // empty one a constant (mean UA / 0) that the case's motion text admits to.
    void fitSetFallsBackToAConstantForSparseCases()
    {
        std::vector<body::FitFrame> frames;
        for (int i = 0; i < 100; ++i) {
            body::FitFrame f;
            f.state = {"front", "front"};
            f.x.v[size_t(body::Tracker::Tool)][size_t(body::Channel::Ty)] = -0.5 + i / 99.0;
            f.ua = {10.0 + 20.0 * (-0.5 + i / 99.0), std::nan(""), 0.0, 0.0};   // right arm: no measurement
            frames.push_back(f);
        }
        for (int i = 0; i < 5; ++i) {
            body::FitFrame f;
            f.state = {"left", "front"};
            f.travel = {body::Travel::TowardSide, body::Travel::Any};
            f.ua = {7.0 + (i - 2), 3.0, 0.0, 0.0};
            frames.push_back(f);
        }
        const body::Variable toolTy{body::Tracker::Tool, body::Channel::Ty};
        const std::vector<body::CaseSpec> cases{{body::Group::Upper, "front", body::Travel::Any, toolTy, 1, "raise"},
                                                {body::Group::Upper, "left", body::Travel::TowardSide, toolTy, 2, "turn"}};
        std::vector<body::FitCaseResult> results;
        const body::RegressionSet set = body::fitRegressionSet(frames, cases, "sword", "calibration", &results, 20);
        QCOMPARE(int(set.cases.size()), 2);
        QVERIFY(set.cases[0].limb[0]);
        QCOMPARE(int(set.cases[0].limb[0]->coefficients.size()), 2);
        QVERIFY(std::abs(set.cases[0].limb[0]->coefficients[0] - 10.0) < 1e-9);
        QVERIFY(std::abs(set.cases[0].limb[0]->coefficients[1] - 20.0) < 1e-9);
        QVERIFY(set.cases[0].limb[1]);                                      // right arm: no frames at all
        QCOMPARE(set.cases[0].limb[1]->coefficients, std::vector<double>{0.0});
        QCOMPARE(set.cases[1].limb[0]->coefficients, std::vector<double>{7.0});   // the mean of its 5 frames
        QCOMPARE(set.cases[1].limb[1]->coefficients, std::vector<double>{3.0});
        QVERIFY2(set.cases[1].motion.contains("left: 5 training frames, held at their mean UA"),
                 qPrintable(set.cases[1].motion));
        QVERIFY(set.cases[0].motion.contains("right: 0 training frames"));
        QCOMPARE(results[1].frames[0], 5);
        QVERIFY2(results[1].error[0].contains("5 usable frames (need 20 (--min-frames)): constant 7"), qPrintable(results[1].error[0]));
        // The default rule: 10 frames per coefficient, said with its reason.
        QCOMPARE(body::minimumFitFrames(1, 0), 20);
        QCOMPARE(body::minimumFitFrames(3, 0), 40);
        QCOMPARE(body::minimumFitFrames(3, 5), 5);
        QCOMPARE(body::minimumFitFrames(3, 2), 5);   // never fewer than degree + 2
        QCOMPARE(body::minimumFitFramesText(2, 0), QStringLiteral("30 = 10 x 3 coefficients"));
        std::vector<body::FitCaseResult> byRule;
        body::fitRegressionSet(frames, cases, "sword", "calibration", &byRule);
        QVERIFY2(byRule[1].error[0].contains("5 usable frames (need 30 = 10 x 3 coefficients)"), qPrintable(byRule[1].error[0]));
        QVERIFY(results[0].error[0].isEmpty());
        // The constant evaluates as such for any input.
        body::ChannelValues x;
        x.v[size_t(body::Tracker::Tool)][size_t(body::Channel::Ty)] = 0.3;
        QCOMPARE(set.cases[1].limb[0]->evaluate(x), 7.0);
    }

    // NIST StRD Norris, read from ../shared/data (certified values from its header).
    // The full NIST verification belongs to the fitting suite; this pins the shared code.
    void norrisMatchesCertifiedValues()
    {
        QFile file(KG_SOURCE_DIR "/../shared/data/nist-strd/Norris.dat");
        if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
            QSKIP("../shared/data/nist-strd/Norris.dat is not available");
        const QStringList lines = QString::fromLatin1(file.readAll()).split('\n');
        std::vector<double> xs, ys;
        for (int i = 60; i < lines.size(); ++i) {   // data: lines 61..96, "y x"
            const QStringList f = lines[i].split(' ', Qt::SkipEmptyParts);
            if (f.size() == 2) {
                ys.push_back(f[0].toDouble());
                xs.push_back(f[1].toDouble());
            }
        }
        QCOMPARE(xs.size(), 36u);
        const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(xs.data(), Eigen::Index(xs.size()));
        const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(ys.data(), Eigen::Index(ys.size()));
        const LinearFit f = fitPolynomial(x, y, 1);
        QVERIFY(f.ok);
        auto digits = [](double got, double want) { return -std::log10(std::abs(got - want) / std::abs(want)); };
        QVERIFY(digits(f.coefficients(0), -0.262323073774029) > 9);
        QVERIFY(digits(f.coefficients(1), 1.00211681802045) > 9);
        QVERIFY(digits(f.stdErrors(0), 0.232818234301152) > 9);
        QVERIFY(digits(f.stdErrors(1), 0.429796848199937E-03) > 9);
        QVERIFY(digits(f.residualSd, 0.884796396144373) > 9);
        QVERIFY(digits(f.r2, 0.999993745883712) > 9);
    }
};

QTEST_GUILESS_MAIN(TestRegression)
#include "tst_regression.moc"
