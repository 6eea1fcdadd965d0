// body.swivel_measure: a limb's UA from a measured mid joint (an elbow or knee
// tracker, or mocap truth), with the same function the IK uses (swivel.h). Used to
// make fitting targets, for probes, and as the oracle baseline. The limb root is the
// body's root on the segment, or the root input (root_from = input), as in
// body.two_bone_ik: an oracle must measure about the axis its IK uses.
#include "body_nodes.h"

#include "body/body_value.h"
#include "body/swivel.h"
#include "graph/node_spec.h"
#include "root_from.h"

#include <cmath>
#include <numbers>

namespace kg::nodes {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class SwivelMeasureNode final : public SpecNode<SwivelMeasureNode> {
public:
    struct In { enum { segment, mid, end, body, root }; };
    struct Out { enum { ua, phi }; };
    static NodeSpec<SwivelMeasureNode> spec();

    void process(const FrameContext&, const PortIO& io) override
    {
        const Transform& seg = io.input<Transform>(In::segment);
        const auto& b = io.input<body::BodyDimensions>(In::body);
        const body::SwivelReference ref = body::swivelReference(limb_);
        const Vec3 root = rootFrom_ == RootFrom::Input ? io.input<Vec3>(In::root) : seg.apply(b.limbRoot_ls(limb_));
        const double phi = body::swivelAngle(root, io.input<Vec3>(In::mid), io.input<Vec3>(In::end),
                                             seg.rotation * ref.primary_ls, seg.rotation * ref.fallback_ls, ref.sign)
                         / kDeg;
        io.output<Scalar>(Out::ua) = std::remainder(phi - b.calibrationSwivel[size_t(limb_)] - phi0_, 360.0);
        io.output<Scalar>(Out::phi) = phi;
    }

private:
    body::Limb limb_ = body::Limb::LeftArm;
    double phi0_ = 0;
    RootFrom rootFrom_ = RootFrom::Segment;
};

NodeSpec<SwivelMeasureNode> SwivelMeasureNode::spec()
{
    using N = SwivelMeasureNode;
    return NodeSpec<N>("body.swivel_measure", "Measure Swivel", "Body",
                       "UA = phi - calibration swivel - phi0 of a limb whose mid joint is measured (elbow/knee tracker "
                       "or mocap).")
        .in<Transform>(In::segment, "segment", "Chest (arms) or waist (legs) segment.")
        .in<Vec3>(In::mid, "mid", "Measured elbow / knee, world metres.")
        .in<Vec3>(In::end, "end", "Effector (wrist / ankle), world metres.")
        .in<body::BodyDimensions>(In::body, "body")
        .in<Vec3>(In::root, "root", "Limb root, world metres: used with root_from = input (e.g. mocap truth).")
        .out<Scalar>(Out::ua, "ua", "Degrees, outward positive.")
        .out<Scalar>(Out::phi, "phi", "Absolute swivel, degrees.")
        .choice("limb", &N::limb_, body::limbNames(), body::Limb::LeftArm, "Which limb.")
        .scalar("phi0", &N::phi0_, 0.0, {-180, 180}, "deg", "Added to the body's calibration swivel of the limb.")
        .choice("root_from", &N::rootFrom_, kRootFrom, RootFrom::Segment,
                "Limb root from the segment and body offsets, or from the root input.");
}

} // namespace

NodeTypeInfo swivelMeasureNodeType() { return SwivelMeasureNode::spec().info(); }

} // namespace kg::nodes
