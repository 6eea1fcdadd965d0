// Virtual capture: the paper's three trackers (and evaluation trackers on the
// joints), the body dimensions and the ground truth, made from a mocap clip.
//
// Per frame, from the clip's body joints (rig_binding.h; world, metres, y up):
//
//   Waist segment (the pelvis frame of body/skeleton.h: +x left, +y up, +z forward)
//     origin = (left_hip + right_hip) / 2
//     x = unit(left_hip - right_hip)
//     up0 = unit(spine_low - pelvis), or unit(chest - pelvis) when spine_low is
//           within 5 cm of the pelvis (a lumbar joint too close to give a direction)
//     z = unit(x × up0),  y = z × x
//   Chest segment (the shoulder segment)
//     origin = (left_shoulder + right_shoulder) / 2
//     x = unit(left_shoulder - right_shoulder)
//     up0 = unit(head - origin)
//     z = unit(x × up0),  y = z × x
//   Trackers on the back (body.segment computes segment = tracker * offset):
//     shoulder = chest * dims.shoulderTrackerToChest.inverse()
//     waist    = waist * dims.waistTrackerToWaist.inverse()
//   Tool, from the two hands (left hand nearer the butt, as in sword, bat and golf
//   grips; the tool frame of skeleton.h: origin at the butt, +y along the shaft):
//     y = unit(right_wrist - left_wrist)
//     origin = left_wrist - grip[0] * y
//     z = the chest's +z projected orthogonal to y, normalised (the chest's -y when
//         the shaft runs along the chest's forward axis), x = y × z
//   Joint trackers (evaluation and fitting): left_elbow, right_elbow, left_knee,
//   right_knee, left_wrist, right_wrist, left_ankle, right_ankle, left_shoulder,
//   right_shoulder, left_hip, right_hip: position = the mocap joint; rotation = the
//   mocap joint's world rotation (rig-dependent, see rig_binding.h).
//   With options.shoeSensor (a sensor on each shoe, as a real foot tracker is worn):
//   two more trackers after those, left_shoe / right_shoe, at ankle + F * mount,
//   rotation F, the foot frame: +z = unit(toe - ankle) (pitched with the foot), +y
//   the world up made orthogonal to it, +x = y x z; mount = options.shoeSensor for
//   the left foot (x outward, y up, z forward, metres), x mirrored for the right.
//   The joint trackers stay on the joints: they are the truth eval measures by
//   (eval feeds the shoe trackers to the graph's body.foot_lock sensor inputs).
//
// Truth: one kg::Pose per take frame in body::Joint order, using the SAME waist,
// chest and tool frames as the trackers (so an oracle fed by the trackers is exact):
//   waist, chest, tool: the segments above; head = the mocap head with the chest's
//   rotation; tool_tip = tool * (0, toolLength, 0); shoulders, elbows, wrists, hips,
//   knees, ankles = the mocap joints, with the bone rotations of body.pose
//   (body::boneRotation with hinge unit(upper × lower); rest hinge -x for arms, +x
//   for legs; the segment's rest hinge for a straight limb).
//
// Dimensions (body::BodyDimensions), over the frames of the take:
//   upperArm, forearm, thigh, shank: per side, the median of the mocap distances
//   leftShoulder_cs = (median |left_shoulder - right_shoulder| / 2, 0, 0)
//   leftHip_ps      = (median |left_hip - right_hip| / 2, 0, 0)
//   head_cs  = per-component median of the head in the chest frame
//   chest_ps = per-component median of the chest origin in the waist frame
//   grip = {g, g + median wrist distance over the two-handed frames} with
//          g = options.gripLeft (0.05 m; all frames when none is two-handed)
//   toolLength = options.toolLength (the default body's)
//   ankleHeight = median over frames of the lower ankle's height above the file's
//          ground plane y = 0 (where body.foot_lock's floor_y puts the floor by
//          default); the lowest toe of the take is reported as lowestToeY
//   shoulder/waist tracker offsets: the defaults
//   calibrationSwivel[limb] = body::swivelAngle(truth[calibrationFrame], limb), degrees
//   stanceOffset[side] = the true ankle at the calibration frame minus the point at
//          ankleHeight below the model's hip (waist.apply(limbRoot_ls)), in the
//          waist's heading frame (its YXZ yaw): where body.foot_lock plants it
//
// Two-handed: |left_wrist - right_wrist| < options.twoHandedThreshold (0.25 m).
// Calibration frame: options.calibrationFrame (a clip frame inside the range), or
// the first two-handed frame, or the range's first frame when none is.
//
// Frames: clip frames options.firstFrame .. options.lastFrame (inclusive; -1 = the
// clip's last); take frame i is clip frame firstFrame + i, at time i * frameTime.
// Thread: pure function of its inputs; any thread.
#pragma once

#include "body/skeleton.h"
#include "mocap/motion_clip.h"
#include "mocap/rig_binding.h"
#include "take/take.h"

#include <QString>

#include <optional>

#include <vector>

namespace kg::capture {

struct VirtualOptions {
    double twoHandedThreshold = 0.25;                // m: wrists closer than this hold the tool
    int calibrationFrame = -1;                       // clip frame; -1 = first two-handed frame
    int firstFrame = 0;                              // clip frames, inclusive
    int lastFrame = -1;                              // -1 = the clip's last frame
    double gripLeft = 0.05;                          // m, left hand from the tool's butt
    double toolLength = body::BodyDimensions{}.toolLength;
    std::optional<Vec3> shoeSensor;                  // ankle trackers on the shoes (above)
};

struct VirtualCapture {
    take::Take take;                                 // 15 trackers, rate 1 / frameTime
    std::vector<Pose> truth;                         // per take frame, body::Joint order
    std::vector<bool> twoHanded;                     // per take frame
    int twoHandedCount = 0;
    body::BodyDimensions dims;
    int calibrationFrame = 0;                        // take frame
    int firstFrame = 0;                              // clip frame of take frame 0
    double frameTime = 0.0;                          // seconds
    double lowestToeY = 0.0;                         // m, the lowest toe (ball of the foot) of the take
    QString rig;                                     // the binding's rig name

    int frameCount() const { return int(truth.size()); }
};

// The tracker names, in the take's column order: shoulder, waist, tool, then the
// joint trackers of the list above.
const QStringList& virtualTrackerNames();

// false with *error (naming the clip and the offending option) for an empty clip,
// a frame range outside the clip, a calibration frame outside the range or a
// non-positive threshold / grip / tool length; (naming the clip and its mocap
// joints) for a capture that fails capture_check.h: a limb shorter than 1 cm,
// dimensions or tracker poses that are not finite; and for body dimensions outside
// body/body_bounds.h ("CLIP: body dimensions measured from the skeleton:
// $.thigh[0]: 0.02 m is outside the range 0.05 to 1.5 m"). A zero or absurd bone is
// named where it is measured, never found later as a missing two-handed frame.
bool makeVirtualCapture(const mocap::MotionClip& clip, const mocap::RigBinding& binding,
                        const VirtualOptions& options, VirtualCapture* out, QString* error);

} // namespace kg::capture
