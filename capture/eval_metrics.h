// Accuracy of reconstructed Poses against a virtual capture's truth.
//
// Joints evaluated: left/right elbow, wrist (hand), knee, ankle (foot), in the
// order of evaluatedJoints(). Over the frames `used` marks (same length as the
// poses):
//   position error e_i = |p_i - t_i|, reported in cm: mean, p95 (nearest rank:
//       the ceil(0.95 n)-th smallest) and max;
//   swivel error (elbows and knees only): mean over frames of |phi_i - phi*_i|
//       wrapped to [0, 180] degrees, phi_i the reconstructing IK's absolute swivel
//       (its `swivel` output), phi*_i = body::swivelAngle(truth_i, limb); NaN when
//       no swivel series is given for the limb;
//   jitter: RMS over frames of the second difference |p_{i+1} - 2 p_i + p_{i-1}|
//       (mm per frame^2) minus the same for the truth, over the frames i whose
//       neighbours i-1 and i+1 are used too: the jitter the reconstruction adds
//       (negative: smoother than the truth). NaN when no such frame exists.
// Thread: pure functions; any thread.
#pragma once

#include "body/skeleton.h"

#include <array>
#include <vector>

namespace kg::capture {

inline constexpr int kEvalJointCount = 8;

struct EvalJoint {
    body::Joint joint;
    body::Limb limb;
    bool swivel;        // elbows and knees
};
const std::array<EvalJoint, kEvalJointCount>& evaluatedJoints();

struct JointMetrics {
    double meanCm = 0, p95Cm = 0, maxCm = 0;
    double swivelDeg = 0;    // NaN for wrists and ankles, or without a swivel series
    double jitterMm = 0;
};

struct EvalMetrics {
    int frames = 0;          // frames used
    std::array<JointMetrics, kEvalJointCount> joints{};
};

// ikSwivelDeg[limb]: the IK's absolute swivel per frame (degrees), or empty.
// Preconditions: poses, truth and used have one entry per frame; each non-empty
// ikSwivelDeg series too.
EvalMetrics evaluatePoses(const std::vector<Pose>& poses, const std::vector<Pose>& truth,
                          const std::array<std::vector<double>, body::kLimbCount>& ikSwivelDeg,
                          const std::vector<bool>& used);

} // namespace kg::capture
