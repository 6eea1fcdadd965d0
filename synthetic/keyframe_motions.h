// The keyframed motions of the synthetic performer: the sword guards (chudan <->
// jodan, chudan <-> waki-gamae left and right) and the lower-body elements (squat,
// waist turn) of METHOD.md section 4, performed holding the sword in chudan.
//
// A KeyPose is a handful of trunk, grip and swivel parameters; a timeline moves from
// key to key with minimum-jerk easing (every parameter, so position, velocity and
// acceleration are continuous and zero at each key) and holds keys for a while.
// Angles in degrees, lengths in metres. Segment frames: +x the performer's left,
// +y up, +z forward; positive yaw turns the performer to the LEFT.
// Thread: plain values, const functions on any thread.
#pragma once

#include "body_drive.h"

#include <QString>

#include <vector>

namespace kg::synthetic {

struct KeyPose {
    double waistDrop = 0.0;        // m below the standing height
    double waistShiftZ = 0.0;      // m, forward
    double waistYaw = 0.0;         // deg, world heading of the pelvis
    double waistPitch = 0.0;       // deg, forward lean of the pelvis
    double chestYaw = 0.0;         // deg, twist of the chest relative to the pelvis
    double chestPitch = 0.0;       // deg, forward bend of the chest relative to the pelvis
    Vec3 grip_cs = Vec3::Zero();   // middle of the two grip points, chest frame
    double toolYaw = 0.0;          // deg, chest frame: heading of the blade
    double toolElevation = 35.0;   // deg above the chest's horizontal (90 = straight up)
    std::array<double, body::kLimbCount> swivel{};   // absolute phi per limb, deg
};

KeyPose lerp(const KeyPose& a, const KeyPose& b, double s);

// The guards and stances (sword held right hand forward; chudan is the calibration
// pose of every sword take).
KeyPose chudanKey();
KeyPose jodanKey();
KeyPose wakiKey(bool left);
KeyPose squatKey();
KeyPose waistTurnKey(bool left);

// Kendo stance: right foot forward, feet about a fist apart sideways.
Stance swordStance(const body::BodyDimensions& dims);
// Waist height at which the longer leg spans `ratio` of its reach (knees slightly
// bent, so the knee swivel is well defined), the pelvis level at x = z = 0.
double standingWaistHeight(const body::BodyDimensions& dims, const Stance& stance, double ratio);

BodyDrive driveOf(const KeyPose& key, const body::BodyDimensions& dims, const Vec3& waistBase);

class KeyframeTimeline {
public:
    explicit KeyframeTimeline(const KeyPose& start) : current_(start) {}
    void moveTo(const QString& motion, const QString& phase, double seconds, const KeyPose& to);
    void hold(const QString& motion, const QString& phase, double seconds);
    double duration() const { return steps_.empty() ? 0.0 : steps_.back().end; }
    const KeyPose& last() const { return current_; }

    // The pose at time t (clamped to the timeline) and the step's labels.
    KeyPose at(double t, QString* motion, QString* phase) const;

private:
    struct Step {
        QString motion, phase;
        double begin = 0.0, end = 0.0;
        KeyPose from, to;
    };
    KeyPose current_;
    std::vector<Step> steps_;
};

// Appends `repetitions` of one element, each from and back to chudan (squat and
// waist turn: from and back to standing in chudan).
void appendChudanJodan(KeyframeTimeline& tl, int repetitions);
void appendWaki(KeyframeTimeline& tl, bool left, int repetitions);
void appendSquats(KeyframeTimeline& tl, int repetitions);
void appendWaistTurns(KeyframeTimeline& tl, int repetitions);   // one repetition: left, then right

} // namespace kg::synthetic
