// body.performer: the per-performer body dimensions, from a JSON file and/or
// parameters, as a Body value for every node that needs lengths and offsets.
#include "body_nodes.h"

#include "body/body_file.h"
#include "body/body_value.h"
#include "graph/node_spec.h"
#include "graph/resource_cache.h"


namespace kg::nodes {
namespace {

class PerformerNode final : public SpecNode<PerformerNode> {
public:
    static NodeSpec<PerformerNode> spec();
    void process(const FrameContext&, const PortIO& io) override { io.output<body::BodyDimensions>(0) = body_; }

private:
    bool configured(QString* error) override
    {
        body::BodyDimensions d;
        if (!path_.isEmpty()) {
            QString why;
            const auto file = ResourceCache::global().load<body::BodyDimensions>(path_, body::loadBodyFile, &why);
            if (!file) {
                *error = QStringLiteral("file: %1").arg(why);
                return false;
            }
            d = *file;
        }
        // A parameter of 0 keeps the file's (or the default) value.
        auto both = [](double v, std::array<double, 2>& pair) {
            if (v > 0)
                pair = {v, v};
        };
        both(upperArm_, d.upperArm);
        both(forearm_, d.forearm);
        both(thigh_, d.thigh);
        both(shank_, d.shank);
        if (gripLeft_ > 0)
            d.grip[0] = gripLeft_;
        if (gripRight_ > 0)
            d.grip[1] = gripRight_;
        if (toolLength_ > 0)
            d.toolLength = toolLength_;
        body_ = d;
        return true;
    }

    QString path_;
    double upperArm_ = 0, forearm_ = 0, thigh_ = 0, shank_ = 0, gripLeft_ = 0, gripRight_ = 0, toolLength_ = 0;
    body::BodyDimensions body_;
};

NodeSpec<PerformerNode> PerformerNode::spec()
{
    using N = PerformerNode;
    return NodeSpec<N>("body.performer", "Performer", "Body",
                       "Body dimensions of the performer (link lengths, segment offsets, grip points). Values from "
                       "`file` (JSON, body/skeleton.h keys) or the defaults; a parameter above 0 overrides both sides.")
        .out<body::BodyDimensions>(0, "body", "Dimensions in metres.")
        .file("file", &N::path_, "Body dimensions JSON (empty: defaults).")
        .scalar("upper_arm", &N::upperArm_, 0, {0, 1}, "m", "Shoulder to elbow, both sides (0: keep).")
        .scalar("forearm", &N::forearm_, 0, {0, 1}, "m", "Elbow to wrist, both sides (0: keep).")
        .scalar("thigh", &N::thigh_, 0, {0, 1.5}, "m", "Hip to knee, both sides (0: keep).")
        .scalar("shank", &N::shank_, 0, {0, 1.5}, "m", "Knee to ankle, both sides (0: keep).")
        .scalar("grip_left", &N::gripLeft_, 0, {0, 3}, "m", "Left hand's distance along the tool from its butt (0: keep).")
        .scalar("grip_right", &N::gripRight_, 0, {0, 3}, "m", "Right hand's distance along the tool (0: keep).")
        .scalar("tool_length", &N::toolLength_, 0, {0, 3}, "m", "Butt to tip (0: keep).");
}

} // namespace

NodeTypeInfo performerNodeType() { return PerformerNode::spec().info(); }

} // namespace kg::nodes
