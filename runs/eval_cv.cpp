// Leave-one-take-out evaluation (eval_cv.h).
#include "eval_cv.h"

#include "run_error.h"
#include "fit_training.h"

#include "body/fit_set.h"
#include "body/swivel.h"
#include "graph/resource_cache.h"
#include "take/take.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace kg::runs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kLimbKeys[] = {"left_arm", "right_arm", "left_leg", "right_leg"};

bool armJoint(int k) { return body::isArm(capture::evaluatedJoints()[size_t(k)].limb); }

// One evaluated run: the cell and each joint's per-frame errors (cm) over its frames.
struct Measured {
    CvCell cell{};
    std::array<std::vector<double>, capture::kEvalJointCount> errors;
};

Measured measure(const capture::VirtualCapture& c, const EvalRun& run)
{
    Measured m;
    const std::vector<bool> all(size_t(c.frameCount()), true);
    const capture::EvalMetrics armMetrics = capture::evaluatePoses(run.poses, c.truth, run.swivelDeg, c.twoHanded);
    const capture::EvalMetrics legMetrics = capture::evaluatePoses(run.poses, c.truth, run.swivelDeg, all);
    for (int k = 0; k < capture::kEvalJointCount; ++k) {
        const bool arm = armJoint(k);
        const std::vector<bool>& used = arm ? c.twoHanded : all;
        const int j = body::idx(capture::evaluatedJoints()[size_t(k)].joint);
        for (size_t f = 0; f < used.size(); ++f)
            if (used[f])
                m.errors[size_t(k)].push_back(100.0 * (run.poses[f].joints[size_t(j)].position - c.truth[f].joints[size_t(j)].position).norm());
        CvJoint& cj = m.cell[size_t(k)];
        cj.frames = int(m.errors[size_t(k)].size());
        const capture::JointMetrics& jm = (arm ? armMetrics : legMetrics).joints[size_t(k)];
        cj.meanCm = cj.frames ? jm.meanCm : kNaN;
        cj.p95Cm = cj.frames ? jm.p95Cm : kNaN;
        cj.jitterMm = cj.frames ? jm.jitterMm : kNaN;
    }
    return m;
}

double p95(std::vector<double> v)
{
    if (v.empty())
        return kNaN;
    std::sort(v.begin(), v.end());
    const size_t rank = size_t(std::ceil(0.95 * double(v.size())));
    return v[std::max<size_t>(rank, 1) - 1];
}

// The paper's training frames of one take, as `kinegraph-cli fit` makes them:
// arms' UA only on two-handed frames.
std::vector<body::FitFrame> paperFrames(const CvTake& t, const QString& sport)
{
    const TrainingTake tt = trainingTakeFromCapture(t.capture, t.label);
    std::vector<body::FitFrame> frames = runTraining(tt, sport, {}).frames;
    for (size_t f = 0; f < frames.size(); ++f)
        if (f >= t.capture.twoHanded.size() || !t.capture.twoHanded[f])
            frames[f].ua[0] = frames[f].ua[1] = kNaN;
    return frames;
}

EvalSetup baseSetup(const CvSetup& s)
{
    EvalSetup e;
    e.graphPath = s.graphPath;
    e.effectors = s.effectors;
    e.allFrames = true;
    e.poseNode = s.poseNode;
    e.sets = s.sets;
    e.trackers = s.trackers;
    return e;
}

bool isLearned(const QString& name) { return name == QLatin1String("learned") || name == QLatin1String("smoothed"); }

QVariantMap learnedParams(const CvSetup& s, const QString& name)
{
    QVariantMap p = s.learnedParams;
    if (name == QLatin1String("smoothed"))
        p.insert("smoothing", "one_euro");
    return p;
}

// The learned estimator's training data of one take: what it reads in this wiring
// and the true UA; arms only on two-handed frames.
body::SwivelTrainingTake learnedTraining(const CvTake& t, const CvSetup& s, const NodeRegistry& registry)
{
    EvalSetup e = baseSetup(s);
    e.estimatorType = QStringLiteral("body.learned_swivel");
    e.estimatorParams = s.learnedParams;
    e.estimatorParams.insert("model", QString());   // no model: what it reads does not depend on it
    e.collectSwivelInputs = true;
    const EvalRun run = runEvaluation(t.capture, e, registry);
    body::SwivelTrainingTake out;
    out.label = t.label;
    body::SwivelFeatureExtractor extractor;
    std::array<body::SwivelFeatures, body::kLimbCount> x;
    for (size_t f = 0; f < run.swivelInputs.size(); ++f) {
        extractor.compute(run.swivelInputs[f], t.capture.dims, &x);
        const bool held = f < t.capture.twoHanded.size() && t.capture.twoHanded[f];
        for (int l = 0; l < body::kLimbCount; ++l) {
            out.x[size_t(l)].push_back(x[size_t(l)]);
            const body::Limb limb = body::Limb(l);
            const body::SwivelInputs& in = run.swivelInputs[f];
            out.radius[size_t(l)].push_back(body::limbRadius(t.capture.dims.upperLength(limb), t.capture.dims.lowerLength(limb),
                                                             (in.end[size_t(l)] - in.root[size_t(l)]).norm()));
            const double ua = run.measuredUa[size_t(l)][f];
            out.ua[size_t(l)].push_back(body::isArm(body::Limb(l)) && !held ? kNaN : ua);
        }
    }
    return out;
}

} // namespace

namespace {

// --model-out and --set-out: the learned model and the paper's set fitted on every
// take (the folds fitted on all but one).
void writeCvOutputs(const CvSetup& setup, const std::vector<body::SwivelTrainingTake>& learned,
                    const std::vector<std::vector<body::FitFrame>>& paper, const std::vector<body::CaseSpec>& cases,
                    bool wantLearned, CvResult& r)
{
    if (!setup.modelOut.isEmpty()) {
        if (!wantLearned)
            throw RunError{QStringLiteral("eval --cv: --model-out needs the learned estimator in --estimators"), RunError::Usage};
        body::SwivelModel model = body::fitSwivelModel(learned, &r.allTakes, setup.learnedFit);
        model.note = QStringLiteral("kinegraph-cli eval --cv %1 (effectors %2): %3").arg(setup.graphPath, effectorsName(setup.effectors), model.note);
        QString why;
        if (!model.save(setup.modelOut, &why))
            throw RunError{why};
    }
    if (!setup.setOut.isEmpty()) {
        if (!setup.estimators.contains("paper"))
            throw RunError{QStringLiteral("eval --cv: --set-out needs the paper estimator in --estimators"), RunError::Usage};
        std::vector<body::FitFrame> frames;
        for (const auto& t : paper)
            frames.insert(frames.end(), t.begin(), t.end());
        std::vector<body::FitCaseResult> results;
        body::RegressionSet set = body::fitRegressionSet(frames, cases, setup.sport, QStringLiteral("calibration"), &results);
        set.note = QStringLiteral("kinegraph-cli eval --cv: the paper's cases fitted on %1 (arms on two-handed frames, legs on all)")
                       .arg(r.takes.join(", "));
        QString why;
        if (!set.save(setup.setOut, &why))
            throw RunError{why};
    }

}

// Each estimator's cells per take and its pooled row (every frame of every take).
void poolCells(const std::vector<std::vector<Measured>>& measured, CvResult& r)
{
    for (size_t e = 0; e < measured.size(); ++e) {
        std::vector<CvCell> row;
        CvCell pooled{};
        for (int k = 0; k < capture::kEvalJointCount; ++k) {
            std::vector<double> all;
            double jitter = 0.0;
            int jitterFrames = 0;
            for (const Measured& m : measured[e]) {
                all.insert(all.end(), m.errors[size_t(k)].begin(), m.errors[size_t(k)].end());
                if (m.cell[size_t(k)].frames && std::isfinite(m.cell[size_t(k)].jitterMm)) {
                    jitter += m.cell[size_t(k)].jitterMm * m.cell[size_t(k)].frames;
                    jitterFrames += m.cell[size_t(k)].frames;
                }
            }
            CvJoint& p = pooled[size_t(k)];
            p.frames = int(all.size());
            double sum = 0.0;
            for (double v : all)
                sum += v;
            p.meanCm = all.empty() ? kNaN : sum / double(all.size());
            p.p95Cm = p95(all);
            p.jitterMm = jitterFrames ? jitter / jitterFrames : kNaN;
        }
        for (const Measured& m : measured[e])
            row.push_back(m.cell);
        r.cells.push_back(row);
        r.pooled.push_back(pooled);
    }
}

} // namespace

CvResult runCrossValidation(const std::vector<CvTake>& takes, const CvSetup& setup, const NodeRegistry& registry,
                            const std::function<void(const QString&)>& progress)
{
    const QStringList known{"constant", "heuristic", "graph", "paper", "learned", "smoothed"};
    for (const QString& e : setup.estimators)
        if (!known.contains(e))
            throw RunError{QStringLiteral("eval --cv: --estimators: '%1' is not one of %2").arg(e, known.join(", ")), RunError::Usage};
    if (takes.size() < 2)
        throw RunError{QStringLiteral("eval --cv: needs at least two takes (--mocap A --mocap B ...)"), RunError::Usage};
    std::vector<body::CaseSpec> cases;
    if (setup.estimators.contains("paper") && !body::sportCases(setup.sport, &cases))
        throw RunError{QStringLiteral("eval --cv: --sport '%1': expected sword, bat or golf").arg(setup.sport), RunError::Usage};
    auto say = [&](const QString& text) {
        if (progress)
            progress(text);
    };

    CvResult r;
    r.estimators = setup.estimators;
    for (const CvTake& t : takes)
        r.takes << t.label;

    // Training data per take, made once (it does not depend on the held-out take).
    std::vector<std::vector<body::FitFrame>> paper;
    std::vector<body::SwivelTrainingTake> learned;
    const bool wantLearned = std::any_of(setup.estimators.begin(), setup.estimators.end(), isLearned);
    for (const CvTake& t : takes) {
        if (setup.estimators.contains("paper")) {
            say(QStringLiteral("training frames (paper): %1").arg(t.label));
            paper.push_back(paperFrames(t, setup.sport));
        }
        if (wantLearned) {
            say(QStringLiteral("training frames (learned): %1").arg(t.label));
            learned.push_back(learnedTraining(t, setup, registry));
        }
    }

    std::vector<std::vector<Measured>> measured(size_t(setup.estimators.size()));
    for (size_t h = 0; h < takes.size(); ++h) {
        CvFold fold;
        fold.heldOut = takes[h].label;
        // Fit on the others.
        std::shared_ptr<const ScopedMemoryResource> paperSet, learnedModel;
        if (setup.estimators.contains("paper")) {
            std::vector<body::FitFrame> frames;
            for (size_t t = 0; t < takes.size(); ++t)
                if (t != h)
                    frames.insert(frames.end(), paper[t].begin(), paper[t].end());
            std::vector<body::FitCaseResult> results;
            auto set = std::make_shared<body::RegressionSet>(
                body::fitRegressionSet(frames, cases, setup.sport, QStringLiteral("calibration"), &results));
            QStringList parts;
            for (const body::FitCaseResult& c : results)
                parts << QStringLiteral("%1 %2 %3: %4/%5 frames").arg(c.spec.group == body::Group::Upper ? "upper" : "lower",
                                                                      c.spec.state, body::travelName(c.spec.travel))
                             .arg(c.frames[0]).arg(c.frames[1]);
            fold.paperNote = parts.join("; ");
            paperSet = std::make_shared<const ScopedMemoryResource>(QStringLiteral("cv-set"),
                                                                    std::shared_ptr<const body::RegressionSet>(set));
        }
        if (wantLearned) {
            std::vector<body::SwivelTrainingTake> train;
            for (size_t t = 0; t < takes.size(); ++t)
                if (t != h)
                    train.push_back(learned[t]);
            auto model = std::make_shared<body::SwivelModel>(body::fitSwivelModel(train, &fold.learned, setup.learnedFit));
            learnedModel = std::make_shared<const ScopedMemoryResource>(QStringLiteral("cv-model"),
                                                                        std::shared_ptr<const body::SwivelModel>(model));
        }
        if (paperSet || learnedModel)
            r.folds.push_back(fold);
        // Evaluate on the held-out take.
        for (qsizetype e = 0; e < setup.estimators.size(); ++e) {
            const QString& name = setup.estimators[e];
            say(QStringLiteral("%1 on %2").arg(name, takes[h].label));
            EvalSetup es = baseSetup(setup);
            if (name == "constant")
                es.baseline = Baseline::Constant;
            else if (name == "heuristic")
                es.baseline = Baseline::Heuristic;
            else if (name == "paper") {
                es.estimatorType = QStringLiteral("body.regression_swivel");
                es.estimatorParams = {{"source", "file"}, {"file", paperSet->name()}};
            } else if (isLearned(name)) {
                es.estimatorType = QStringLiteral("body.learned_swivel");
                es.estimatorParams = learnedParams(setup, name);
                es.estimatorParams.insert("model", learnedModel->name());
            }
            measured[size_t(e)].push_back(measure(takes[h].capture, runEvaluation(takes[h].capture, es, registry)));
        }
    }

    writeCvOutputs(setup, learned, paper, cases, wantLearned, r);
    poolCells(measured, r);
    return r;
}

QJsonObject crossValidationJson(const CvResult& r, const CvSetup& setup)
{
    auto number = [](double v) { return std::isfinite(v) ? QJsonValue(std::round(v * 1e4) / 1e4) : QJsonValue(); };
    auto cellJson = [&](const CvCell& c) {
        QJsonObject joints;
        for (int k = 0; k < capture::kEvalJointCount; ++k)
            joints.insert(QLatin1String(body::jointName(capture::evaluatedJoints()[size_t(k)].joint)),
                          QJsonObject{{"mean_cm", number(c[size_t(k)].meanCm)},
                                      {"p95_cm", number(c[size_t(k)].p95Cm)},
                                      {"jitter_mm", number(c[size_t(k)].jitterMm)},
                                      {"frames", c[size_t(k)].frames}});
        return joints;
    };
    QJsonObject estimators;
    for (qsizetype e = 0; e < r.estimators.size(); ++e) {
        QJsonObject perTake;
        for (qsizetype t = 0; t < r.takes.size(); ++t)
            perTake.insert(r.takes[t], cellJson(r.cells[size_t(e)][size_t(t)]));
        estimators.insert(r.estimators[e], QJsonObject{{"takes", perTake}, {"pooled", cellJson(r.pooled[size_t(e)])}});
    }
    auto learnedJson = [&](const std::array<body::LimbSwivelFitReport, body::kLimbCount>& reports) {
        QJsonObject learned;
        for (int l = 0; l < body::kLimbCount; ++l) {
            const body::LimbSwivelFitReport& rep = reports[size_t(l)];
            QJsonArray cands;
            for (const body::SwivelCandidateScore& c : rep.candidates) {
                QJsonArray errs;
                for (double v : c.foldErrorCm)
                    errs.append(number(v));
                cands.append(QJsonObject{{"name", c.name}, {"score", number(c.score)}, {"eligible", c.eligible}, {"fold_error_cm", errs}});
            }
            QJsonObject limb{{"chosen", rep.chosen},
                             {"inner_folds", QJsonArray::fromStringList(rep.folds)},
                             {"note", rep.note},
                             {"candidates", cands}};
            limb.insert("rule", rep.rule);
            if (!rep.ruleScores.empty()) {
                QJsonObject scores;
                const char* const fixed[] = {"separate-best", "mirrored-best", "mirrored-mean"};
                for (size_t i = 0; i < rep.ruleScores.size() && i < 3; ++i)
                    scores.insert(QLatin1String(fixed[i]), number(rep.ruleScores[i]));
                limb.insert("rule_scores", scores);
            }
            if (!rep.members.isEmpty()) {
                QJsonArray errs;
                for (double v : rep.averageFoldErrorCm)
                    errs.append(number(v));
                limb.insert("members", QJsonArray::fromStringList(rep.members));
                limb.insert("average_fold_error_cm", errs);
            }
            learned.insert(QLatin1String(kLimbKeys[l]), limb);
        }
        return learned;
    };
    QJsonArray folds;
    for (const CvFold& f : r.folds)
        folds.append(QJsonObject{{"held_out", f.heldOut}, {"learned", learnedJson(f.learned)}, {"paper_cases", f.paperNote}});
    return QJsonObject{{"graph", setup.graphPath},
                       {"learned_rule", QLatin1String(body::swivelFitRuleName(setup.learnedFit.rule))},
                       {"effectors", effectorsName(setup.effectors)},
                       {"trackers", setup.trackers.isEmpty() ? QJsonValue("graph") : QJsonValue(QJsonArray::fromStringList(setup.trackers))},
                       {"sport", setup.sport},
                       {"frames", "arms: two-handed frames; legs: all frames"},
                       {"takes", QJsonArray::fromStringList(r.takes)},
                       {"estimators", estimators},
                       {"folds", folds},
                       {"all_takes", setup.modelOut.isEmpty() ? QJsonValue() : QJsonValue(learnedJson(r.allTakes))}};
}

} // namespace kg::runs
