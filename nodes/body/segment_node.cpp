// body.segment: tracker -> body segment. segment_ws = alignment * tracker * offset,
// with offset the body's tracker -> rotation-centre transform (shoulder, waist) or
// identity (tool). alignment maps the device's frame to the world (y up). An invalid
// or non-finite sample holds the last good segment and flags the problem.
#include "body_nodes.h"

#include "body/body_value.h"
#include "body/euler.h"
#include "graph/node_spec.h"

#include <numbers>

namespace kg::nodes {
namespace {

enum class Kind { Shoulder, Waist, Tool };
constexpr EnumName<Kind> kKinds[] = {{Kind::Shoulder, "shoulder"}, {Kind::Waist, "waist"}, {Kind::Tool, "tool"}};

struct SegmentState {
    Transform last;
    bool haveLast = false;
};

class SegmentNode final : public SpecNode<SegmentNode, SegmentState> {
public:
    struct In { enum { tracker, body }; };
    struct Out { enum { segment, valid }; };
    static NodeSpec<SegmentNode> spec();

    void process(const FrameContext&, const PortIO& io) override
    {
        const TrackerSample& s = io.input<TrackerSample>(In::tracker);
        const auto& body = io.input<body::BodyDimensions>(In::body);
        const bool finite = s.pose.position.allFinite() && s.pose.rotation.coeffs().allFinite();
        if (s.valid && finite) {
            const Transform offset = kind_ == Kind::Shoulder ? body.shoulderTrackerToChest
                                   : kind_ == Kind::Waist    ? body.waistTrackerToWaist
                                                             : Transform{};
            state_.last = alignment_ * s.pose * offset;
            state_.haveLast = true;
            clearProblem();
        } else {
            reportProblem(finite ? "tracker sample invalid; holding the last pose"
                                 : "tracker sample not finite; holding the last pose");
        }
        io.output<Transform>(Out::segment) = state_.last;
        io.output<Scalar>(Out::valid) = (s.valid && finite) ? 1.0 : 0.0;
    }

private:
    bool configured(QString*) override
    {
        const Vec3 deg = alignmentRotationDeg_ * (std::numbers::pi / 180.0);
        alignment_ = Transform{alignmentPosition_, body::quatFromEulerYXZ({deg.x(), deg.y(), deg.z()})};
        return true;
    }

    Kind kind_ = Kind::Shoulder;
    Vec3 alignmentRotationDeg_ = Vec3::Zero(), alignmentPosition_ = Vec3::Zero();
    Transform alignment_;
};

NodeSpec<SegmentNode> SegmentNode::spec()
{
    using N = SegmentNode;
    return NodeSpec<N>("body.segment", "Tracker to Segment", "Body",
                       "segment = alignment * tracker * offset (the body's tracker-to-rotation-centre offset for the "
                       "shoulder and waist, none for the tool). Holds the last good pose on an invalid sample.")
        .in<TrackerSample>(In::tracker, "tracker", "Device sample, metres.")
        .in<body::BodyDimensions>(In::body, "body")
        .out<Transform>(Out::segment, "segment", "World frame: +x left, +y up, +z forward (tool: +y along the shaft).")
        .out<Scalar>(Out::valid, "valid", "1 when this frame's sample was used, 0 when held.")
        .choice("segment", &N::kind_, kKinds, Kind::Waist, "Which segment the tracker is on.")
        .vec3("alignment_rotation", &N::alignmentRotationDeg_, Vec3::Zero(), {-360.0, 360.0}, "deg", "Device frame to world, Euler YXZ.")
        .vec3("alignment_position", &N::alignmentPosition_, Vec3::Zero(), {-100.0, 100.0}, "m", "Device origin in the world.");
}

} // namespace

NodeTypeInfo segmentNodeType() { return SegmentNode::spec().info(); }

} // namespace kg::nodes
