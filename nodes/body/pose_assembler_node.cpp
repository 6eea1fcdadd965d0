// body.pose: trunk segments, limbs and tool -> the Pose of body/skeleton.h.
//
// Rotations: waist, chest and head take their segment's; each limb's bones get
// body::setLimbPose (two_bone_ik.h: hinge = unit(upper x lower), rest hinge -x for
// elbows, +x for knees; a straight limb uses its segment's rest hinge). Wrists and
// ankles have no DOF of their own in the paper's model: they take the lower bone's
// rotation.
#include "body_nodes.h"

#include "body/body_value.h"
#include "body/two_bone_ik.h"
#include "nodes/node_helpers.h"

namespace kg::nodes {
namespace {

using body::Joint;
using body::idx;

class PoseAssemblerNode final : public Node {
public:
    void process(const FrameContext&, const PortIO& io) override
    {
        const Transform& waist = io.input<Transform>(0);
        const Transform& chest = io.input<Transform>(1);
        const Transform& tool = io.input<Transform>(2);
        const auto& b = io.input<body::BodyDimensions>(11);
        Pose& pose = io.output<Pose>(0);
        pose.jointCount = body::kJointCount;
        auto set = [&](Joint j, const Vec3& p, const Quat& q) { pose.joints[size_t(idx(j))] = Transform{p, q}; };
        set(Joint::Waist, waist.position, waist.rotation);
        set(Joint::Chest, chest.position, chest.rotation);
        set(Joint::Head, chest.apply(b.head_cs), chest.rotation);
        set(Joint::Tool, tool.position, tool.rotation);
        set(Joint::ToolTip, tool.apply(Vec3(0, b.toolLength, 0)), tool.rotation);
        for (int l = 0; l < body::kLimbCount; ++l) {
            const body::Limb limb = body::Limb(l);
            const Transform& seg = body::isArm(limb) ? chest : waist;
            body::setLimbPose(pose, limb, seg, seg.apply(b.limbRoot_local(limb)), io.input<Vec3>(3 + 2 * l),
                              io.input<Vec3>(4 + 2 * l));
        }
    }
};

} // namespace

NodeTypeInfo poseAssemblerNodeType()
{
    const TypeId T = typeId<Transform>(), V = typeId<Vec3>();
    NodeTypeInfo t;
    t.typeName = "body.pose";
    t.displayName = "Pose Assembler";
    t.category = "Body";
    t.description = "Trunk segments, elbows/wrists/knees/ankles and the tool -> the skeleton's Pose (world).";
    t.inputs = {port("waist", T), port("chest", T), port("tool", T),
                port("left_elbow", V), port("left_wrist", V), port("right_elbow", V), port("right_wrist", V),
                port("left_knee", V), port("left_ankle", V), port("right_knee", V), port("right_ankle", V),
                port("body", typeId<body::BodyDimensions>())};
    t.outputs = {port("pose", typeId<Pose>(), "Joint world transforms in body::Joint order.")};
    t.create = factory<PoseAssemblerNode>();
    return t;
}

} // namespace kg::nodes
