// The bounds every recording reader (takes, BVH, ASF, AMC) holds its numbers to,
// declared once so the formats agree: a mocap file that reads is converted into a
// take that reads. A value outside them is refused with the file, the line and the
// value (docs/architecture.md, "Input validation"); NaN and inf never read.
// Thread: constants.
#pragma once

namespace kg::io {

// Frame rate of a recording, Hz: a take's `# rate`; a BVH Frame Time is its inverse
// (1e-5 .. 10 s).
inline constexpr double kMinRateHz = 0.1;
inline constexpr double kMaxRateHz = 1e5;
inline constexpr double kMinFrameTimeS = 1.0 / kMaxRateHz;
inline constexpr double kMaxFrameTimeS = 1.0 / kMinRateHz;

// Take times, seconds: |t| <= this (115 days).
inline constexpr double kMaxAbsTimeS = 1e7;
// Take times increase from frame to frame by more than 0 and at most this (a longer
// gap is refused with its line: a take is one stretch of frames at its rate).
inline constexpr double kMaxTakeGapS = 5.0;
// Take tracker positions, metres: each coordinate |x| <= this (10 km).
inline constexpr double kMaxAbsPositionM = 1e4;
// Take quaternions: | |q| - 1 | <= this is accepted and normalised; more is refused.
inline constexpr double kUnitQuatTolerance = 1e-3;

// Mocap files, in FILE units (no unit is known when they are read): each coordinate
// of an OFFSET, a root position, a position channel and an ASF direction, and an ASF
// bone length, |x| <= this (100 m in millimetres).
inline constexpr double kMaxAbsFileLength = 1e5;
// Mocap angles, degrees (radian files are checked after conversion): rotation
// channels, ASF axis and root orientation, |a| <= this (about 280 turns).
inline constexpr double kMaxAbsAngleDeg = 1e5;
// An ASF direction shorter than this has no direction (0 0 0).
inline constexpr double kMinDirectionLength = 1e-6;

} // namespace kg::io
