// Swivel hand-over: a swivel estimator swapped for another between two frames never
// jumps. body.regression_swivel replaced by body.pole_swivel (GraphDocument::
// replaceNode, Node::adoptForeignState) blends from the old node's last outputs over
// the new node's blend length, as a formula switch does: on the first frame after the
// swap the output is the previous frame's, the offset then decays linearly, and after
// blend_frames frames the output is the new estimator's own value. The same holds for
// the way back, and for a regression node whose set changes (sword.json to bat.json).
// Runs go through GraphRuntime on the example graph sword-fitted.kgraph, with the
// swap made between two frames of one offline run.
#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "support/test_nodes.h"

#include <QTest>

#include <array>
#include <cmath>
#include <map>

using namespace kg;

namespace {

const QStringList kLimbs{"left_arm", "right_arm", "left_leg", "right_leg"};
constexpr double kRate = 60.0;
using Swivels = std::array<double, 4>;

// The last value of each listed probe, per frame, read after each frame (the
// runtime's taps change when the probed node is replaced, so each frame looks them
// up again).
class Recorder {
public:
    Recorder(GraphRuntime& rt, std::int64_t frames) : rt_(rt), frames_(frames) {}

    void watch(const QString& key, NodeId node, const QString& port) { watched_[key] = {node, port}; }
    void afterFrame(std::int64_t f)
    {
        rt_.drainProbes();
        for (const auto& [key, probe] : watched_) {
            const ProbeHistory* h = rt_.history(probe.first, probe.second);
            if (!h || h->size() == 0 || h->frame(h->size() - 1) != f)
                continue;
            std::vector<double>& v = values_[key];
            v.resize(std::size_t(frames_), std::nan(""));
            v[std::size_t(f)] = h->values(h->size() - 1)[0];
        }
    }
    double at(const QString& key, std::int64_t f) const
    {
        auto it = values_.find(key);
        return it == values_.end() ? std::nan("") : it->second[std::size_t(f)];
    }
    Swivels swivels(const QString& prefix, std::int64_t f) const
    {
        Swivels s{};
        for (int l = 0; l < 4; ++l)
            s[size_t(l)] = at(prefix + "." + kLimbs[l], f);
        return s;
    }

private:
    GraphRuntime& rt_;
    std::int64_t frames_;
    std::map<QString, std::pair<NodeId, QString>> watched_;
    std::map<QString, std::vector<double>> values_;
};

void probeSwivels(GraphDocument& doc, Recorder& rec, const QString& prefix, NodeId node)
{
    for (const QString& limb : kLimbs) {
        QVERIFY(doc.addProbe(node, limb));
        rec.watch(prefix + "." + limb, node, limb);
    }
}

// Wires `to` from whatever drives `like`'s inputs, input for input: the swivel
// estimators share one port interface (nodes/body/swivel_estimator.h), and in
// sword-fitted.kgraph the swivel node's states, segments, effector targets and body
// are all wired.
bool wireLike(GraphDocument& doc, NodeId to, NodeId like)
{
    const QList<Link> links = doc.links();
    for (const Link& l : links) {
        if (l.toNode != like)
            continue;
        const LinkCheck c = doc.connectPorts({l.fromNode, l.fromPort, to, l.toPort});
        if (!c.ok()) {
            qWarning("%s", qPrintable(c.message));
            return false;
        }
    }
    return true;
}

// Checks the blend at a swap on frame k: `out` is the swapped node, `ref` the new
// estimator's own value (a node of the new kind that never blends); the check of
// "settled" runs to `frames`. *largest: the largest |offset| at the swap.
void checkBlend(const Recorder& rec, std::int64_t k, int blendFrames, std::int64_t frames, double* largest)
{
    const Swivels before = rec.swivels("out", k - 1);
    *largest = 0.0;
    for (int l = 0; l < 4; ++l) {
        const double offset = before[size_t(l)] - rec.swivels("ref", k)[size_t(l)];
        *largest = std::max(*largest, std::abs(offset));
        // No jump at the swap: the first frame of the new node is the old one's last.
        const double first = rec.swivels("out", k)[size_t(l)];
        if (std::abs(first - before[size_t(l)]) > 1e-9)
            qWarning("limb %d: swap frame %.12f, frame before %.12f", l, first, before[size_t(l)]);
        QVERIFY(std::abs(first - before[size_t(l)]) <= 1e-9);
        for (int j = 0; j <= blendFrames; ++j) {
            const double out = rec.swivels("out", k + j)[size_t(l)];
            const double own = rec.swivels("ref", k + j)[size_t(l)];
            // The offset decays linearly: (blendFrames - j) / blendFrames of it left.
            QVERIFY2(std::abs(out - (own + offset * double(blendFrames - j) / blendFrames)) <= 1e-9,
                     qPrintable(QString("limb %1, frame k+%2: %3 vs own %4, offset %5").arg(l).arg(j).arg(out).arg(own).arg(offset)));
            if (j > 0) {
                // Per frame, no more than the estimator's own change plus offset / length.
                const double change = std::abs(out - rec.swivels("out", k + j - 1)[size_t(l)]);
                const double ownChange = std::abs(own - rec.swivels("ref", k + j - 1)[size_t(l)]);
                QVERIFY(change <= ownChange + std::abs(offset) / blendFrames + 1e-9);
            }
        }
        // Settled: exactly the new estimator's value from then on.
        for (std::int64_t f = k + blendFrames; f < frames; ++f)
            QCOMPARE(rec.swivels("out", f)[size_t(l)], rec.swivels("ref", f)[size_t(l)]);
    }
}

} // namespace

class TestSwivelHandover : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

    // The swap: the node replaced between frames k - 1 and k (the estimators share
    // one port interface, and the example wires what they read, so every wire stays
    // and nothing else changes); a reference estimator of the new type added at the
    // same time (calibrating on the same frame) gives its own value. The new node's
    // upper_blend and lower_blend show the hand-over's progress.
    void regressionTo(const QString& type, const QVariantMap& params)
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-fitted.kgraph", doc).ok);
        const NodeId swivel = doc.findNode("swivel");
        constexpr std::int64_t frames = 400, k = 300;
        constexpr int blend = 5;
        GraphRuntime rt(doc, kRate);
        Recorder rec(rt, frames);
        probeSwivels(doc, rec, "out", swivel);
        QVERIFY(rt.sync());
        bool swapped = false;
        rt.scheduler().runOffline(frames, kRate, [&](std::int64_t f) {
            rec.afterFrame(f);
            if (f != k - 1)
                return;
            QVERIFY(doc.replacementTypes(swivel).contains(type));
            QString why;
            QVERIFY2(doc.replaceNode(swivel, type, &why), qPrintable(why));
            // Neither takes the regression's `file` (the learned model is `model`).
            QVERIFY(!doc.node(swivel)->params.contains("file"));
            QCOMPARE(doc.paramValue(swivel, "blend_frames").toInt(), blend);   // the default
            const NodeId ref = doc.addNode(type, "ref");
            for (auto it = params.begin(); it != params.end(); ++it)
                QVERIFY(doc.setParam(swivel, it.key(), it.value()) && doc.setParam(ref, it.key(), it.value()));
            for (const QString& port : {QStringLiteral("upper_blend"), QStringLiteral("lower_blend")}) {
                QVERIFY(doc.addProbe(swivel, port));
                rec.watch(port, swivel, port);
            }
            QVERIFY(wireLike(doc, ref, swivel));
            probeSwivels(doc, rec, "ref", ref);
            swapped = rt.sync();
        });
        QVERIFY(swapped);
        QCOMPARE(doc.node(swivel)->type, type);
        for (int j = 0; j <= blend; ++j) {
            QCOMPARE(rec.at("upper_blend", k + j), double(j) / blend);
            QCOMPARE(rec.at("lower_blend", k + j), double(j) / blend);
        }
        QCOMPARE(rec.at("upper_blend", frames - 1), 1.0);
        double offset = 0.0;
        checkBlend(rec, k, blend, frames, &offset);
        if (QTest::currentTestFailed())
            return;
        // The estimators disagree at the swap (else the test would show nothing).
        QVERIFY2(offset > 1.0, qPrintable(QString::number(offset)));
    }

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void regressionToPoleBlends() { regressionTo("body.pole_swivel", {}); }
    // The recommended estimator takes over too, once its model is set.
    void regressionToLearnedBlends() { regressionTo("body.learned_swivel", {{"model", "../models/three-trackers.json"}}); }

    // And back: a pole swivel replaced by a regression swivel blends over the
    // regression node's blend length (here 8 frames). The reference is a regression
    // node added at the swap, so both calibrate on the same pose (a regression node
    // calibrates on the first frame it cooks); upper_blend and lower_blend show the
    // one blend and no formula switch inside the window.
    void poleToRegressionBlends()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-fitted.kgraph", doc).ok);
        const NodeId swivel = doc.findNode("swivel");
        // Start as a pole swivel (the regression settings are dropped, the wires kept).
        QVERIFY(doc.replaceNode(swivel, "body.pole_swivel"));
        QVERIFY(!doc.node(swivel)->params.contains("file"));
        constexpr std::int64_t frames = 400, k = 300;
        constexpr int blend = 8;
        GraphRuntime rt(doc, kRate);
        Recorder rec(rt, frames);
        probeSwivels(doc, rec, "out", swivel);
        QVERIFY(rt.sync());
        bool swapped = false;
        rt.scheduler().runOffline(frames, kRate, [&](std::int64_t f) {
            rec.afterFrame(f);
            if (f != k - 1)
                return;
            QString why;
            QVERIFY2(doc.replaceNode(swivel, "body.regression_swivel", &why), qPrintable(why));
            QVERIFY(doc.setParam(swivel, "source", "file"));
            QVERIFY(doc.setParam(swivel, "file", "../regressions/sword.json"));
            QVERIFY(doc.setParam(swivel, "blend_frames", blend));
            for (const QString& port : {QStringLiteral("upper_blend"), QStringLiteral("lower_blend")}) {
                QVERIFY(doc.addProbe(swivel, port));
                rec.watch(port, swivel, port);
            }
            const NodeId ref = doc.addNode("body.regression_swivel", "ref");
            QVERIFY(wireLike(doc, ref, swivel));
            QVERIFY(doc.setParam(ref, "source", "file"));
            QVERIFY(doc.setParam(ref, "file", "../regressions/sword.json"));
            QVERIFY(doc.setParam(ref, "blend_frames", 0));
            probeSwivels(doc, rec, "ref", ref);
            swapped = rt.sync();
        });
        QVERIFY(swapped);
        for (int j = 0; j <= blend; ++j) {
            QCOMPARE(rec.at("upper_blend", k + j), double(j) / blend);
            QCOMPARE(rec.at("lower_blend", k + j), double(j) / blend);
        }
        double offset = 0.0;
        checkBlend(rec, k, blend, k + blend + 1, &offset);
        if (QTest::currentTestFailed())
            return;
        QVERIFY2(offset > 1.0, qPrintable(QString::number(offset)));
    }

    // A regression node whose set changes (sword.json -> bat.json: another signature)
    // blends from its last output into the new set's formulas, over its blend length;
    // the reference is a bat.json node with no blending that ran from frame 0 (the
    // same calibration pose). upper_blend and lower_blend (the blend progress) show
    // the one blend at k and no formula switch inside the window.
    void regressionSetChangeBlends()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-fitted.kgraph", doc).ok);
        const NodeId swivel = doc.findNode("swivel");
        const NodeId ref = doc.addNode("body.regression_swivel", "ref");
        QVERIFY(wireLike(doc, ref, swivel));
        QVERIFY(doc.setParam(ref, "source", "file"));
        QVERIFY(doc.setParam(ref, "file", "../regressions/bat.json"));
        QVERIFY(doc.setParam(ref, "blend_frames", 0));
        constexpr std::int64_t frames = 400, k = 300;
        constexpr int blend = 5;
        GraphRuntime rt(doc, kRate);
        Recorder rec(rt, frames);
        probeSwivels(doc, rec, "out", swivel);
        probeSwivels(doc, rec, "ref", ref);
        for (const QString& port : {QStringLiteral("upper_blend"), QStringLiteral("lower_blend")}) {
            QVERIFY(doc.addProbe(swivel, port));
            rec.watch(port, swivel, port);
        }
        QVERIFY(rt.sync());
        bool swapped = false;
        rt.scheduler().runOffline(frames, kRate, [&](std::int64_t f) {
            rec.afterFrame(f);
            if (f == k - 1) {
                QVERIFY(doc.setParam(swivel, "file", "../regressions/bat.json"));
                swapped = rt.sync();
            }
        });
        QVERIFY(swapped);
        for (int j = 0; j <= blend; ++j) {
            QCOMPARE(rec.at("upper_blend", k + j), double(j) / blend);
            QCOMPARE(rec.at("lower_blend", k + j), double(j) / blend);
        }
        double largest = 0.0;
        checkBlend(rec, k, blend, k + blend + 1, &largest);
        if (QTest::currentTestFailed())
            return;
        // The sets disagree: without the blend the output would have jumped.
        QVERIFY2(largest > 1.0, qPrintable(QString::number(largest)));
    }
};

QTEST_GUILESS_MAIN(TestSwivelHandover)
#include "tst_swivel_handover.moc"
