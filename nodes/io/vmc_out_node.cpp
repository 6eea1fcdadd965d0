// io.vmc_out: the reconstruction as a VMC protocol Performer (Virtual Motion Capture
// protocol, OSC over UDP), for VSeeFace, Warudo, Unity (EVMC4U), Unreal (VMC4UE),
// Blender (VMC4B) and any other Marionette. Facts and sources: docs/live-io.md.
//
// Per frame that passes max_rate, in this order (one bundle, or several of at most
// max_datagram bytes, or plain messages when bundle is off):
//   /VMC/Ext/OK   i i i i   loaded 1, calibration state 3 (calibrated), calibration
//                           mode 0 (normal), tracking 1 while the pose is finite and
//                           every linked tracker input is valid, else 0 (protocol 2.5 / 2.7)
//   /VMC/Ext/T    f         the frame's time, seconds
//   /VMC/Ext/Root/Pos s 7f  "root" at the origin, identity (the body's motion is in Hips)
//   /VMC/Ext/Bone/Pos s 7f  per bone of body/humanoid_bones.h (Unity HumanBodyBones
//                           names, local to the parent bone, Unity's frame: metres,
//                           quaternion x y z w), renamed or left out by bone_names
//   /VMC/Ext/Tra/Pos s 7f   "tool": the tool's frame (butt end, +y along the shaft to
//                           the tip); with trackers on, also "shoulder_tracker",
//                           "waist_tracker", "tool_tracker" (the raw trackers, while valid)
// A pose that is not finite sends OK (tracking 0) and T only.
//
// Threads: process() on the scheduler thread copies the frame into the stream's
// queue (OscStream: no allocation, lock or system call); the sender thread converts
// (humanoidFromPose), packs with liblo and sends. configure resolves the host on the
// compiling thread (graph/node.h); prepare starts the sender. A recompile that changes only max_rate
// keeps the running sender (adoptState). The stream's life: osc_output_node.h.
#include "osc_output_node.h"

#include "body/humanoid_bones.h"
#include "body/skeleton.h"
#include "body/unity_frame.h"
#include "graph/node_spec.h"

#include <algorithm>

namespace kg::nodes {
namespace {

// What the frame thread copies: the skeleton's joints only (not Pose's whole
// capacity), so the copy into the queue touches as few cache lines as it can.
struct VmcFrame {
    double time = 0;
    std::array<Transform, body::kJointCount> joints;
    int jointCount = 0;
    Pose pose() const
    {
        Pose p;
        p.jointCount = jointCount;
        std::copy(joints.begin(), joints.end(), p.joints.begin());
        return p;
    }
    std::array<TrackerSample, 3> trackers{};
    std::array<bool, 3> trackerLinked{};
    body::FootFrames feet;
    bool feetLinked = false;
};

struct VmcConfig {
    std::vector<std::string> boneNames;   // by HumanBone; empty = not sent
    bool trackers = false;
};

const char* const kTrackerSerials[3] = {"shoulder_tracker", "waist_tracker", "tool_tracker"};

void addTransform(net::OscFramePacker& p, const char* path, const char* name, const Transform& t_u)
{
    const float f[7] = {float(t_u.position.x()), float(t_u.position.y()), float(t_u.position.z()),
                        float(t_u.rotation.x()), float(t_u.rotation.y()), float(t_u.rotation.z()),
                        float(t_u.rotation.w())};
    p.addStringFloats(path, name, f, 7);
}

// Sender thread.
void encodeVmc(const VmcConfig& c, const VmcFrame& f, net::OscFramePacker& p)
{
    body::HumanoidPose h;
    const Pose pose = f.pose();
    const bool posed = body::humanoidFromPose(pose, f.feetLinked ? &f.feet : nullptr, &h);
    bool tracking = posed;
    for (int i = 0; i < 3; ++i)
        tracking = tracking && (!f.trackerLinked[size_t(i)] || f.trackers[size_t(i)].valid);
    const std::int32_t ok[4] = {1, 3, 0, tracking ? 1 : 0};
    p.addInts("/VMC/Ext/OK", ok, 4);
    const float t = float(f.time);
    p.addFloats("/VMC/Ext/T", &t, 1);
    if (!posed)
        return;
    addTransform(p, "/VMC/Ext/Root/Pos", "root", Transform{});
    for (int b = 0; b < body::kHumanBoneCount; ++b)
        if (!c.boneNames[size_t(b)].empty())
            addTransform(p, "/VMC/Ext/Bone/Pos", c.boneNames[size_t(b)].c_str(), h.local_u[size_t(b)]);
    addTransform(p, "/VMC/Ext/Tra/Pos", "tool", body::toUnity(pose.joints[size_t(body::idx(body::Joint::Tool))]));
    if (c.trackers)
        for (int i = 0; i < 3; ++i)
            if (f.trackers[size_t(i)].valid && f.trackers[size_t(i)].pose.position.allFinite()
                && f.trackers[size_t(i)].pose.rotation.coeffs().allFinite())
                addTransform(p, "/VMC/Ext/Tra/Pos", kTrackerSerials[i], body::toUnity(f.trackers[size_t(i)].pose));
}

class VmcOutNode final : public OscOutputNode<VmcOutNode, VmcFrame> {
public:
    struct In { enum { pose, shoulder, waist, tool, leftFoot, rightFoot }; };
    struct Out { enum { frames, dropped }; };
    static NodeSpec<VmcOutNode> spec();

    void process(const FrameContext& f, const PortIO& io) override
    {
        send(f, io, Out::frames, Out::dropped, [&](VmcFrame& out) {
            out.time = f.time;
            const Pose& pose = io.input<Pose>(In::pose);
            out.jointCount = std::min<int>(pose.jointCount, body::kJointCount);
            std::copy(pose.joints.begin(), pose.joints.begin() + body::kJointCount, out.joints.begin());
            for (int i = 0; i < 3; ++i) {
                out.trackers[size_t(i)] = io.input<TrackerSample>(In::shoulder + i);
                out.trackerLinked[size_t(i)] = io.inputLinked(In::shoulder + i);
            }
            out.feet.left_ws = io.input<Transform>(In::leftFoot);
            out.feet.right_ws = io.input<Transform>(In::rightFoot);
            out.feetLinked = io.inputLinked(In::leftFoot) && io.inputLinked(In::rightFoot);
        });
    }

private:
    friend class OscOutputNode<VmcOutNode, VmcFrame>;
    OscStream<VmcFrame>::EncodeFrame encoder() const override
    {
        return [config = config_](const VmcFrame& f, net::OscFramePacker& p) { encodeVmc(*config, f, p); };
    }
    QString typeLabel() const override { return QStringLiteral("io.vmc_out"); }

    bool configured(QString* error) override
    {
        auto config = std::make_shared<VmcConfig>();
        for (int b = 0; b < body::kHumanBoneCount; ++b)
            config->boneNames.push_back(body::humanBoneName(body::HumanBone(b)));
        QString why;
        if (!applyNameMap(
                boneNames_,
                [](const QString& n) {
                    body::HumanBone b;
                    return body::humanBoneFromName(n, &b) ? int(b) : -1;
                },
                &config->boneNames, &why)) {
            *error = QStringLiteral("bone_names: %1 (the bones: Hips, Spine, Chest, Head, Left/Right UpperArm, LowerArm, "
                                    "Hand, UpperLeg, LowerLeg, Foot)")
                         .arg(why);
            return false;
        }
        config->trackers = trackers_;
        config_ = config;
        return configureStream(QStringLiteral("%1|%2").arg(boneNames_).arg(trackers_), error);
    }

    QString boneNames_;
    bool trackers_ = false;
    std::shared_ptr<const VmcConfig> config_;
};

NodeSpec<VmcOutNode> VmcOutNode::spec()
{
    using N = VmcOutNode;
    NodeSpec<N> s("io.vmc_out", "VMC Out", "IO",
                  "Streams the body as a VMC protocol Performer (OSC over UDP: VSeeFace, Warudo, Unity EVMC4U, "
                  "Unreal VMC4UE, Blender VMC4B): Unity HumanBodyBones local to their parents, Unity's frame.");
    s.in<Pose>(In::pose, "pose", "The pose to send, world metres (body.pose).")
        .in<TrackerSample>(In::shoulder, "shoulder_tracker",
                           "The shoulder tracker (optional): while linked, its validity is part of the tracking state.")
        .in<TrackerSample>(In::waist, "waist_tracker", "The waist tracker (optional).")
        .in<TrackerSample>(In::tool, "tool_tracker", "The tool tracker (optional).")
        .in<Transform>(In::leftFoot, "left_foot_frame",
                       "Optional (body.foot_lock's): with both foot frames linked, the Foot bones take their rotations.")
        .in<Transform>(In::rightFoot, "right_foot_frame", "Optional: the right foot frame.")
        .out<Scalar>(Out::frames, "frames", "Frames handed to the sender in this run.")
        .out<Scalar>(Out::dropped, "dropped", "Frames dropped because the sender thread fell behind.");
    return streamParams(s, 39539, "The receiver (Marionette): a name or an IP address.",
                        "The receiver's UDP port (VMC's Marionette default: 39539).")
        .string("bone_names", &N::boneNames_, QString(),
                "Rename or leave out bones: 'Head=-,Chest=UpperChest' (HumanBodyBones names; '-' leaves a bone out).")
        .boolean("trackers", &N::trackers_, false,
                 "Also send the three trackers as /VMC/Ext/Tra/Pos shoulder_tracker, waist_tracker, tool_tracker.");
}

} // namespace

NodeTypeInfo vmcOutNodeType() { return VmcOutNode::spec().info(); }

} // namespace kg::nodes
