// The paper's pipeline as nodes (one file each). Each function returns one node
// type; the built-in library registers them. Control thread.
#pragma once

#include "graph/node.h"

namespace kg::nodes {

NodeTypeInfo performerNodeType();        // body.performer
NodeTypeInfo segmentNodeType();          // body.segment
NodeTypeInfo toolGripNodeType();         // body.tool_grip
NodeTypeInfo footLockNodeType();         // body.foot_lock
NodeTypeInfo twoBoneIkNodeType();        // body.two_bone_ik
NodeTypeInfo swivelMeasureNodeType();    // body.swivel_measure
NodeTypeInfo yawStateNodeType();         // body.yaw_state
NodeTypeInfo regressionSwivelNodeType(); // body.regression_swivel
NodeTypeInfo poseAssemblerNodeType();    // body.pose
NodeTypeInfo skeletonRenderNodeType();   // body.skeleton_render
NodeTypeInfo bvhWriterNodeType();        // body.bvh_writer
NodeTypeInfo regressionInputsNodeType(); // body.regression_inputs
NodeTypeInfo takeSourceNodeType();       // source.take (nodes/sources/)
NodeTypeInfo trackerSourceNodeType();    // source.tracker (nodes/sources/): live devices and recordings
NodeTypeInfo trackerSplitNodeType();     // tracker.split (nodes/sources/)
NodeTypeInfo poleSwivelNodeType();       // body.pole_swivel
NodeTypeInfo learnedSwivelNodeType();    // body.learned_swivel
NodeTypeInfo swingPhaseNodeType();       // body.swing_phase
NodeTypeInfo truthPoseNodeType();        // body.truth_pose

} // namespace kg::nodes
