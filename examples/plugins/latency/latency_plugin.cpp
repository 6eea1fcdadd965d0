// kinegraph-latency: latency compensation for trackers, as a node plugin built against
// the installed Kinegraph SDK.
//
//   predict.tracker_ahead  TrackerSample in and out: the pose `lead_ms` after the
//                          sample was taken, extrapolated at the velocity between the
//                          last two new samples (predict_ahead.h). The timestamp, valid
//                          flag and quality pass through unchanged. Until two samples
//                          close enough in time (max_step_ms) have come, and after an
//                          invalid one, the pose passes through unpredicted.
//
// Threads as graph/node.h: configure on the compiling thread, process on the scheduler
// thread (no allocation: the state is plain).
#include "predict_ahead.h"

#include "graph/node_library.h"
#include "graph/node_registry.h"
#include "graph/node_spec.h"

#include <QObject>

namespace kinegraph_examples {
namespace {

struct AheadState {
    bool haveLast = false;
    kg::TrackerSample last;
    PoseVelocity velocity;
};

class PredictAheadNode final : public kg::SpecNode<PredictAheadNode, AheadState> {
public:
    static kg::NodeSpec<PredictAheadNode> spec()
    {
        return kg::NodeSpec<PredictAheadNode>("predict.tracker_ahead", "Predict Ahead (Tracker)", "Filters",
                                              "Moves a tracker's pose ahead in time at its current linear and angular "
                                              "velocity, to make up for the system's latency.")
            .in<kg::TrackerSample>(0, "in", "Tracker sample, metres.")
            .out<kg::TrackerSample>(0, "out", "The pose lead_ms later; timestamp unchanged.")
            .scalar("lead_ms", &PredictAheadNode::leadMs_, 20.0, kg::ParamRange{0.0, 250.0}, "ms",
                    "How far ahead to predict: the latency to make up.")
            .scalar("max_step_ms", &PredictAheadNode::maxStepMs_, 100.0, kg::ParamRange{1.0, 1000.0}, "ms",
                    "Samples further apart than this give no velocity (a dropout): no prediction.");
    }

    void process(const kg::FrameContext&, const kg::PortIO& io) override
    {
        const kg::TrackerSample& in = io.input<kg::TrackerSample>(0);
        kg::TrackerSample& out = io.output<kg::TrackerSample>(0);
        out = in;
        AheadState& s = state_;
        if (!in.valid) {
            s = AheadState{};   // start again after the dropout
            return;
        }
        if (!s.haveLast || in.timestamp != s.last.timestamp) {   // a new sample (a tracker slower than the graph repeats)
            s.velocity = s.haveLast ? velocityBetween(s.last.pose, s.last.timestamp, in.pose, in.timestamp, maxStepMs_ * 1e-3)
                                    : PoseVelocity{};
            s.last = in;
            s.haveLast = true;
        }
        out.pose = predictAhead(in.pose, s.velocity, leadMs_ * 1e-3);
    }

private:
    double leadMs_ = 0, maxStepMs_ = 0;   // set by configure (the spec's defaults)
};

} // namespace

class LatencyLibrary final : public QObject, public kg::NodeLibrary {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KG_NODE_LIBRARY_IID FILE "latency.json")
    Q_INTERFACES(kg::NodeLibrary)

public:
    QString libraryName() const override { return QStringLiteral("kinegraph-latency"); }
    int apiVersion() const override { return kg::kNodeApiVersion; }
    void registerNodes(kg::NodeRegistry& registry) override { registry.add(PredictAheadNode::spec().info()); }
};

} // namespace kinegraph_examples

#include "latency_plugin.moc"
