// Leave-one-take-out evaluation behind `kinegraph-cli eval --cv`: for each take, every
// estimator that fits is fitted on all the other takes and the graph is evaluated
// on the held-out one (runs/eval_run.h), against the constant baseline.
//
// Estimators (CvSetup::estimators):
//   constant   UA held at 0, the calibration swivel (eval --baseline constant)
//   heuristic  body.pole_swivel, no fitting (eval --baseline heuristic)
//   graph      the graph as it is (its own estimator and set: NOT held out when that
//              set was fitted on these takes; for reference)
//   paper      the paper's per-motion polynomials (body.regression_swivel with the
//              sport's cases, body::sportCases) refitted on the training takes per
//              fold, exactly as `kinegraph-cli fit` fits a set: UA measured against
//              the grip point / planted foot, arms on two-handed frames, legs on all
//   learned    body.learned_swivel with a model fitted per fold on the training
//              takes (body/swivel_model_fit.h: every choice by leave-one-take-out
//              inside the training takes), trained on what the estimator reads in
//              this evaluation's own wiring (effectors, trackers) against the true UA
//              about the IK's axis
//   smoothed   learned, with its One-Euro filter on (smoothing = one_euro)
// The graph's estimator is the node driving every IK's ua; paper, learned and
// smoothed replace it (GraphDocument::replaceNode, every wire kept).
//
// Frames: elbows and wrists over the take's two-handed frames (the tool held, as
// eval measures by default), knees and ankles over all frames. Pooled: every
// take's frames together (mean and p95 over the pooled frames; jitter the
// frame-weighted mean of the takes').
//
// Control (main) thread. Errors throw RunError naming the take or graph.
#pragma once

#include "eval_run.h"

#include "body/swivel_model_fit.h"

#include <QJsonObject>

#include <functional>

namespace kg::runs {

struct CvTake {
    QString label;                      // e.g. "02_07_iclone"
    capture::VirtualCapture capture;
};

struct CvSetup {
    QString graphPath;
    Effectors effectors = Effectors::Mocap;
    QStringList estimators{"constant", "heuristic", "paper", "learned"};
    QString sport = "sword";            // the paper estimator's cases
    QStringList trackers;               // EvalSetup::trackers
    QString poseNode;
    QStringList sets;                   // applied to every run (after the rewiring)
    QVariantMap learnedParams;          // extra parameters of body.learned_swivel (foot_heading...)
    body::SwivelFitOptions learnedFit;  // how its model is fitted (sides, choice)
    // When set: after the folds, the learned model / the paper's set fitted on ALL
    // the takes is saved there (what a shipped graph uses; its note names the takes).
    QString modelOut, setOut;
};

struct CvJoint {
    double meanCm = 0, p95Cm = 0, jitterMm = 0;
    int frames = 0;                     // 0: not measured on this take (no two-handed frame)
};
using CvCell = std::array<CvJoint, capture::kEvalJointCount>;

struct CvFold {
    QString heldOut;
    std::array<body::LimbSwivelFitReport, body::kLimbCount> learned;   // the learned model's choices
    QString paperNote;                                                  // the refitted set's cases and frames
};

struct CvResult {
    QStringList takes;
    QStringList estimators;
    std::vector<std::vector<CvCell>> cells;   // [estimator][take]
    std::vector<CvCell> pooled;               // [estimator]
    std::vector<CvFold> folds;                // per held-out take (learned / paper only)
    std::array<body::LimbSwivelFitReport, body::kLimbCount> allTakes;   // the modelOut fit's choices
};

// progress(text) is called before each run (may be empty).
CvResult runCrossValidation(const std::vector<CvTake>& takes, const CvSetup& setup, const NodeRegistry& registry,
                            const std::function<void(const QString&)>& progress);

QJsonObject crossValidationJson(const CvResult& result, const CvSetup& setup);

} // namespace kg::runs
