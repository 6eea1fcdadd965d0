// body.two_bone_ik: one limb (elbow or knee) from its segment, its effector target
// and its UA. phi = UA + the body's calibration swivel for the limb + phi0 (an extra
// offset parameter, default 0), in degrees (swivel.h); the root is the body's limb root on the segment (or the root
// input, root_from = input, for evaluation against mocap roots). The last axis is
// kept as state, so a target passing through the root does not jump.
#include "body_nodes.h"

#include "body/body_value.h"
#include "body/swivel.h"
#include "body/two_bone_ik.h"
#include "graph/node_spec.h"
#include "root_from.h"

#include <cmath>
#include <numbers>

namespace kg::nodes {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct IkState {
    Vec3 axis = Vec3(0, -1, 0);
};

class TwoBoneIkNode final : public SpecNode<TwoBoneIkNode, IkState> {
public:
    struct In { enum { segment, target, ua, body, root }; };
    struct Out { enum { root, mid, end, reached, swivel }; };
    static NodeSpec<TwoBoneIkNode> spec();

    void process(const FrameContext&, const PortIO& io) override
    {
        const Transform& seg = io.input<Transform>(In::segment);
        const Vec3& target = io.input<Vec3>(In::target);
        const double ua = io.input<Scalar>(In::ua);
        const auto& b = io.input<body::BodyDimensions>(In::body);
        const Vec3& rootIn = io.input<Vec3>(In::root);
        const body::SwivelReference ref = body::swivelReference(limb_);
        body::TwoBoneIkJob job;
        job.root_ws = rootFrom_ == RootFrom::Input ? rootIn : seg.apply(b.limbRoot_ls(limb_));
        job.target_ws = target;
        job.upperLength = b.upperLength(limb_);
        job.lowerLength = b.lowerLength(limb_);
        job.primary_ws = seg.rotation * ref.primary_ls;
        job.fallback_ws = seg.rotation * ref.fallback_ls;
        job.sign = ref.sign;
        job.swivel = (std::isfinite(ua) ? ua * kDeg : 0.0) + b.calibrationSwivel[size_t(limb_)] * kDeg + phi0_;
        job.minInterior = minInterior_;
        job.previousAxis_ws = state_.axis;
        Vec3 mid, end, axis;
        bool reached = false;
        job.mid_ws = &mid;
        job.end_ws = &end;
        job.axis_ws = &axis;
        job.reached = &reached;
        if (!job.Run()) {
            reportProblem("invalid IK input (non-finite target or segment, or zero link length)");
            return;   // outputs keep the last frame's values
        }
        if (!std::isfinite(ua))
            reportProblem("UA input not finite; using the calibration swivel");
        else
            clearProblem();
        state_.axis = axis;
        io.output<Vec3>(Out::root) = job.root_ws;
        io.output<Vec3>(Out::mid) = mid;
        io.output<Vec3>(Out::end) = end;
        io.output<Scalar>(Out::reached) = reached ? 1.0 : 0.0;
        io.output<Scalar>(Out::swivel) = job.swivel / kDeg;
    }

private:
    bool configured(QString*) override
    {
        phi0_ = phi0Deg_ * kDeg;
        minInterior_ = minInteriorDeg_ * kDeg;
        return true;
    }

    body::Limb limb_ = body::Limb::LeftArm;
    RootFrom rootFrom_ = RootFrom::Segment;
    double phi0Deg_ = 0, minInteriorDeg_ = 20;
    double phi0_ = 0, minInterior_ = 0.35;   // radians
};

NodeSpec<TwoBoneIkNode> TwoBoneIkNode::spec()
{
    using N = TwoBoneIkNode;
    return NodeSpec<N>("body.two_bone_ik", "Two-Bone IK", "Body",
                       "Elbow or knee by the law of cosines; the limb plane from UA + phi0 (swivel.h). Never bends "
                       "backwards; an unreachable target is clamped and `reached` is 0.")
        .in<Transform>(In::segment, "segment", "Chest (arms) or waist (legs) segment.")
        .in<Vec3>(In::target, "target", "Effector target (hand on the grip, planted ankle), world metres.")
        .in<Scalar>(In::ua, "ua", "Swivel relative to calibration, degrees, outward positive.")
        .in<body::BodyDimensions>(In::body, "body")
        .in<Vec3>(In::root, "root", "Limb root, world metres: used with root_from = input (e.g. mocap truth).")
        .out<Vec3>(Out::root, "root")
        .out<Vec3>(Out::mid, "mid", "Elbow / knee.")
        .out<Vec3>(Out::end, "end", "Effector as placed.")
        .out<Scalar>(Out::reached, "reached", "1 or 0.")
        .out<Scalar>(Out::swivel, "swivel", "Absolute swivel phi, degrees.")
        .choice("limb", &N::limb_, body::limbNames(), body::Limb::LeftArm, "Which limb.")
        .scalar("ua", nullptr, 0.0, {-180, 180}, "deg", "UA while the input is not connected.")
        .scalar("phi0", &N::phi0Deg_, 0.0, {-180, 180}, "deg", "Added to the body's calibration swivel of the limb.")
        .scalar("min_interior", &N::minInteriorDeg_, 20.0, {0.0, 170.0}, "deg", "Tightest fold of the hinge.")
        .choice("root_from", &N::rootFrom_, kRootFrom, RootFrom::Segment,
                "Limb root from the segment and body offsets, or from the root input.");
}

} // namespace

NodeTypeInfo twoBoneIkNodeType() { return TwoBoneIkNode::spec().info(); }

} // namespace kg::nodes
