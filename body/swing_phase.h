// The golf swing-phase classifier (METHOD.md section 4, golf): backswing or
// downswing, decided from the tool tracker's acceleration in the tool's own frame.
//
// What it does, per update(tool_ws, dt):
//  1. The point P = tool_ws.apply((0, pointOffset, 0)) (a point on the shaft, e.g.
//     the clubhead at dims.toolLength) is kept for the last three samples.
//  2. Raw estimates at the middle sample of the three (so one sample late), by
//     finite differences that allow uneven intervals (exact for a quadratic path):
//       v = (P0 - P2) / (dt0 + dt1),  a = 2 ((P0 - P1) / dt0 - (P1 - P2) / dt1) / (dt0 + dt1)
//     expressed in the tool's LOCAL frame with the middle sample's rotation (the
//     club turns up to ~2000 deg/s, so the rotation must be that of the instant the
//     difference belongs to).
//  3. Low-pass filters, each a cascade of kPoles = 3 identical first-order sections
//     (critically damped: no overshoot, so a filtered value never crosses a
//     threshold the input does not reach), y += alpha (x - y) with
//     alpha = 1 - exp(-dt / tau) for the actual dt. The cutoff is the -3 dB frequency
//     of the continuous-time cascade: tau = sqrt(2^(1/3) - 1) / (2 pi cutoff).
//     Two of them:
//       fast (velocityCutoffHz, default 12 Hz) on the velocity: the timing signal;
//       smooth (smoothCutoffHz, default 5 Hz) on the acceleration and again on the
//       velocity: the direction and rest signals.
//     At 120 Hz the discrete cascades have their -3 dB points at 13.0 and 5.1 Hz.
//     Delay (exact lag of a ramp in steady state, including the one sample of
//     step 2): dt + 3 dt / (exp(dt / tau) - 1), i.e. 18.6 ms (fast) and 45.6 ms
//     (smooth) at 120 Hz; velocityDelay() and smoothDelay() return it for the last dt.
//  4. Decision (forward = the component along forwardAxis, the direction the point
//     travels in the downswing, in the tool frame):
//       backswing -> downswing when the smooth acceleration points forward by more
//         than enterAcceleration AND the fast velocity is forward faster than
//         enterVelocity, both holding for enterDwellMs. The paper's criterion is the
//         acceleration's direction; it turns forward already in the second half of
//         the backswing, when the club starts to slow down, so on its own it would
//         fire before the top. The velocity gate (ours) makes the switch follow the
//         instant the club starts back toward the target: the top of the backswing.
//       downswing -> backswing when the smooth velocity's magnitude (the point's
//         speed) stays below restSpeed for exitDwellMs, and not before
//         minDownswingMs in the downswing: the club at rest at the finish (or, at
//         the latest, at the next address).
//     Hysteresis: the two switches test different things (moving forward and
//     accelerating forward to enter, coming to rest to leave), each must hold for
//     its dwell time, and a downswing lasts at least minDownswingMs. The first
//     update starts in backswing (the golfer at address), as does reset(); the
//     filters start from rest.
// Measured on the synthetic drive (synthetic/, 120 Hz, tests/tst_swing_phase):
// switch 41-46 ms after the true top without noise; with tracker noise of 2 mm and
// 0.5 deg per axis 21-60 ms, never a spurious switch in 200 seeded takes, labels
// agreeing with the true phase on 97.6 % of frames or more.
// Units: metres, seconds (dt), m/s, m/s^2; times in ms where named.
// Thread: a plain value, copyable (carry it across plan swaps with its filters);
// update() never allocates, one thread at a time. Failure: a sample with dt <= 0 or
// non-finite values is skipped (state unchanged, skippedSamples() counts it).
#pragma once

#include "graph/value_types.h"

#include <array>
#include <cstdint>

namespace kg::body {

enum class SwingPhase : std::int32_t { Backswing = 0, Downswing = 1 };
const char* swingPhaseName(SwingPhase p);   // "backswing", "downswing"

struct SwingPhaseParams {
    double pointOffset = 1.0;                // m along tool +y
    Vec3 forwardAxis = Vec3(0.0, 0.0, 1.0);  // tool frame, normalised on use (+z: the face normal, golf_swing.h)
    double velocityCutoffHz = 12.0;          // -3 dB of the fast velocity's low-pass (timing)
    double smoothCutoffHz = 5.0;             // -3 dB of the acceleration's and slow velocity's low-pass
    double enterAcceleration = 35.0;         // m/s^2, forward
    double enterVelocity = 0.6;              // m/s, forward
    double enterDwellMs = 8.0;
    double restSpeed = 0.5;                  // m/s
    double exitDwellMs = 30.0;
    double minDownswingMs = 200.0;

    bool valid() const;                      // finite, positive where it must be, forwardAxis non-zero
};

class SwingPhaseClassifier {
public:
    static constexpr int kPoles = 3;

    // Invalid parameters are replaced by the defaults (params() tells which are used).
    explicit SwingPhaseClassifier(const SwingPhaseParams& params = {});

    void reset();                                        // backswing, no history
    SwingPhase update(const Transform& tool_ws, double dt);   // dt: s since the previous sample

    SwingPhase phase() const { return phase_; }
    bool primed() const { return samples_ >= 3; }        // estimates available
    Vec3 acceleration() const;                           // filtered, tool frame, m/s^2
    Vec3 velocity() const;                               // fast filtered, tool frame, m/s
    Vec3 smoothVelocity() const;                         // slow filtered, tool frame, m/s
    double forwardAcceleration() const { return acceleration().dot(forward_); }
    double forwardVelocity() const { return velocity().dot(forward_); }
    double timeInPhase() const { return inPhase_; }      // s
    double velocityDelay() const;                        // s, of velocity(), at the last dt
    double smoothDelay() const;                          // s, of acceleration() and smoothVelocity()
    std::uint64_t skippedSamples() const { return skipped_; }
    const SwingPhaseParams& params() const { return params_; }

private:
    using Stages = std::array<Vec3, kPoles>;
    static void filter(Stages& s, const Vec3& x, double alpha);
    double cascadeDelay(double tau) const;

    SwingPhaseParams params_;
    Vec3 forward_ = Vec3(0.0, 0.0, 1.0);
    double tauFast_ = 0.0, tauSlow_ = 0.0;               // s, per section
    // History: the point at the last three samples (0 newest) and the middle rotation.
    std::array<Vec3, 3> point_{};
    Quat middleRotation_ = Quat::Identity();
    Quat newestRotation_ = Quat::Identity();
    double dtNewest_ = 0.0, dtMiddle_ = 0.0;
    int samples_ = 0;                                    // 0..3
    Stages vel_{}, slowVel_{}, acc_{};
    SwingPhase phase_ = SwingPhase::Backswing;
    double inPhase_ = 0.0;                               // s in the current phase
    double enterHeld_ = -1.0, exitHeld_ = -1.0;          // s the condition has held; < 0: not holding
    std::uint64_t skipped_ = 0;
};

} // namespace kg::body
