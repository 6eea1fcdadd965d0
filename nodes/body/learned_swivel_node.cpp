// body.learned_swivel: UA per limb from a learned model (body/swivel_model.h) on
// body-relative features (body/swivel_features.h): geometric cues (the hanging
// elbow; the knee toward the foot's forward axis and toward the pelvis's) plus a
// ridge correction on the hands, ankles, tool and trunk in the body's own frames,
// fitted on training takes (`kinegraph-cli eval --cv` fits one per fold; `fit
// --model` writes one from mocap takes). The model says per limb what it is: zero
// (hold the calibration swivel), a training constant, a cue, a cue plus residual, or
// ridge on everything.
//
// Feet: foot_heading = frame reads the foot's forward axis from left_foot_frame /
// right_foot_frame (body.foot_lock's frames: a foot sensor's orientation, or the
// heading the foot was planted with); memory remembers it from the pelvis while the
// ankle target moves (no frames wired).
// Calibration: the first frame cooked (after reset) is the calibration pose; the
// cues count from it. Smoothing (optional): a One-Euro filter per limb on the UA
// (min_cutoff Hz, beta per deg/s); off by default.
// Model file (`model`; not `file`, so replacing a regression node does not hand it a
// regression set): empty = every limb zero (outputs 0, the calibration swivel), and the
// node's problem says so; an unreadable or invalid file fails the configuration with
// the file and JSON path. A new model while running (another file) blends from the
// last outputs, as does replacing another swivel estimator (SwivelBlend, blend
// frames or ms).
//
// Ports: the swivel estimators' interface (swivel_estimator.h). Reads shoulder,
// waist, tool, the four effector targets, body, the limb roots (root_from = input
// only) and the foot frames (foot_heading = frame only).
// Thread: process() on the scheduler thread, allocation- and lock-free; state
// (extractor, filters, blends, last outputs) carried across plan swaps.
#include "body_nodes.h"
#include "swivel_estimator.h"

#include "body/body_value.h"
#include "graph/one_euro.h"
#include "body/swivel_model.h"
#include "graph/graph_context.h"
#include "graph/node_spec.h"
#include "graph/resource_cache.h"
#include "root_from.h"

#include <QCryptographicHash>
#include <QFileInfo>
#include <QJsonDocument>

#include <cmath>
#include <cstring>

namespace kg::nodes {
namespace {

enum class FootHeading { Memory, Frame };
constexpr EnumName<FootHeading> kFootHeadings[] = {{FootHeading::Memory, "memory"}, {FootHeading::Frame, "frame"}};
enum class Smoothing { Off, OneEuro };
constexpr EnumName<Smoothing> kSmoothings[] = {{Smoothing::Off, "off"}, {Smoothing::OneEuro, "one_euro"}};

struct LearnedState {
    body::SwivelFeatureExtractor extractor;
    bool started = false;
    std::array<double, 4> output{0, 0, 0, 0};
    std::array<OneEuroFilter, 4> smooth{};
    SwivelHandOver handOver;   // from a replaced estimator's or the last model's outputs
};

class LearnedSwivelNode final : public SpecNode<LearnedSwivelNode, LearnedState>,
                                public SwivelEstimator,
                                public GraphContextCheck {
public:
    using In = SwivelIn;
    using Out = SwivelOut;
    static NodeSpec<LearnedSwivelNode> spec();

    void adoptState(Node& previous) override
    {
        SpecNode::adoptState(previous);
        if (static_cast<LearnedSwivelNode&>(previous).signature_ != signature_ && state_.started)
            state_.handOver.startFrom(state_.output);   // a new model: blend from the last outputs
    }
    void adoptForeignState(Node& previous) override { state_.handOver.adopt(previous); }
    std::array<double, 4> lastSwivels() const noexcept override { return state_.output; }
    bool hasSwivels() const noexcept override { return state_.started; }

    // A limb the model file leaves out ("zero") whose output feeds another node (an
    // IK node's swivel): that limb would hold the calibration swivel, unfitted.
    QStringList graphMismatches(const NodeGraphContext& c) const override
    {
        QStringList out;
        if (emptyModel_)
            return out;   // no file: the node's problem already says it holds
        for (int l = 0; l < body::kLimbCount; ++l) {
            const QStringList& feeds = c.outputFeeds[size_t(Out::leftArm + l)];
            if (model_.given[size_t(l)] || feeds.isEmpty())
                continue;
            out << QStringLiteral("model %1 has no %2, which feeds %3: that limb would hold the calibration swivel "
                                  "(fit a model with it, or wire another estimator there)")
                       .arg(QFileInfo(path_).fileName(), QLatin1String(body::limbName(body::Limb(l))), feeds.join(", "));
        }
        return out;
    }

    void process(const FrameContext& f, const PortIO& io) override
    {
        const auto& b = io.input<body::BodyDimensions>(In::body);
        body::SwivelInputs in;
        in.chest = io.input<Transform>(In::shoulder);
        in.waist = io.input<Transform>(In::waist);
        in.tool = io.input<Transform>(In::tool);
        for (int l = 0; l < body::kLimbCount; ++l) {
            const body::Limb limb = body::Limb(l);
            in.end[size_t(l)] = io.input<Vec3>(In::leftHand + l);
            in.root[size_t(l)] = rootFrom_ == RootFrom::Input ? io.input<Vec3>(In::leftShoulder + l)
                                                              : (body::isArm(limb) ? in.chest : in.waist).apply(b.limbRoot_ls(limb));
        }
        in.footFrames = footHeading_ == FootHeading::Frame;
        in.foot = {io.input<Transform>(In::leftFootFrame), io.input<Transform>(In::rightFootFrame)};
        in.dt = state_.started ? f.dt : 0.0;
        std::array<body::SwivelFeatures, body::kLimbCount> x;
        state_.extractor.compute(in, b, &x);

        double progress[2] = {1.0, 1.0};
        bool finite = true;
        for (int l = 0; l < body::kLimbCount; ++l) {
            double ua = std::remainder(model_.limb[size_t(l)].evaluate(x[size_t(l)]), 360.0);
            if (!std::isfinite(ua)) {   // a non-finite input: hold the last output
                ua = state_.output[size_t(l)];
                finite = false;
            }
            if (smoothing_ == Smoothing::OneEuro) {
                OneEuroFilter& s = state_.smooth[size_t(l)];
                s.minCutoff = minCutoff_;
                s.beta = beta_;
                ua = s.filter(ua, in.dt);
            }
            double w = 0.0;
            state_.output[size_t(l)] = state_.handOver.apply(l, ua, blendLength_, byTime_ ? f.dt : 1.0, &w);
            const int group = body::isArm(body::Limb(l)) ? 0 : 1;
            progress[group] = std::min(progress[group], 1.0 - w);
            io.output<Scalar>(Out::leftArm + l) = state_.output[size_t(l)];
        }
        io.output<Scalar>(Out::upperBlend) = progress[0];
        io.output<Scalar>(Out::lowerBlend) = progress[1];
        state_.handOver.frameDone();
        state_.started = true;
        if (!finite)
            reportProblem("non-finite input: holding the last swivel");
        else if (emptyModel_)
            reportProblem("no model file: holding the calibration swivel");
        else
            clearProblem();
    }

private:
    bool configured(QString* error) override
    {
        model_ = body::SwivelModel{};
        emptyModel_ = path_.isEmpty();
        if (!emptyModel_) {
            const auto file = ResourceCache::global().load<body::SwivelModel>(path_, body::SwivelModel::load, error);
            if (!file) {
                *error = QStringLiteral("model: %1").arg(*error);
                return false;
            }
            model_ = *file;
        }
        const QByteArray md5 = QCryptographicHash::hash(QJsonDocument(model_.toJson()).toJson(), QCryptographicHash::Md5);
        std::memcpy(signature_.data(), md5.constData(), signature_.size());
        byTime_ = blendUnit_ == BlendUnit::Ms;
        blendLength_ = byTime_ ? blendMs_ / 1000.0 : double(blendFrames_);
        return true;
    }

    QString path_;
    body::SwivelModel model_;
    bool emptyModel_ = true;
    std::array<char, 16> signature_{};
    FootHeading footHeading_ = FootHeading::Memory;
    Smoothing smoothing_ = Smoothing::Off;
    double minCutoff_ = 1.5, beta_ = 0.02;
    RootFrom rootFrom_ = RootFrom::Segment;
    BlendUnit blendUnit_ = BlendUnit::Frames;
    int blendFrames_ = 5;
    double blendMs_ = 100;
    bool byTime_ = false;
    double blendLength_ = 5;
};

NodeSpec<LearnedSwivelNode> LearnedSwivelNode::spec()
{
    using N = LearnedSwivelNode;
    NodeSpec<N> spec("body.learned_swivel", "Learned Swivel", "Body",
                     "UA from geometric cues plus a correction learned on training takes, on body-relative inputs "
                     "(hands, ankles, tool and trunk in the body's own frames).");
    declareSwivelPorts(spec, {In::shoulder, In::waist, In::tool, In::leftHand, In::rightHand, In::leftFoot, In::rightFoot,
                              In::body, In::leftShoulder, In::rightShoulder, In::leftHip, In::rightHip,
                              In::leftFootFrame, In::rightFootFrame});
    return spec.file("model", &N::path_, "Swivel model JSON (kinegraph-swivel-model, e.g. examples/models/three-trackers.json); empty: hold the calibration swivel.")
        .shipped(QStringLiteral("models/three-trackers.json"))
        .choice("foot_heading", &N::footHeading_, kFootHeadings, FootHeading::Memory,
                "The foot's forward axis: remembered from the pelvis, or the foot frame inputs (foot lock, foot sensors).")
        .choice("smoothing", &N::smoothing_, kSmoothings, Smoothing::Off, "One-Euro filter on each UA.")
        .scalar("min_cutoff", &N::minCutoff_, 1.5, {0.01, 60.0}, "Hz", "One-Euro cutoff at rest.")
        .scalar("beta", &N::beta_, 0.02, {0.0, 10.0}, "1/deg", "One-Euro cutoff rise per deg/s of UA speed.")
        .choice("root_from", &N::rootFrom_, kRootFrom, RootFrom::Segment,
                "Limb roots from the segments and body offsets, or from the root inputs.")
        .choice("blend", &N::blendUnit_, kBlendUnits, BlendUnit::Frames,
                "Blend after a new model or a replaced swivel node, in frames or time.")
        .integer("blend_frames", &N::blendFrames_, 5, {0, 240}, {}, "Blend length in frames (mode frames).")
        .scalar("blend_ms", &N::blendMs_, 100.0, {0.0, 2000.0}, "ms", "Blend length in milliseconds (mode ms).");
}

} // namespace

NodeTypeInfo learnedSwivelNodeType() { return LearnedSwivelNode::spec().info(); }

} // namespace kg::nodes
