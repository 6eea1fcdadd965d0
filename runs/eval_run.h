// The evaluation behind `kinegraph-cli eval`: a pipeline graph run on a virtual
// capture (capture/virtual_capture.h) and compared with its truth
// (capture/eval_metrics.h).
//
// Steps: write the capture's take (CSV) and body dimensions (JSON) into a temporary
// folder; load the graph; point its one source.take `file` (start 0, no loop) and
// its one body.performer `file` at them; rewire (below); apply `sets`; tap the Pose
// output of body.pose (the one named `poseNode`, or the only one) and the `swivel`
// output of the one body.two_bone_ik node per limb (its `limb` parameter); run
// offline at the take's rate for its length; compare.
//
// Rewiring, added nodes named eval_*:
//   effectors mocap: each IK node's target = the true wrist / ankle (a tracker.split
//     of the take's left_wrist, ...), root_from = input with root = the true shoulder
//     / hip joint (tracker.split of left_shoulder, ...): only the swivel is tested.
//   effectors pipeline: the graph's own targets and roots.
//   baseline none: the graph's own UA inputs.
//   baseline constant: the IK ua inputs disconnected and ua = 0 (the calibration
//     swivel held).
//   baseline oracle: ua from a body.swivel_measure per limb fed by the IK's segment,
//     the take's elbow / knee tracker (mid), the true wrist / ankle (end), the
//     performer's body and, when the IK's root comes from its input, the same root.
//   baseline heuristic: ua from one body.pole_swivel (nodes/body/pole_swivel_node.cpp)
//     fed by the IKs' segments, targets and roots.
//   estimatorType (before the baseline): the one node driving every IK's ua (the
//     graph's swivel estimator) is replaced by a node of this type under the same
//     name (GraphDocument::replaceNode: every wire kept), then estimatorParams set.
//     With mocap effectors the estimator is fed what the IKs get: its hand and foot
//     inputs the IKs' targets, its root inputs the IKs' roots (root_from = input),
//     as for the heuristic.
//   trackers (first of all): when not empty, the pipeline sees only these trackers
//     of source.take: every wire from another of its tracker ports is cut (the eval_*
//     nodes added afterwards still read the truth). E.g. shoulder, waist, tool for the
//     paper's set-up; plus left_ankle, right_ankle for foot sensors.
//   collectSwivelInputs: the run also returns, per frame, what the swivel estimator
//     read (EvalRun::swivelInputs: its segment, effector, root and foot-frame inputs
//     as they were driven; unconnected ones default) and each limb's true UA about the
//     IK's own axis (EvalRun::measuredUa: body.swivel_measure on the take's elbow /
//     knee, the IK's segment, target and root), for training estimators
//     (runs/eval_cv.h).
// The IK's phi0 and other parameters are left as the graph sets them (`sets` may
// change them, e.g. "ik_left_arm.phi0=10" for a known offset).
//
// Swivel error: the IK's `swivel` output is about its own root -> target axis; with
// pipeline effectors that axis is not the truth's, so the comparison then mixes the
// swivel error with the effector error (the positions are the measure that counts).
//
// The evaluated graph is a variant built from the user's graph (eval_* nodes, the
// rewiring above): nothing of it lives on the user's nodes as a hidden mode, and
// EvalSetup::variantPath (`eval --write-graph`) saves it as a graph of its own.
//
// Errors (unreadable graph, missing or ambiguous nodes, a graph that does not
// compile, no two-handed frame with frames = two-handed) throw RunError with one
// line naming the culprit. Control (main) thread.
#pragma once

#include "capture/eval_metrics.h"
#include "capture/virtual_capture.h"
#include "body/swivel_features.h"

#include <QString>
#include <QStringList>
#include <QVariantMap>

namespace kg {
class NodeRegistry;
}

namespace kg::runs {

enum class Baseline { None, Constant, Heuristic, Oracle };
enum class Effectors { Mocap, Pipeline };

const char* baselineName(Baseline b);
const char* effectorsName(Effectors e);

struct EvalSetup {
    QString graphPath;
    Baseline baseline = Baseline::None;
    Effectors effectors = Effectors::Mocap;
    bool allFrames = false;          // false: the two-handed frames only
    QString poseNode;                // empty: the graph's only body.pose
    QStringList sets;                // NODE.PARAM=VALUE, applied after the rewiring
    // When set: the graph as evaluated (the user's graph rewired for the baseline and
    // effectors) is also saved there, with the take and body beside it
    // (NAME.take.csv, NAME.body.json) and every other relative file parameter made
    // absolute, so the editor can open it and `kinegraph-cli run` runs it.
    QString variantPath;
    QString estimatorType;           // empty: the graph's own estimator
    QVariantMap estimatorParams;     // set on the (replaced) estimator
    QStringList trackers;            // empty: the pipeline sees every tracker of the take
    bool collectSwivelInputs = false;
};

struct EvalRun {
    capture::EvalMetrics metrics;
    std::vector<Pose> poses;                                        // per take frame
    std::array<std::vector<double>, body::kLimbCount> swivelDeg;    // IK absolute swivel per frame
    QStringList problems;                                           // "node: problem" after the run
    std::vector<body::SwivelInputs> swivelInputs;                   // collectSwivelInputs only
    std::array<std::vector<double>, body::kLimbCount> measuredUa;   // collectSwivelInputs only
};

EvalRun runEvaluation(const capture::VirtualCapture& capture, const EvalSetup& setup, const NodeRegistry& registry);

} // namespace kg::runs
