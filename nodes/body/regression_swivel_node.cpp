// body.regression_swivel: the paper's up-vector control. Picks each limb's formula
// from a RegressionSet by the state of its body group (upper: arms, lower: legs)
// and the direction of travel, evaluates it on the segments' channels, and blends
// formula switches.
//
// Blending (METHOD.md §4, transitions A1/A2 and B1/B2): when a limb's formula
// changes, the difference between the last output and the new formula's value is
// carried as an offset that decays linearly to zero over `blend_frames` frames
// (mode frames, the paper's 5) or `blend_ms` milliseconds (mode ms, ours). The
// output therefore never jumps at a switch (the jump is 0 by construction; the
// largest change per frame is the formulas' own change plus offset / blend length).
// A side -> opposite side turn (B) switches twice inside one window; each switch
// restarts the decay from the current output, so the rotation formulas dominate the
// crossing, as the paper describes.
//
// Calibration: with a set whose origin is "calibration" the segments on the first
// frame of a run are the calibration pose. No formula for a state: UA 0 (the
// calibration swivel) and a problem report. Parameters: `source` paper (the
// built-in Table 3 preset) or file (a regression JSON, `file`).
//
// Ports: the swivel estimators' interface (swivel_estimator.h: SwivelIn, SwivelOut).
// Reads upper_state, upper_travel, lower_state, lower_travel and the shoulder,
// waist and tool segments; the effector targets, body and limb roots are accepted
// unread, so a body.pole_swivel (which reads them) can replace this node and back
// with every wire kept.
//
// Swaps: a new set (another `file` or `source`: the set's signature changes) blends
// from the last output into its formulas as a formula switch does; so does a node
// that replaces a body.pole_swivel (or any SwivelEstimator) under the same id
// (adoptForeignState), from that node's last outputs. Either way the blend is this
// node's (blend_frames or blend_ms).
#include "body_nodes.h"
#include "swivel_estimator.h"

#include "body/regression.h"
#include "graph/graph_context.h"
#include "graph/node_spec.h"
#include "graph/resource_cache.h"

#include <QCryptographicHash>
#include <QFileInfo>
#include <QJsonDocument>

#include <cmath>
#include <cstring>

namespace kg::nodes {
namespace {

constexpr int kMaxLabels = 8;

enum class Source { Paper, File };
constexpr EnumName<Source> kSources[] = {{Source::Paper, "paper"}, {Source::File, "file"}};
struct LimbState {
    int choice = 0;
    bool started = false;
    double output = 0;
    SwivelBlend blend;
};
struct RegressionState {
    bool calibrated = false;
    body::ChannelValues calibration;   // absolute channels of the calibration pose
    std::array<LimbState, body::kLimbCount> limbs{};
};

class RegressionSwivelNode final : public SpecNode<RegressionSwivelNode, RegressionState>,
                                   public SwivelEstimator,
                                   public GraphContextCheck {
public:
    using In = SwivelIn;
    using Out = SwivelOut;
    static NodeSpec<RegressionSwivelNode> spec();

    void adoptState(Node& previous) override
    {
        SpecNode::adoptState(previous);
        if (static_cast<RegressionSwivelNode&>(previous).signature_ != signature_)
            for (LimbState& s : state_.limbs)
                s.choice = -1;   // a new set: blend from the last output into its formulas
    }

    void adoptForeignState(Node& previous) override
    {
        const auto* other = dynamic_cast<const SwivelEstimator*>(&previous);
        if (!other || !other->hasSwivels())
            return;
        const std::array<double, 4> last = other->lastSwivels();
        for (int limb = 0; limb < body::kLimbCount; ++limb) {
            LimbState& s = state_.limbs[size_t(limb)];
            s.output = last[size_t(limb)];   // blend from it into this set's formulas
            s.started = true;
            s.choice = -1;
        }
    }

    std::array<double, 4> lastSwivels() const noexcept override
    {
        std::array<double, 4> out{};
        for (int limb = 0; limb < body::kLimbCount; ++limb)
            out[size_t(limb)] = state_.limbs[size_t(limb)].output;
        return out;
    }
    bool hasSwivels() const noexcept override { return state_.limbs[0].started; }

    QStringList graphMismatches(const NodeGraphContext& c) const override;

    void process(const FrameContext& f, const PortIO& io) override
    {
        const std::array<Transform, 3> segs{io.input<Transform>(In::shoulder), io.input<Transform>(In::waist), io.input<Transform>(In::tool)};
        const body::ChannelValues absolute = body::channelsOf(segs, nullptr);
        if (!state_.calibrated) {
            state_.calibration = absolute;
            state_.calibrated = true;
        }
        const body::ChannelValues x = relative_ ? body::relativeChannels(absolute, state_.calibration) : absolute;
        const body::ChannelValues xm = x.mirrored();
        bool missing = false;
        double progress[2] = {1.0, 1.0};
        for (int limb = 0; limb < body::kLimbCount; ++limb) {
            const bool upper = limb < 2;
            const State& st = io.input<State>(upper ? In::upperState : In::lowerState);
            const double travelIn = io.input<Scalar>(upper ? In::upperTravel : In::lowerTravel);
            const int travel = (travelIn >= 0.5 && travelIn < 1.5) ? 1 : (travelIn >= 1.5 && travelIn < 2.5) ? 2 : 0;
            const int label = labelIndex(st);
            const Choice* ch = label >= 0 ? &table_[size_t(limb)][size_t(label)][size_t(travel)] : nullptr;
            if (ch && ch->formula < 0)
                ch = &table_[size_t(limb)][size_t(label)][0];
            LimbState& s = state_.limbs[size_t(limb)];
            double target = 0.0;
            int id = 0;
            if (ch && ch->formula >= 0) {
                target = formulas_[size_t(ch->formula)].evaluate(ch->mirrored ? xm : x);
                id = ch->id;
            } else {
                missing = true;
            }
            if (!std::isfinite(target)) {
                target = s.output;
                missing = true;
            }
            const double total = byTime_ ? blendSeconds_ : blendFrames_;
            if (id != s.choice) {
                if (s.choice != 0 || s.started)   // not the very first frame: blend
                    s.blend.start(s.output, target, total);
                s.choice = id;
            }
            double w = 0.0;
            s.output = s.blend.apply(target, total, byTime_ ? f.dt : 1.0, &w);
            s.started = true;
            progress[upper ? 0 : 1] = std::min(progress[upper ? 0 : 1], 1.0 - w);
            io.output<Scalar>(Out::leftArm + limb) = s.output;
        }
        io.output<Scalar>(Out::upperBlend) = progress[0];
        io.output<Scalar>(Out::lowerBlend) = progress[1];
        if (missing)
            reportProblem("no usable formula for the current state; holding the calibration swivel");
        else
            clearProblem();
    }

private:
    struct Choice {
        int formula = -1;
        bool mirrored = false;
        int id = 0;
    };

    bool configured(QString* error) override
    {
        body::RegressionSet set;
        if (source_ == Source::Paper) {
            set = body::paperTable3();
        } else {
            const auto file = ResourceCache::global().load<body::RegressionSet>(path_, body::RegressionSet::load, error);
            if (!file) {
                *error = QStringLiteral("file: %1").arg(*error);
                return false;
            }
            set = *file;
        }
        set_ = set;
        relative_ = set.origin == QLatin1String("calibration");
        byTime_ = blendUnit_ == BlendUnit::Ms;
        blendFrames_ = double(blendFramesParam_);
        blendSeconds_ = blendMs_ / 1000.0;
        const QByteArray md5 = QCryptographicHash::hash(QJsonDocument(set.toJson()).toJson(), QCryptographicHash::Md5);
        std::memcpy(signature_.data(), md5.constData(), signature_.size());
        // Labels the set knows (and their mirrors).
        QStringList labels;
        for (const body::RegressionCase& c : set.cases)
            for (const QString& l : {c.state, body::mirrorState(c.state)})
                if (!labels.contains(l))
                    labels << l;
        if (labels.size() > kMaxLabels) {
            *error = QStringLiteral("set: more than %1 state labels").arg(kMaxLabels);
            return false;
        }
        labelCount_ = int(labels.size());
        for (int i = 0; i < labelCount_; ++i) {
            labels_[size_t(i)].fill('\0');
            const QByteArray utf8 = labels[i].toUtf8().left(int(State::kLabelCapacity) - 1);
            std::memcpy(labels_[size_t(i)].data(), utf8.constData(), size_t(utf8.size()));
        }
        // Resolve every (limb, label, travel) to a formula once, here.
        formulas_.clear();
        for (int limb = 0; limb < body::kLimbCount; ++limb)
            for (int l = 0; l < kMaxLabels; ++l)
                for (int t = 0; t < 3; ++t) {
                    Choice& ch = table_[size_t(limb)][size_t(l)][size_t(t)];
                    ch = Choice{};
                    if (l >= labelCount_)
                        continue;
                    bool mirrored = false;
                    const body::Formula* f = set.find(body::Limb(limb), labels[l], body::Travel(t), &mirrored);
                    if (!f)
                        continue;
                    formulas_.push_back(*f);
                    ch.formula = int(formulas_.size() - 1);
                    ch.mirrored = mirrored;
                    ch.id = 1 + l * 3 + t;   // identifies the formula choice for blending
                }
        return true;
    }

    QString setName() const
    {
        return source_ == Source::Paper ? QStringLiteral("the paper's set (Table 3)")
                                        : QStringLiteral("set %1").arg(QFileInfo(path_).fileName());
    }
    QStringList groupMismatches(const NodeGraphContext& c, bool upper) const;

    int labelIndex(const State& s) const
    {
        for (int i = 0; i < labelCount_; ++i)
            if (std::strncmp(labels_[size_t(i)].data(), s.label.data(), State::kLabelCapacity) == 0)
                return i;
        return -1;
    }

    Source source_ = Source::Paper;
    QString path_;
    body::RegressionSet set_;   // as configured, for the graph checks (compiling thread only)
    BlendUnit blendUnit_ = BlendUnit::Frames;
    int blendFramesParam_ = 5;
    double blendMs_ = 100;
    std::vector<body::Formula> formulas_;
    std::array<std::array<std::array<Choice, 3>, kMaxLabels>, body::kLimbCount> table_{};
    std::array<std::array<char, State::kLabelCapacity>, kMaxLabels> labels_{};
    int labelCount_ = 0;
    bool relative_ = true, byTime_ = false;
    double blendFrames_ = 5, blendSeconds_ = 0.1;
    std::array<char, 16> signature_{};   // MD5 of the set, to tell a new set on adoption
};

// Checked against the graph: the set's sport against the graph's, and for each body
// group whose limbs feed a node, every label its state input can carry (a
// StateLabelSource's) against the set's formulas at the travels that can arrive
// (toward side and toward front when the travel is wired, else any).
QStringList RegressionSwivelNode::graphMismatches(const NodeGraphContext& c) const
{
    QStringList out;
    if (!c.sport.isEmpty() && !set_.sport.isEmpty() && set_.sport != c.sport)
        out << QStringLiteral("%1 is for %2 and this graph is for %3: its states and formulas do not describe this motion "
                              "(fit a %3 set, or change the graph's sport)")
                   .arg(setName(), set_.sport, c.sport);
    out << groupMismatches(c, true) << groupMismatches(c, false);
    return out;
}

QStringList RegressionSwivelNode::groupMismatches(const NodeGraphContext& c, bool upper) const
{
    const char* group = upper ? "arms" : "legs";
    std::vector<body::Limb> used;
    for (body::Limb limb : upper ? std::array{body::Limb::LeftArm, body::Limb::RightArm}
                                 : std::array{body::Limb::LeftLeg, body::Limb::RightLeg})
        if (!c.outputFeeds[size_t(Out::leftArm + int(limb))].isEmpty())
            used.push_back(limb);
    if (used.empty())
        return {};
    for (body::Limb limb : used)
        if (!set_.hasFormula(limb))
            return {QStringLiteral("%1 has no formula for the %2 (%3 is wired): they would hold the calibration swivel")
                        .arg(setName(), QLatin1String(group), QLatin1String(body::limbName(limb)))};
    const InputContext& state = c.inputs[size_t(upper ? In::upperState : In::lowerState)];
    if (!state.labelsKnown)
        return {};
    const bool travelWired = c.inputs[size_t(upper ? In::upperTravel : In::lowerTravel)].linked;
    const std::vector<body::Travel> travels = travelWired ? std::vector{body::Travel::TowardSide, body::Travel::TowardFront}
                                                          : std::vector{body::Travel::Any};
    QStringList missing;
    for (const QString& label : state.labels) {
        bool mirrored = false;
        bool covered = true;
        for (body::Limb limb : used)
            for (body::Travel t : travels)
                covered = covered && set_.find(limb, label, t, &mirrored) != nullptr;
        if (!covered)
            missing << label;
    }
    if (missing.isEmpty())
        return {};
    QString line = QStringLiteral("%1 has no formula for the %2 in state %3, which %4 gives: they would hold the "
                                  "calibration swivel there")
                       .arg(setName(), QLatin1String(group), missing.join(", "), state.from);
    if (!travelWired)
        line += QStringLiteral(" (%1 is not wired, so only travel-any formulas are chosen)").arg(upper ? "upper_travel" : "lower_travel");
    return {line};
}

NodeSpec<RegressionSwivelNode> RegressionSwivelNode::spec()
{
    using N = RegressionSwivelNode;
    NodeSpec<N> spec("body.regression_swivel", "Regression Up-Vector", "Body",
                     "Each limb's UA from the regression set's formula for the current state and travel; formula "
                     "switches blended over 5 frames (paper) or a time in ms.");
    declareSwivelPorts(spec, {In::upperState, In::upperTravel, In::lowerState, In::lowerTravel, In::shoulder, In::waist,
                              In::tool});
    return spec
        .choice("source", &N::source_, kSources, Source::Paper, "The paper's Table 3 preset, or a set from `file`.")
        .file("file", &N::path_, "Regression set JSON (examples/regressions/*.json) when source = file.")
        .choice("blend", &N::blendUnit_, kBlendUnits, BlendUnit::Frames, "Blend measured in frames (paper) or time.")
        .integer("blend_frames", &N::blendFramesParam_, 5, {0, 240}, {}, "Blend length in frames (mode frames).")
        .scalar("blend_ms", &N::blendMs_, 100.0, {0.0, 2000.0}, "ms", "Blend length in milliseconds (mode ms).");
}

} // namespace

NodeTypeInfo regressionSwivelNodeType() { return RegressionSwivelNode::spec().info(); }

} // namespace kg::nodes
