// What a viewer draws for one graph frame: the reconstructed pose, the mocap truth
// beside it (the "ghost", when the source is mocap), the three trackers, planted
// feet, the IK targets a limb could not reach, and the states the HUD names.
// Published by body.skeleton_render on a pose channel (pose_channel.h), one per frame.
//
// Units and frames: world metres, y up (the skeleton's world of body/skeleton.h);
// poses in body::Joint order. Fixed size, no allocation: it is copied through a
// triple buffer on the real-time thread (about 4 KB).
#pragma once

#include "graph/value_types.h"

#include <array>
#include <cstdint>

namespace kg::nodes {

struct ViewFrame {
    enum Tracker { Shoulder = 0, Waist, Tool, kTrackerCount };
    enum Foot { LeftFoot = 0, RightFoot, kFootCount };
    static constexpr int kLimbCount = 4;   // body::Limb order: left arm, right arm, left leg, right leg

    Pose pose;                                        // jointCount 0: nothing to draw
    Pose ghost;                                       // jointCount 0: no truth for this frame
    std::array<Transform, kTrackerCount> trackers{};  // the device poses, world
    std::array<bool, kTrackerCount> trackerValid{};
    std::array<bool, kFootCount> planted{};
    std::array<Vec3, kLimbCount> targets{};           // effector targets (hands on the grip, planted ankles)
    std::array<bool, kLimbCount> reached{true, true, true, true};
    State upperState;                                 // label empty: not wired
    State lowerState;
    State phase;                                      // golf's backswing / downswing
    std::int64_t frame = 0;                           // graph frame and time of the run
    double time = 0.0;                                // seconds
    double rate = 0.0;                                // Hz, the graph's (frameAt(time, rate): the take's frame)
};

} // namespace kg::nodes
