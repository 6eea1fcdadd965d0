// The checks a virtual capture passes before anyone writes or runs it (convert's
// take and body files, eval's in-memory take): what a broken mocap file would
// otherwise turn into inf, NaN or zero-length limbs that surface later as a
// symptom ("no two-handed frame", a body file that does not read back).
//
// Each problem names the CAUSE in the mocap clip: its file, and the mocap joints
// (as the rig binds them) whose distance makes the dimension, e.g.
// "x.bvh: the left forearm is 0 m long in the take (median distance of mocap joints
// 'CC_Base_L_Forearm' and 'CC_Base_L_Hand'; rig iclone-cc-bvh): no limb can be
// fitted". Thread: pure function; any thread.
#pragma once

#include "virtual_capture.h"

namespace kg::capture {

// Shortest limb segment and half shoulder / hip width accepted, metres.
inline constexpr double kMinSegmentM = 0.01;

// Empty when `c` (made from `clip` with `binding`) is fit to write and run: every
// dimension finite, limb segments and the shoulder and hip half widths at least
// kMinSegmentM, the take keeping take::takeProblem's rules (finite poses, its rate
// in range). Else one line, starting with the clip's file.
QString virtualCaptureProblem(const VirtualCapture& c, const mocap::MotionClip& clip, const mocap::RigBinding& binding);

} // namespace kg::capture
