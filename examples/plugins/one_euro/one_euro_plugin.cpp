// kinegraph-one-euro: One-Euro filter nodes (Casiez, Roussel and Vogel, CHI 2012) for
// jittery trackers, as a node plugin built against the installed Kinegraph SDK.
//
//   filter.one_euro_scalar   Scalar in, Scalar out; dt is the frame's.
//   filter.one_euro_transform Transform in, Transform out; dt is the frame's.
//   filter.one_euro_tracker  TrackerSample in and out; dt is the samples' own time
//                            step (TrackerSample::timestamp), so a tracker slower than
//                            the graph is filtered once per new sample, not per frame.
//
// Every node: the first sample passes through; reset() (a new run, a seek) starts
// again. Threads as graph/node.h: configure on the compiling thread (the bound
// parameters), process on the scheduler thread (no allocation: the state is plain).
#include "one_euro_nodes.h"

#include "graph/node_library.h"
#include "graph/node_registry.h"
#include "graph/node_spec.h"

#include <QObject>

namespace kinegraph_examples {
namespace {

using kg::NodeSpec;
using kg::ParamRange;

// The parameters every filter here shares, declared once.
template <typename N>
NodeSpec<N>& cutoffParams(NodeSpec<N>& s, bool pose)
{
    s.scalar("min_cutoff", &N::minCutoff_, 1.5, ParamRange{1e-3, 1000.0}, "Hz",
             "Cutoff at rest: lower smooths more jitter and lags more.")
        .scalar("beta", &N::beta_, pose ? 0.5 : 0.0, ParamRange{0.0, 1e6}, pose ? "Hz/(m/s)" : "Hz/(unit/s)",
                "How fast the cutoff rises with speed: higher follows fast moves with less lag.")
        .scalar("derivative_cutoff", &N::derivativeCutoff_, 1.0, ParamRange{1e-3, 1000.0}, "Hz",
                "Cutoff of the speed estimate.");
    if (pose)
        s.scalar("rotation_beta", &N::rotationBeta_, 0.3, ParamRange{0.0, 1e6}, "Hz/(rad/s)",
                 "As beta, for the rotation's angular speed.");
    return s;
}

struct FilterParams {
    double minCutoff_ = 0, beta_ = 0, derivativeCutoff_ = 0, rotationBeta_ = 0;   // set by configure (the spec's defaults)
    OneEuroSettings settings() const { return {minCutoff_, beta_, rotationBeta_, derivativeCutoff_}; }
};

struct ScalarState {
    kg::OneEuroFilter filter;
};

class OneEuroScalarNode final : public kg::SpecNode<OneEuroScalarNode, ScalarState>, public FilterParams {
public:
    static NodeSpec<OneEuroScalarNode> spec()
    {
        NodeSpec<OneEuroScalarNode> s("filter.one_euro_scalar", "One-Euro (Scalar)", "Filters",
                                      "Smooths a jittery scalar, following fast changes with little lag.");
        s.in<kg::Scalar>(0, "in", "Signal.").out<kg::Scalar>(0, "out", "Filtered signal, same unit.");
        return cutoffParams(s, false);
    }
    void process(const kg::FrameContext& frame, const kg::PortIO& io) override
    {
        kg::OneEuroFilter& f = state_.filter;
        f.minCutoff = minCutoff_;
        f.beta = beta_;
        f.derivativeCutoff = derivativeCutoff_;
        io.output<kg::Scalar>(0) = f.filter(io.input<kg::Scalar>(0), frame.dt);
    }
};

struct PoseState {
    PoseOneEuro filter;
    double lastTimestamp = 0.0;
    kg::Transform lastOut;
};

class OneEuroTransformNode final : public kg::SpecNode<OneEuroTransformNode, PoseState>, public FilterParams {
public:
    static NodeSpec<OneEuroTransformNode> spec()
    {
        NodeSpec<OneEuroTransformNode> s("filter.one_euro_transform", "One-Euro (Transform)", "Filters",
                                         "Smooths a jittery pose: position per axis, rotation by its angular speed.");
        s.in<kg::Transform>(0, "in", "Pose, metres.").out<kg::Transform>(0, "out", "Filtered pose.");
        return cutoffParams(s, true);
    }
    void process(const kg::FrameContext& frame, const kg::PortIO& io) override
    {
        io.output<kg::Transform>(0) = state_.filter.filter(io.input<kg::Transform>(0), frame.dt, settings());
    }
};

class OneEuroTrackerNode final : public kg::SpecNode<OneEuroTrackerNode, PoseState>, public FilterParams {
public:
    // Samples further apart than this (a dropout, a loop or seek in a take) restart
    // the filter instead of being smoothed across.
    static constexpr double kMaxStep = 0.5;   // seconds

    static NodeSpec<OneEuroTrackerNode> spec()
    {
        NodeSpec<OneEuroTrackerNode> s("filter.one_euro_tracker", "One-Euro (Tracker)", "Filters",
                                       "Smooths a tracker's jitter, once per new sample (by its timestamp); "
                                       "an invalid sample passes through and the filter starts again after it.");
        s.in<kg::TrackerSample>(0, "in", "Tracker sample, metres.").out<kg::TrackerSample>(0, "out", "Filtered sample.");
        return cutoffParams(s, true);
    }
    void process(const kg::FrameContext&, const kg::PortIO& io) override
    {
        const kg::TrackerSample& in = io.input<kg::TrackerSample>(0);
        kg::TrackerSample& out = io.output<kg::TrackerSample>(0);
        out = in;
        PoseState& s = state_;
        if (!in.valid) {
            s.filter.restart();
            return;
        }
        const double dt = in.timestamp - s.lastTimestamp;
        if (s.filter.rotation.started && dt == 0.0) {
            out.pose = s.lastOut;   // the same sample again: the graph runs faster than the tracker
            return;
        }
        if (!(dt > 0.0) || dt > kMaxStep)
            s.filter.restart();
        s.lastTimestamp = in.timestamp;
        s.lastOut = s.filter.filter(in.pose, dt, settings());
        out.pose = s.lastOut;
    }
};

} // namespace

class OneEuroLibrary final : public QObject, public kg::NodeLibrary {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KG_NODE_LIBRARY_IID FILE "one_euro.json")
    Q_INTERFACES(kg::NodeLibrary)

public:
    QString libraryName() const override { return QStringLiteral("kinegraph-one-euro"); }
    int apiVersion() const override { return kg::kNodeApiVersion; }
    void registerNodes(kg::NodeRegistry& registry) override
    {
        // A refused type is reported by the loader, which then refuses the library.
        registry.add(OneEuroScalarNode::spec().info());
        registry.add(OneEuroTransformNode::spec().info());
        registry.add(OneEuroTrackerNode::spec().info());
    }
};

} // namespace kinegraph_examples

#include "one_euro_plugin.moc"
