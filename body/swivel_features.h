// Body-relative inputs of the learned swivel estimator (body.learned_swivel and its
// trainer, body/swivel_model_fit.h): one extractor, so the node and the fit see the
// same numbers. Per limb, kSwivelFeatureCount values:
//
// Arms (root segment: the chest; "outward" = +x for the left arm, -x for the right):
//   0 cue_hanging      UA of the hanging-elbow pole (world down + 0.3 x chest
//                      outward, the rule of body.pole_swivel), degrees, minus its value
//                      on the first frame (calibrated)
//   1 cue_hanging_abs  the same pole's swivel minus the body's calibration swivel
//                      (absolute: what body.pole_swivel outputs)
//   2-4 hand_x/y/z     hand - shoulder in the chest frame (x outward), / arm length
//   5-7 tool_x/y/z     the tool's shaft (+y) in the chest frame (x outward)
//   8 chest_yaw        chest yaw relative to the waist, degrees, positive turning outward
//   9 chest_pitch      asin(chest forward . up), degrees
//   10 chest_roll      asin(chest outward . up), degrees
//   11 waist_height    pelvis height minus its first-frame value, metres
// Legs (root segment: the waist):
//   0 cue_foot         UA of the foot pole (the foot's forward axis), degrees, minus its
//                      first-frame value; the foot's forward axis is the foot frame's +z
//                      (foot_lock's frames, a foot sensor's orientation) when given,
//                      else the remembered heading (below)
//   1 cue_pelvis       UA of the pelvis pole (the waist's forward axis made horizontal),
//                      minus its first-frame value
//   2 cue_foot_abs, 3 cue_pelvis_abs: the same poles' swivel minus the body's
//                      calibration swivel (absolute; their mean is body.pole_swivel's knee)
//   4-6 ankle_x/y/z    ankle - hip in the pelvis heading frame (yaw only; x outward),
//                      / leg length
//   7 pelvis_height    pelvis height minus its first-frame value, metres
//   8 foot_yaw         foot heading relative to the pelvis heading, degrees, positive outward
//   9 chest_yaw        chest yaw relative to the waist, degrees, positive toward this side
//   10 pelvis_pitch, 11 pelvis_roll (outward up), degrees
// Calibrated cues count from the first frame. A limb nearly straight there (swivel
// radius under kMinCalibrationRadius, body::limbRadius: a T-pose) has no swivel to
// calibrate on -- 1 cm at the knee would be 20 degrees -- so its calibrated cues
// count from the body's calibration swivel instead, as the absolute ones do.
// The first call after reset() is the calibration frame (the run starts in the
// calibration pose, as body.regression_inputs assumes). A cue whose pole runs along
// the limb axis holds its last value (0 until it is first defined, which is its zero).
//
// Remembered foot heading (no foot frames): the pelvis heading on the first frame;
// while the ankle target moves faster than 0.25 m/s it turns toward the pelvis
// heading with a 0.1 s time constant (body.pole_swivel's defaults).
//
// Thread: one extractor per node (scheduler thread) or per training run; no
// allocation, no locks. Units: metres, degrees, seconds.
#pragma once

#include "skeleton.h"

#include <array>

namespace kg::body {

inline constexpr int kSwivelFeatureCount = 12;
inline constexpr double kMinCalibrationRadius = 0.03;   // metres
using SwivelFeatures = std::array<double, kSwivelFeatureCount>;

// The feature's short name ("cue_hanging", "hand_x", ...), for reports and model files.
const char* swivelFeatureName(bool arm, int k);

struct SwivelInputs {
    Transform chest, waist, tool;            // segments, world
    std::array<Vec3, kLimbCount> root{};     // limb roots, world (shoulders, hips)
    std::array<Vec3, kLimbCount> end{};      // effector targets (hands, ankles)
    std::array<Transform, 2> foot{};         // foot frames (left, right), read when footFrames
    bool footFrames = false;
    double dt = 0.0;                         // seconds since the last frame (0 on the first)
};

// v with its vertical part removed, unit; `fallback` when v is (nearly) vertical.
Vec3 horizontalUnit(const Vec3& v, const Vec3& fallback);

// The remembered heading of a foot no tracker sees (horizontal, unit): while its
// ankle target moves faster than stepSpeed (m/s; ankleStep metres this frame of dt
// seconds) it turns toward `toward` with time constant followTime (s; 0: at once);
// otherwise it is kept. body.pole_swivel's memory mode and this extractor both use it.
Vec3 followFootHeading(const Vec3& heading, const Vec3& toward, double ankleStep, double dt, double stepSpeed,
                       double followTime);

class SwivelFeatureExtractor {
public:
    void reset() { calibrated_ = false; }
    void compute(const SwivelInputs& in, const BodyDimensions& body, std::array<SwivelFeatures, kLimbCount>* out);

private:
    bool calibrated_ = false;
    std::array<double, kLimbCount> cueZero_{}, cueLast_{}, absLast_{};   // arms: hanging; legs: foot pole
    std::array<double, 2> pelvisZero_{}, pelvisLast_{}, pelvisAbsLast_{};
    std::array<bool, kLimbCount> cueSet_{};                  // the cue's zero is captured
    std::array<bool, 2> pelvisSet_{};
    std::array<Vec3, 2> heading_{Vec3::UnitZ(), Vec3::UnitZ()}, lastAnkle_{};
    double heightZero_ = 0.0;
};

} // namespace kg::body
