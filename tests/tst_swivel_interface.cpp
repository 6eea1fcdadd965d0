// The swivel estimators' one port interface (nodes/body/swivel_estimator.h):
// body.regression_swivel and body.pole_swivel declare the same inputs and outputs
// (names, value types, order), so the editor's Replace-with offers each for the
// other whatever is wired; each says which inputs it does not read. Every example
// pipeline wires its swivel node's effector targets and body from the sources its
// IK nodes use, so the replacement there is a working pole swivel, whose outputs
// are the ones it gave before the shared interface (tests/golden).
#include "graph/graph_file.h"
#include "graph/scheduler.h"
#include "support/test_nodes.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <cmath>
#include <optional>

using namespace kg;

namespace {

const QStringList kEstimators{"body.regression_swivel", "body.pole_swivel", "body.learned_swivel"};

// The interface, as the issue states it: name and value type, in order.
const QList<QPair<QString, QString>> kInputs{
    {"upper_state", "State"},    {"upper_travel", "Scalar"},  {"lower_state", "State"},  {"lower_travel", "Scalar"},
    {"shoulder", "Transform"},   {"waist", "Transform"},      {"tool", "Transform"},     {"left_hand", "Vec3"},
    {"right_hand", "Vec3"},      {"left_foot", "Vec3"},       {"right_foot", "Vec3"},    {"body", "Body"},
    {"left_shoulder", "Vec3"},   {"right_shoulder", "Vec3"},  {"left_hip", "Vec3"},      {"right_hip", "Vec3"},
    {"left_foot_frame", "Transform"}, {"right_foot_frame", "Transform"}};
const QList<QPair<QString, QString>> kOutputs{{"left_arm", "Scalar"},  {"right_arm", "Scalar"},
                                              {"left_leg", "Scalar"},  {"right_leg", "Scalar"},
                                              {"upper_blend", "Scalar"}, {"lower_blend", "Scalar"}};

// The output driving `port` of `node`, if any.
std::optional<std::pair<NodeId, QString>> driver(const GraphDocument& doc, NodeId node, const QString& port)
{
    for (const Link& l : doc.links())
        if (l.toNode == node && l.toPort == port)
            return std::pair{l.fromNode, l.fromPort};
    return std::nullopt;
}

QList<QPair<QString, QString>> portList(const std::vector<PortSpec>& ports)
{
    QList<QPair<QString, QString>> out;
    for (const PortSpec& p : ports) {
        const TypeInfo* t = TypeTable::instance().find(p.type);
        out << qMakePair(p.name, t ? t->name : QStringLiteral("?"));
    }
    return out;
}

} // namespace

class TestSwivelInterface : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void estimatorsDeclareTheSamePorts()
    {
        const NodeTypeInfo* regression = registry_.find("body.regression_swivel");
        for (const QString& type : kEstimators) {
            const NodeTypeInfo* pole = registry_.find(type);
            QVERIFY(regression && pole);
            QVERIFY(pole->create);   // no declaration error
            QCOMPARE(portList(pole->inputs), kInputs);
            QCOMPARE(portList(pole->outputs), kOutputs);
            QCOMPARE(pole->version, 1);
        }
        const NodeTypeInfo* pole = registry_.find("body.pole_swivel");
        QCOMPARE(portList(regression->inputs), kInputs);
        QCOMPARE(portList(regression->outputs), kOutputs);
        QCOMPARE(portList(pole->inputs), portList(regression->inputs));
        QCOMPARE(portList(pole->outputs), portList(regression->outputs));
        // Type ids too (the names above come from them).
        for (std::size_t i = 0; i < pole->inputs.size(); ++i)
            QCOMPARE(pole->inputs[i].type, regression->inputs[i].type);
        for (std::size_t i = 0; i < pole->outputs.size(); ++i)
            QCOMPARE(pole->outputs[i].type, regression->outputs[i].type);
        // Adding ports is no parameter-layout change: both stay at version 1.
        QCOMPARE(regression->version, 1);
        QCOMPARE(pole->version, 1);
    }

    // Each estimator's description of an input it ignores says so; of one it reads,
    // not.
    void unreadInputsSaySo()
    {
        auto description = [this](const QString& type, const QString& port) {
            const NodeTypeInfo* t = registry_.find(type);
            return t->inputs[std::size_t(t->inputIndex(port))].description;
        };
        const QStringList regressionReads{"upper_state", "upper_travel", "lower_state", "lower_travel",
                                          "shoulder",    "waist",        "tool"};
        const QStringList poleReads{"shoulder",       "waist",          "left_hand", "right_hand", "left_foot",
                                    "right_foot",     "body",           "left_shoulder", "right_shoulder", "left_hip",
                                    "right_hip",      "left_foot_frame", "right_foot_frame"};
        for (const auto& [port, type] : kInputs) {
            QCOMPARE(description("body.regression_swivel", port).contains("Not read"), !regressionReads.contains(port));
            QCOMPARE(description("body.pole_swivel", port).contains("Not read"), !poleReads.contains(port));
        }
        QStringList learnedReads = poleReads;
        learnedReads << "tool" << "left_foot_frame" << "right_foot_frame";
        for (const auto& [port, type] : kInputs)
            QCOMPARE(description("body.learned_swivel", port).contains("Not read"), !learnedReads.contains(port));
    }

    // A swivel node of either kind, whatever of the interface is wired, can be
    // replaced by the other (and not by an unrelated type).
    void eachReplacesTheOtherWithEverythingWired()
    {
        for (const QString& from : kEstimators) {
            GraphDocument doc(registry_);
            const NodeId n = doc.addNode(from, "swivel");
            // A source for every input, a sink on every output.
            for (const auto& [port, type] : kInputs) {
                const QString srcType = type == "Scalar" ? "const.scalar"
                                      : type == "Vec3"   ? "const.vec3"
                                                         : QString();
                if (srcType.isEmpty())
                    continue;   // State, Transform, Body: wired below from pipeline nodes
                const NodeId src = doc.addNode(srcType);
                const NodeTypeInfo* t = doc.typeOf(src);
                QVERIFY2(doc.connectPorts({src, t->outputs[0].name, n, port}).ok(), qPrintable(port));
            }
            const NodeId perf = doc.addNode("body.performer");
            QVERIFY(doc.connectPorts({perf, "body", n, "body"}).ok());
            const NodeId seg = doc.addNode("body.segment");
            for (const char* port : {"shoulder", "waist", "tool", "left_foot_frame", "right_foot_frame"})
                QVERIFY(doc.connectPorts({seg, "segment", n, port}).ok());
            const NodeId yaw = doc.addNode("body.yaw_state");
            QVERIFY(doc.connectPorts({yaw, "state", n, "upper_state"}).ok());
            QVERIFY(doc.connectPorts({yaw, "state", n, "lower_state"}).ok());
            for (const auto& [port, type] : kOutputs) {
                const NodeId sink = doc.addNode("test.sink");
                QVERIFY(doc.connectPorts({n, port, sink, "x"}).ok());
            }
            int wiredInputs = 0;
            for (const Link& l : doc.links())
                wiredInputs += l.toNode == n;
            QCOMPARE(wiredInputs, int(kInputs.size()));
            QStringList others = kEstimators;
            others.removeAll(from);
            QStringList offered = doc.replacementTypes(n);
            offered.sort();
            others.sort();
            QCOMPARE(offered, others);
            for (const QString& to : others) {
                const int links = int(doc.links().size());
                QString why;
                QVERIFY2(doc.replaceNode(n, to, &why), qPrintable(why));
                QCOMPARE(doc.node(n)->type, to);
                QCOMPARE(int(doc.links().size()), links);
                QVERIFY(doc.replacementTypes(n).contains(from));
                doc.undoStack()->undo();
                QCOMPARE(doc.node(n)->type, from);
            }
        }
    }

    // In every example graph with a swivel estimator: its effector targets and body
    // come from where the IK nodes' do, each estimator replaces the other there
    // (the whole graph wired as it is), and undo gives the file back byte for byte.
    void everyExampleSwivelTakesTheOtherEstimator()
    {
        const QDir dir(KG_SOURCE_DIR "/examples/graphs");
        int pipelines = 0;
        for (const QString& file : dir.entryList({"*.kgraph"}, QDir::Files, QDir::Name)) {
            GraphDocument doc(registry_);
            QVERIFY2(loadGraph(dir.filePath(file), doc).ok, qPrintable(file));
            for (NodeId n : doc.nodeIds()) {
                const QString type = doc.node(n)->type;
                if (!kEstimators.contains(type))
                    continue;
                ++pipelines;
                const QString where = file + ": " + doc.node(n)->name;
                // The UA outputs drive the IK nodes; each IK's target and body drive
                // the swivel's input of its limb.
                const QStringList targets{"left_hand", "right_hand", "left_foot", "right_foot"};
                int iks = 0;
                for (const Link& l : doc.links()) {
                    if (l.fromNode != n || doc.node(l.toNode)->type != "body.two_bone_ik" || l.toPort != "ua")
                        continue;
                    const int limb = int(QStringList{"left_arm", "right_arm", "left_leg", "right_leg"}.indexOf(l.fromPort));
                    QVERIFY2(limb >= 0, qPrintable(where));
                    QCOMPARE(doc.paramValue(l.toNode, "limb").toString(), l.fromPort);
                    const auto target = driver(doc, l.toNode, "target");
                    QVERIFY2(target && driver(doc, n, targets[limb]) == target, qPrintable(where + "." + targets[limb]));
                    const auto body = driver(doc, l.toNode, "body");
                    QVERIFY2(body && driver(doc, n, "body") == body, qPrintable(where + ".body"));
                    ++iks;
                }
                QCOMPARE(iks, 4);
                const QString other = type == kEstimators[0] ? kEstimators[2] : kEstimators[0];
                QVERIFY2(doc.replacementTypes(n).contains(other), qPrintable(where));
                const QByteArray before = graphToJson(doc);
                const int links = int(doc.links().size());
                QString why;
                QVERIFY2(doc.replaceNode(n, other, &why), qPrintable(where + ": " + why));
                QCOMPARE(int(doc.links().size()), links);
                QVERIFY2(doc.replacementTypes(n).contains(type), qPrintable(where));
                doc.undoStack()->undo();
                QCOMPARE(graphToJson(doc), before);
            }
        }
        QVERIFY(pipelines >= 7);
    }

    // sword-fitted.kgraph's swivel replaced by a pole swivel gives, frame by frame,
    // what a pole swivel gave on that graph before the shared interface (the golden
    // file: kinegraph-cli run at 1f05088, the pole wired by hand as eval's heuristic
    // baseline wires it, 600 frames at 60 Hz).
    void poleOnTheExampleGivesWhatItGaveBefore()
    {
        QFile golden(KG_SOURCE_DIR "/tests/golden/sword-fitted.pole_swivel.csv");
        QVERIFY(golden.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList lines = QString::fromUtf8(golden.readAll()).split('\n', Qt::SkipEmptyParts);
        const QStringList limbs{"left_arm", "right_arm", "left_leg", "right_leg"};
        QCOMPARE(lines.first(), QStringLiteral("frame,time,swivel.left_arm,swivel.right_arm,swivel.left_leg,swivel.right_leg"));
        const int frames = int(lines.size()) - 1;
        QCOMPARE(frames, 600);

        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-fitted.kgraph", doc).ok);
        const NodeId swivel = doc.findNode("swivel");
        QVERIFY(doc.replaceNode(swivel, "body.pole_swivel"));
        ProbeSet probes;
        std::vector<std::shared_ptr<ProbeRing>> rings;
        for (const QString& limb : limbs)
            rings.push_back(probes.add(swivel, limb, typeId<Scalar>(), std::size_t(frames)));
        auto upper = probes.add(swivel, "upper_blend", typeId<Scalar>(), std::size_t(frames));
        auto lower = probes.add(swivel, "lower_blend", typeId<Scalar>(), std::size_t(frames));
        Scheduler s;
        s.submit(test::compileOrFail(doc, &probes, 60.0));
        QCOMPARE(s.runOffline(frames, 60.0), std::int64_t(frames));
        std::vector<std::vector<double>> got(limbs.size());
        for (std::size_t l = 0; l < rings.size(); ++l)
            rings[l]->drain([&](std::int64_t, double, const void* v) { got[l].push_back(*static_cast<const double*>(v)); });
        double largest = 0.0;
        for (int f = 0; f < frames; ++f) {
            const QStringList cells = lines[f + 1].split(',');
            QCOMPARE(cells.size(), 2 + limbs.size());
            QCOMPARE(cells[0].toInt(), f);
            for (qsizetype l = 0; l < limbs.size(); ++l) {
                QCOMPARE(got[size_t(l)].size(), std::size_t(frames));
                const double want = cells[2 + l].toDouble(), have = got[size_t(l)][size_t(f)];
                largest = std::max(largest, std::abs(want - have));
                QVERIFY2(std::abs(want - have) <= 1e-9,
                         qPrintable(QString("frame %1 %2: %3, before %4").arg(f).arg(limbs[l]).arg(have, 0, 'g', 17).arg(want, 0, 'g', 17)));
            }
        }
        qInfo("largest difference from the golden file: %g deg", largest);
        // Nothing was replaced at run time: no hand-over blend, settled throughout.
        for (const auto& ring : {upper, lower})
            ring->drain([&](std::int64_t, double, const void* v) { QCOMPARE(*static_cast<const double*>(v), 1.0); });
    }
};

QTEST_GUILESS_MAIN(TestSwivelInterface)
#include "tst_swivel_interface.moc"
