// The learned swivel estimator's parts: the body-relative features
// (body/swivel_features.h), the model file (body/swivel_model.h), the
// leave-one-take-out fit (body/swivel_model_fit.h), the One-Euro filter and the
// node body.learned_swivel.
#include "graph/one_euro.h"
#include "body/swivel.h"
#include "body/swivel_model_fit.h"
#include "graph/node_registry.h"
#include "support/node_harness.h"
#include "support/test_nodes.h"

#include <algorithm>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace kg;
using namespace kg::body;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A standing body: segments at the default offsets, hands in front, ankles below.
SwivelInputs standing(const BodyDimensions& b, double turnDeg = 0.0)
{
    SwivelInputs in;
    const Quat yaw(Eigen::AngleAxisd(turnDeg * kDeg, Vec3::UnitY()));
    in.waist = Transform{Vec3(0, 1.0, 0), yaw};
    in.chest = Transform{Vec3(0, 1.45, 0), yaw};
    in.tool = Transform{yaw * Vec3(0, 1.1, 0.35), yaw * Quat(Eigen::AngleAxisd(-60 * kDeg, Vec3::UnitX()))};
    for (int l = 0; l < kLimbCount; ++l) {
        const Limb limb = Limb(l);
        in.root[size_t(l)] = (isArm(limb) ? in.chest : in.waist).apply(b.limbRoot_ls(limb));
    }
    in.end[0] = yaw * Vec3(0.05, 1.1, 0.35);
    in.end[1] = yaw * Vec3(-0.03, 1.25, 0.25);
    in.end[2] = in.root[2] + yaw * Vec3(0, -0.85, 0.02);
    in.end[3] = in.root[3] + yaw * Vec3(0, -0.85, 0.02);
    return in;
}

// A take whose UA is `truth(features)` plus noise; features from a wandering body.
SwivelTrainingTake syntheticTake(const QString& label, int frames, unsigned seed,
                                 const std::function<double(int limb, const SwivelFeatures&)>& truth, double noiseDeg)
{
    BodyDimensions b;
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseDeg);
    SwivelFeatureExtractor ex;
    SwivelTrainingTake t;
    t.label = label;
    for (int f = 0; f < frames; ++f) {
        const double phase = 0.05 * f + seed;
        SwivelInputs in = standing(b, 20.0 * std::sin(0.3 * phase));
        in.end[0] += Vec3(0.15 * std::sin(phase), 0.2 * std::cos(0.7 * phase), 0.05 * std::sin(1.3 * phase));
        in.end[1] += Vec3(0.1 * std::cos(phase), 0.2 * std::sin(0.9 * phase), 0.05);
        in.end[2] += Vec3(0.05 * std::sin(0.4 * phase), 0.1 * (1 - std::cos(phase)), 0.1 * std::sin(phase));
        in.end[3] += Vec3(-0.05 * std::cos(0.5 * phase), 0.08 * (1 - std::sin(phase)), -0.1 * std::sin(phase));
        in.dt = f ? 1.0 / 60 : 0.0;
        std::array<SwivelFeatures, kLimbCount> x;
        ex.compute(in, b, &x);
        for (int l = 0; l < kLimbCount; ++l) {
            t.x[size_t(l)].push_back(x[size_t(l)]);
            t.ua[size_t(l)].push_back(truth(l, x[size_t(l)]) + noise(rng));
            t.radius[size_t(l)].push_back(0.1);
        }
    }
    return t;
}

} // namespace

class TestSwivelModel : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void featuresStartAtTheCalibrationAndMirror()
    {
        BodyDimensions b;
        SwivelFeatureExtractor ex;
        std::array<SwivelFeatures, kLimbCount> x;
        SwivelInputs in = standing(b);
        ex.compute(in, b, &x);
        // Calibrated cues are 0 on the first frame where the limb is bent enough to
        // calibrate on; a nearly straight limb's count from the body's calibration
        // swivel, as the absolute ones do. This pose has both.
        int bent = 0, straight = 0;
        for (int l = 0; l < kLimbCount; ++l) {
            const Limb limb = Limb(l);
            const double r = limbRadius(b.upperLength(limb), b.lowerLength(limb), (in.end[size_t(l)] - in.root[size_t(l)]).norm());
            const int absIndex = isArm(limb) ? 1 : 2;
            if (r >= kMinCalibrationRadius) {
                QCOMPARE(x[size_t(l)][0], 0.0);
                ++bent;
            } else {
                QVERIFY(std::abs(x[size_t(l)][0] - x[size_t(l)][size_t(absIndex)]) < 1e-9);
                ++straight;
            }
        }
        QVERIFY(bent > 0 && straight > 0);
        double phi = 0;
        QVERIFY(poleSwivelAngle(Limb::LeftLeg, in.root[2], in.end[2], in.waist.rotation * Vec3::UnitZ(), in.waist.rotation, &phi));
        QVERIFY(std::abs(x[2][3] - std::remainder(phi / kDeg - b.calibrationSwivel[2], 360.0)) < 1e-9);
        // The same pose turned 40 deg about the vertical: body-relative features do not move.
        SwivelFeatureExtractor ex2;
        std::array<SwivelFeatures, kLimbCount> y;
        ex2.compute(standing(b, 40.0), b, &y);
        for (int l = 0; l < kLimbCount; ++l)
            for (int k = 0; k < kSwivelFeatureCount; ++k)
                QVERIFY2(std::abs(x[size_t(l)][size_t(k)] - y[size_t(l)][size_t(k)]) < 1e-9,
                         qPrintable(QStringLiteral("limb %1 %2").arg(l).arg(swivelFeatureName(isArm(Limb(l)), k))));
        // A mirror-symmetric leg pair gives equal leg features (x outward on both sides).
        for (int k = 0; k < kSwivelFeatureCount; ++k)
            QVERIFY2(std::abs(x[2][size_t(k)] - x[3][size_t(k)]) < 1e-9, swivelFeatureName(false, k));
        // Moving the left hand outward raises hand_x on the left arm.
        in.end[0] += in.chest.rotation * Vec3(0.1, 0, 0);
        ex.compute(in, b, &y);
        QVERIFY(y[0][2] > x[0][2] + 0.05);
        // A cue counts from the first frame: the knee pulled outward turns the foot pole's plane.
        SwivelInputs turned = standing(b);
        turned.footFrames = true;
        turned.foot[0].rotation = Quat(Eigen::AngleAxisd(0.0, Vec3::UnitY()));
        turned.foot[1].rotation = turned.foot[0].rotation;
        SwivelFeatureExtractor ex3;
        ex3.compute(turned, b, &x);
        turned.foot[0].rotation = Quat(Eigen::AngleAxisd(30 * kDeg, Vec3::UnitY()));   // left foot turned out
        ex3.compute(turned, b, &y);
        QVERIFY2(std::abs(std::abs(y[2][0]) - 30.0) < 3.0, qPrintable(QString::number(y[2][0])));
        QVERIFY(std::abs(y[2][8] - 30.0) < 1e-6);   // foot_yaw, outward positive
        QCOMPARE(y[3][0], x[3][0]);                  // the right leg did not move
    }

    void modelFileRoundTripsAndNamesBadPlaces()
    {
        SwivelModel m;
        m.note = "test";
        m.limb[0] = {"ridge", 2.5, {}, 0.01, 100};
        m.limb[0].weight[3] = -4.0;
        m.limb[3] = {"cue", 0.0, {}, 0.0, 0};
        m.limb[3].weight[2] = 0.5;
        m.limb[3].weight[3] = 0.5;
        SwivelModel back;
        QString why;
        QVERIFY2(SwivelModel::fromJson(m.toJson(), &back, &why), qPrintable(why));
        QCOMPARE(back.limb[0].kind, QString("ridge"));
        QCOMPARE(back.limb[0].weight[3], -4.0);
        QCOMPARE(back.limb[3].weight[2], 0.5);
        QCOMPARE(back.limb[1].kind, QString("zero"));
        SwivelFeatures x{};
        x[3] = 1.0;
        QCOMPARE(back.limb[0].evaluate(x), 2.5 - 4.0);

        auto error = [](const QByteArray& json) {
            SwivelModel out;
            QString why;
            const bool ok = SwivelModel::fromJson(QJsonDocument::fromJson(json).object(), &out, &why);
            return ok ? QString("ok") : why;
        };
        const QByteArray head = R"({"format": "kinegraph-swivel-model", "version": 1, "limbs": )";
        QCOMPARE(error(R"({"format": "x", "version": 1, "limbs": {}})"), QString("$.format: expected \"kinegraph-swivel-model\""));
        QVERIFY(error(R"({"format": "kinegraph-swivel-model", "version": 2, "limbs": {}})").startsWith("$.version"));
        QVERIFY(error(head + R"({"left_hand": {"kind": "zero"}}})").startsWith("$.limbs.left_hand: not a limb"));
        QVERIFY(error(head + R"({"left_arm": {"kind": "magic"}}})").startsWith("$.limbs.left_arm.kind"));
        QVERIFY(error(head + R"({"left_arm": {"kind": "ridge", "weights": {"ankle_x": 1}}}})")
                    .startsWith("$.limbs.left_arm.weights.ankle_x: not a feature of the arms"));
        QVERIFY(error(head + R"({"left_leg": {"kind": "ridge", "weights": {"ankle_x": "1"}}}})")
                    .startsWith("$.limbs.left_leg.weights.ankle_x: expected a finite number"));
        QVERIFY(error(head + R"({"left_leg": {"kind": "ridge", "intercept": null}}})").startsWith("$.limbs.left_leg.intercept"));
        QVERIFY(error(head + R"({"left_leg": {"kind": "poly", "square": {"hand_y": 1}}}})")
                    .startsWith("$.limbs.left_leg.square.hand_y: not a feature of the legs"));
        QCOMPARE(error(head + R"({"left_leg": {"kind": "ridge", "intercept": 0, "weights": {"ankle_x": 1}}}})"), QString("ok"));
        // A fitted limb without its intercept or weights would be invented as 0 (issue
        // 24): refused; a "zero" limb needs neither.
        QVERIFY(error(head + R"({"left_leg": {"kind": "ridge", "weights": {"ankle_x": 1}}}})")
                    .startsWith("$.limbs.left_leg.intercept: missing (a ridge limb gives its intercept and weights"));
        QVERIFY(error(head + R"({"left_leg": {"kind": "cue", "intercept": 0}}})").startsWith("$.limbs.left_leg.weights: missing"));
        QCOMPARE(error(head + R"({"left_leg": {"kind": "zero"}}})"), QString("ok"));

        QTemporaryDir dir;
        const QString path = dir.filePath("m.json");
        QVERIFY(m.save(path, &why));
        QVERIFY(SwivelModel::load(path, &back, &why));
        QCOMPARE(back.limb[0].intercept, 2.5);
        QVERIFY(!SwivelModel::load(dir.filePath("missing.json"), &back, &why));
        QVERIFY(why.startsWith(dir.filePath("missing.json")));
    }

    void radiusIsTheTriangleHeight()
    {
        QVERIFY(std::abs(limbRadius(3, 4, 5) - 2.4) < 1e-12);
        QCOMPARE(limbRadius(0.3, 0.3, 0.6), 0.0);   // straight
        QCOMPARE(limbRadius(0.3, 0.3, 0.7), 0.0);   // out of reach
        QCOMPARE(limbRadius(0.3, 0.3, 0.0), 0.0);
        QVERIFY(std::abs(limbRadius(0.3, 0.3, std::sqrt(2) * 0.3) - 0.3 / std::sqrt(2)) < 1e-12);
    }

    // A residual that exists in every take is found and carries to a take never seen;
    // pure noise is not fitted (zero wins).
    void fitFindsWhatCarriesAndNothingElse()
    {
        auto truth = [](int l, const SwivelFeatures& x) {
            return isArm(Limb(l)) ? 40.0 * x[2] + 5.0 : x[2] + 30.0 * x[6];   // hand_x; cue_foot_abs + ankle_z
        };
        std::vector<SwivelTrainingTake> takes;
        for (unsigned s = 1; s <= 5; ++s)
            takes.push_back(syntheticTake(QStringLiteral("t%1").arg(s), 300, s, truth, 1.0));
        std::array<LimbSwivelFitReport, kLimbCount> report;
        const SwivelModel m = fitSwivelModel(takes, &report);
        const SwivelTrainingTake unseen = syntheticTake("unseen", 300, 11, truth, 0.0);
        for (int l = 0; l < kLimbCount; ++l) {
            QVERIFY2(report[size_t(l)].chosen != "zero", qPrintable(report[size_t(l)].chosen));
            QCOMPARE(report[size_t(l)].folds.size(), 5);
            double err = 0, zero = 0;
            for (size_t f = 0; f < unseen.ua[size_t(l)].size(); ++f) {
                err += std::abs(m.limb[size_t(l)].evaluate(unseen.x[size_t(l)][f]) - unseen.ua[size_t(l)][f]);
                zero += std::abs(unseen.ua[size_t(l)][f]);
            }
            QVERIFY2(err < 0.1 * zero, qPrintable(QStringLiteral("limb %1: %2 vs %3 (%4)").arg(l).arg(err).arg(zero).arg(report[size_t(l)].chosen)));
        }
        QCOMPARE(m.limb[0].weight[2] > 30.0, true);

        // UA unrelated to anything, a different offset per take: whatever is chosen is
        // no worse than zero by more than the eligibility bound on a take never seen.
        auto offset = [](unsigned s) { return [s](int, const SwivelFeatures&) { return s % 2 ? 8.0 : -8.0; }; };
        std::vector<SwivelTrainingTake> noise;
        for (unsigned s = 1; s <= 5; ++s)
            noise.push_back(syntheticTake(QStringLiteral("n%1").arg(s), 300, s, offset(s), 3.0));
        const SwivelModel z = fitSwivelModel(noise, &report);
        const SwivelTrainingTake unseenNoise = syntheticTake("unseen", 300, 12, offset(12), 3.0);
        for (int l = 0; l < kLimbCount; ++l) {
            QVERIFY(report[size_t(l)].chosen != "constant");   // the offsets do not carry
            double err = 0, zero = 0;
            for (size_t f = 0; f < unseenNoise.ua[size_t(l)].size(); ++f) {
                err += std::abs(z.limb[size_t(l)].evaluate(unseenNoise.x[size_t(l)][f]) - unseenNoise.ua[size_t(l)][f]);
                zero += std::abs(unseenNoise.ua[size_t(l)][f]);
            }
            QVERIFY2(err <= kMaxFoldRatio * zero, qPrintable(QStringLiteral("limb %1: %2 vs %3 (%4)").arg(l).arg(err).arg(zero).arg(report[size_t(l)].chosen)));
        }

        // A quadratic in one body-relative input (the paper's form) is found as such.
        auto quadratic = [](int l, const SwivelFeatures& x) {
            const double h = x[size_t(isArm(Limb(l)) ? 3 : 5)];   // hand_y / ankle_y
            return 4.0 + 30.0 * h + 60.0 * h * h;
        };
        std::vector<SwivelTrainingTake> quads;
        for (unsigned s = 1; s <= 5; ++s)
            quads.push_back(syntheticTake(QStringLiteral("q%1").arg(s), 300, s, quadratic, 0.2));
        const SwivelModel qm = fitSwivelModel(quads, &report, SwivelFitOptions{SwivelFitRule::MirroredBest});
        QCOMPARE(report[0].chosen, QString("poly hand_y"));
        QVERIFY(std::abs(qm.limb[0].square[3] - 60.0) < 3.0);
        const SwivelTrainingTake unseenQuad = syntheticTake("unseen", 300, 13, quadratic, 0.0);
        for (size_t f = 0; f < unseenQuad.ua[0].size(); f += 37)
            QVERIFY(std::abs(qm.limb[0].evaluate(unseenQuad.x[0][f]) - unseenQuad.ua[0][f]) < 0.5);
        SwivelModel back;
        QString why;
        QVERIFY2(SwivelModel::fromJson(qm.toJson(), &back, &why), qPrintable(why));
        QCOMPARE(back.limb[0].square[3], qm.limb[0].square[3]);

        // Two takes: too few folds to choose anything but zero.
        const SwivelModel two = fitSwivelModel({takes[0], takes[1]}, &report);
        QCOMPARE(report[0].chosen, QString("zero"));
        QVERIFY(!report[0].note.isEmpty());
        QCOMPARE(two.limb[0].evaluate(takes[0].x[0][5]), 0.0);
    }

    // Mirrored sides: a pair is one model fitted on both sides' frames, so a side
    // that alone has too few takes to choose on is fitted on its twin's as well.
    void mirroredSidesShareTheirTakes()
    {
        auto truth = [](int l, const SwivelFeatures& x) { return isArm(Limb(l)) ? 40.0 * x[2] + 5.0 : x[2] + 30.0 * x[6]; };
        std::vector<SwivelTrainingTake> takes;
        for (unsigned s = 1; s <= 5; ++s) {
            SwivelTrainingTake t = syntheticTake(QStringLiteral("t%1").arg(s), 300, s, truth, 1.0);
            const int hidden = s <= 2 ? 1 : 0;   // takes 1-2: left side only; 3-5: right only
            for (int l : {hidden, hidden + 2})
                std::fill(t.ua[size_t(l)].begin(), t.ua[size_t(l)].end(), std::nan(""));
            takes.push_back(t);
        }
        std::array<LimbSwivelFitReport, kLimbCount> separate, mirrored;
        const SwivelModel a = fitSwivelModel(takes, &separate, SwivelFitOptions{SwivelFitRule::SeparateBest});
        for (int l : {0, 2})
            QCOMPARE(separate[size_t(l)].chosen, QString("zero"));   // the left sides: 2 takes, under kMinFolds
        QCOMPARE(separate[0].folds.size(), 2);
        QCOMPARE(separate[1].folds.size(), 3);
        const SwivelModel m = fitSwivelModel(takes, &mirrored, SwivelFitOptions{SwivelFitRule::MirroredMean});
        const SwivelTrainingTake unseen = syntheticTake("unseen", 300, 11, truth, 0.0);
        for (int l = 0; l < kLimbCount; ++l) {
            QCOMPARE(mirrored[size_t(l)].folds.size(), 5);
            QVERIFY(mirrored[size_t(l)].note.contains("both sides"));
            QCOMPARE(m.limb[size_t(l)].weight, m.limb[size_t(l ^ 1)].weight);   // one model for the pair
            double err = 0, zero = 0;
            for (size_t f = 0; f < unseen.ua[size_t(l)].size(); ++f) {
                err += std::abs(m.limb[size_t(l)].evaluate(unseen.x[size_t(l)][f]) - unseen.ua[size_t(l)][f]);
                zero += std::abs(unseen.ua[size_t(l)][f]);
            }
            QVERIFY2(err < 0.1 * zero, qPrintable(QStringLiteral("limb %1: %2 vs %3 (%4)").arg(l).arg(err).arg(zero).arg(mirrored[size_t(l)].chosen)));
        }
        (void)a;
    }

    // The default choice is the mean of the eligible candidates the folds cannot tell
    // from the best (mean excess within one standard error): kind "average", its
    // members named, its inner-fold errors those of the mean of the members' fold
    // models. Where the folds do tell (a clean relation), the best stands nearly alone.
    void averageIsTheMeanOfTheEligible()
    {
        // Two inputs together (only the ridge family fits the arms; the legs: a cue plus
        // a residual), noisy: the ridge / residual variants differ by less than the folds
        // can tell, the single-input ones by more.
        auto truth = [](int l, const SwivelFeatures& x) {
            return isArm(Limb(l)) ? 20.0 * x[2] + 15.0 * x[3] + 5.0 : x[2] + 30.0 * x[6];
        };
        std::vector<SwivelTrainingTake> takes;
        for (unsigned s = 1; s <= 5; ++s)
            takes.push_back(syntheticTake(QStringLiteral("t%1").arg(s), 300, s, truth, 1.0));
        std::array<LimbSwivelFitReport, kLimbCount> best, avg;
        const SwivelModel b = fitSwivelModel(takes, &best, SwivelFitOptions{SwivelFitRule::MirroredBest});
        const SwivelModel m = fitSwivelModel(takes, &avg, SwivelFitOptions{SwivelFitRule::MirroredMean});
        for (int l = 0; l < kLimbCount; ++l) {
            const LimbSwivelFitReport& r = avg[size_t(l)];
            int eligible = 0;
            for (const SwivelCandidateScore& c : r.candidates)
                eligible += c.eligible && c.name != "zero";
            QVERIFY(eligible >= 2);
            QCOMPARE(m.limb[size_t(l)].kind, QString("average"));
            QVERIFY(r.members.size() >= 2 && r.members.size() < eligible);   // not every eligible one
            for (const QString& name : r.members) {
                const auto c = std::find_if(r.candidates.begin(), r.candidates.end(),
                                            [&](const SwivelCandidateScore& x) { return x.name == name; });
                QVERIFY(c != r.candidates.end() && c->eligible);
            }
            QVERIFY(r.members.contains(best[size_t(l)].chosen));
            QCOMPARE(m.limb[size_t(l)].members, r.members);
            QVERIFY(r.chosen.contains(best[size_t(l)].chosen));   // "average of N (best alone: X)"
            QCOMPARE(int(r.averageFoldErrorCm.size()), int(r.folds.size()));
            // Every member is within kMaxFoldRatio of zero on every fold; so is their mean
            // here (the error is convex in the prediction).
            for (size_t i = 0; i < r.averageFoldErrorCm.size(); ++i)
                QVERIFY(r.averageFoldErrorCm[i] <= kMaxFoldRatio * std::max(0.5, r.zeroErrorCm[i]));
        }
        SwivelModel back;
        QString why;
        QVERIFY2(SwivelModel::fromJson(m.toJson(), &back, &why), qPrintable(why));
        QCOMPARE(back.limb[2].kind, QString("average"));
        QCOMPARE(back.limb[2].members, m.limb[2].members);
        const SwivelTrainingTake unseen = syntheticTake("unseen", 300, 11, truth, 0.0);
        for (size_t f = 0; f < unseen.ua[2].size(); f += 29)
            QCOMPARE(back.limb[2].evaluate(unseen.x[2][f]), m.limb[2].evaluate(unseen.x[2][f]));
        QVERIFY(std::abs(b.limb[0].evaluate(unseen.x[0][7]) - unseen.ua[0][7]) < 2.0);
        QVERIFY(std::abs(m.limb[0].evaluate(unseen.x[0][7]) - unseen.ua[0][7]) < 2.0);

        const QByteArray bad = R"({"format": "kinegraph-swivel-model", "version": 1, "limbs": {"left_leg": {"kind": "average", "members": ["a", 3]}}})";
        QVERIFY(!SwivelModel::fromJson(QJsonDocument::fromJson(bad).object(), &back, &why));
        QVERIFY2(why.startsWith("$.limbs.left_leg.members[1]: expected a string"), qPrintable(why));
    }

    // Auto: the rule is chosen per limb pair by leave-one-take-out. Sides that follow
    // the same mirrored law are pooled; sides that do not (the right arm's swivel
    // against its hand height, the left's against its outward reach) are fitted
    // apart, and each law carries to a take never seen.
    void autoRuleChoosesPerPair()
    {
        auto truth = [](int l, const SwivelFeatures& x) {
            if (l == 0)
                return 40.0 * x[2];        // left arm: hand_x
            if (l == 1)
                return 40.0 * x[3];        // right arm: hand_y, another law
            return x[2] + 30.0 * x[6];     // legs: the same mirrored law
        };
        std::vector<SwivelTrainingTake> takes;
        for (unsigned s = 1; s <= 5; ++s)
            takes.push_back(syntheticTake(QStringLiteral("t%1").arg(s), 300, s, truth, 1.0));
        std::array<LimbSwivelFitReport, kLimbCount> report;
        const SwivelModel m = fitSwivelModel(takes, &report);
        for (int l = 0; l < kLimbCount; ++l) {
            QCOMPARE(int(report[size_t(l)].ruleScores.size()), 3);
            QVERIFY(report[size_t(l)].rule.startsWith("auto: "));
        }
        QCOMPARE(report[0].rule, QString("auto: separate-best"));
        QVERIFY2(report[2].rule != "auto: separate-best", qPrintable(report[2].rule));
        QVERIFY(report[0].ruleScores[0] < report[0].ruleScores[1]);   // apart beats pooled for the arms
        const SwivelTrainingTake unseen = syntheticTake("unseen", 300, 11, truth, 0.0);
        for (int l = 0; l < kLimbCount; ++l) {
            double err = 0, zero = 0;
            for (size_t f = 0; f < unseen.ua[size_t(l)].size(); ++f) {
                err += std::abs(m.limb[size_t(l)].evaluate(unseen.x[size_t(l)][f]) - unseen.ua[size_t(l)][f]);
                zero += std::abs(unseen.ua[size_t(l)][f]);
            }
            QVERIFY2(err < 0.1 * zero, qPrintable(QStringLiteral("limb %1: %2 vs %3 (%4)").arg(l).arg(err).arg(zero).arg(report[size_t(l)].rule)));
        }
        SwivelFitRule r{};
        QVERIFY(parseSwivelFitRule("mirrored-mean", &r) && r == SwivelFitRule::MirroredMean);
        QVERIFY(!parseSwivelFitRule("mirrored", &r));
        QCOMPARE(QString(swivelFitRuleName(SwivelFitRule::Auto)), QString("auto"));
    }

    void oneEuroSmoothsRestAndFollowsMotion()
    {
        OneEuroFilter slow{1.0, 0.0, 1.0};
        OneEuroFilter fast{1.0, 1.0, 1.0};
        QCOMPARE(slow.filter(5.0, 0.0), 5.0);   // first sample passes
        fast.filter(5.0, 0.0);
        double ys = 0, yf = 0;
        for (int i = 0; i < 12; ++i) {   // a 10-degree step, 0.1 s at 120 Hz
            ys = slow.filter(15.0, 1.0 / 120);
            yf = fast.filter(15.0, 1.0 / 120);
        }
        QVERIFY(ys > 5.0 && ys < 15.0);
        QVERIFY2(yf > ys + 1.0, qPrintable(QStringLiteral("%1 %2").arg(yf).arg(ys)));
        // Non-finite input restarts from the next sample.
        QVERIFY(std::isnan(slow.filter(std::nan(""), 1.0 / 120)));
        QCOMPARE(slow.filter(3.0, 1.0 / 120), 3.0);
        // Jitter at rest: the filtered RMS is well below the input's.
        OneEuroFilter rest{1.0, 0.0, 1.0};
        std::mt19937 rng(3);
        std::normal_distribution<double> n(0.0, 1.0);
        double in2 = 0, out2 = 0;
        rest.filter(0.0, 0.0);
        for (int i = 0; i < 2000; ++i) {
            const double x = n(rng);
            const double y = rest.filter(x, 1.0 / 120);
            in2 += x * x;
            out2 += y * y;
        }
        QVERIFY(out2 < 0.2 * in2);
    }

    void nodeEvaluatesItsModel()
    {
        QTemporaryDir dir;
        SwivelModel m;
        m.limb[0] = {"ridge", 3.0, {}, 0.0, 0};
        m.limb[0].weight[2] = 10.0;   // hand_x
        m.limb[2] = {"cue", 0.0, {}, 0.0, 0};
        m.limb[2].weight[3] = 1.0;    // cue_pelvis_abs
        QString why;
        QVERIFY(m.save(dir.filePath("m.json"), &why));
        test::Harness h(registry_, "body.learned_swivel", {{"model", dir.filePath("m.json")}});
        QVERIFY2(h.configured(), qPrintable(h.error()));
        BodyDimensions b;
        const SwivelInputs in = standing(b);
        h.in<Transform>(4) = in.chest;
        h.in<Transform>(5) = in.waist;
        h.in<Transform>(6) = in.tool;
        for (int l = 0; l < kLimbCount; ++l)
            h.in<Vec3>(7 + l) = in.end[size_t(l)];
        h.in<BodyDimensions>(11) = b;
        h.run(0);
        SwivelFeatureExtractor ex;
        std::array<SwivelFeatures, kLimbCount> x;
        ex.compute(in, b, &x);
        QVERIFY(std::abs(h.out<Scalar>(0) - (3.0 + 10.0 * x[0][2])) < 1e-9);
        QCOMPARE(h.out<Scalar>(1), 0.0);
        QVERIFY(std::abs(h.out<Scalar>(2) - x[2][3]) < 1e-9);
        QCOMPARE(h.out<Scalar>(4), 1.0);
        QVERIFY(h.node().problem() == nullptr);
        // A NaN input holds the last output and says so.
        const double last = h.out<Scalar>(0);
        h.in<Vec3>(7) = Vec3(std::nan(""), 0, 0);
        h.run(1);
        QCOMPARE(h.out<Scalar>(0), last);
        QVERIFY(h.node().problem() != nullptr);

        test::Harness empty(registry_, "body.learned_swivel");
        QVERIFY(empty.configured());
        empty.run(0);
        QCOMPARE(empty.out<Scalar>(0), 0.0);
        QVERIFY(QString(empty.node().problem()).contains("no model"));

        QFile bad(dir.filePath("bad.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(R"({"format": "kinegraph-swivel-model", "version": 1, "limbs": {"left_arm": {"kind": "x"}}})");
        bad.close();
        test::Harness broken(registry_, "body.learned_swivel", {{"model", dir.filePath("bad.json")}});
        QVERIFY(!broken.configured());
        QVERIFY2(broken.error().contains("bad.json") && broken.error().contains("$.limbs.left_arm.kind"), qPrintable(broken.error()));
    }
};

QTEST_GUILESS_MAIN(TestSwivelModel)
#include "tst_swivel_model.moc"
