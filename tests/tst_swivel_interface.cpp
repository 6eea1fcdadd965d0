// The swivel estimators' one port interface (nodes/body/swivel_estimator.h):
// body.regression_swivel and body.pole_swivel declare the same inputs and outputs
// (names, value types, order), so the editor's Replace-with offers each for the
// other whatever is wired; each says which inputs it does not read. The pole
// swivel's blend outputs show its hand-over blend (1 when it replaced nothing).
#include "graph/graph_file.h"
#include "graph/scheduler.h"
#include "support/test_nodes.h"

#include <QTest>

using namespace kg;

namespace {

const QStringList kEstimators{"body.regression_swivel", "body.pole_swivel"};

// The interface, as the issue states it: name and value type, in order.
const QList<QPair<QString, QString>> kInputs{
    {"upper_state", "State"},    {"upper_travel", "Scalar"},  {"lower_state", "State"},  {"lower_travel", "Scalar"},
    {"shoulder", "Transform"},   {"waist", "Transform"},      {"tool", "Transform"},     {"left_hand", "Vec3"},
    {"right_hand", "Vec3"},      {"left_foot", "Vec3"},       {"right_foot", "Vec3"},    {"body", "Body"},
    {"left_shoulder", "Vec3"},   {"right_shoulder", "Vec3"},  {"left_hip", "Vec3"},      {"right_hip", "Vec3"}};
const QList<QPair<QString, QString>> kOutputs{{"left_arm", "Scalar"},  {"right_arm", "Scalar"},
                                              {"left_leg", "Scalar"},  {"right_leg", "Scalar"},
                                              {"upper_blend", "Scalar"}, {"lower_blend", "Scalar"}};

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
        const NodeTypeInfo* pole = registry_.find("body.pole_swivel");
        QVERIFY(regression && pole);
        QVERIFY(regression->create && pole->create);   // no declaration error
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
        const QStringList poleReads{"shoulder",   "waist", "left_hand",     "right_hand",     "left_foot", "right_foot",
                                    "body",       "left_shoulder", "right_shoulder", "left_hip", "right_hip"};
        for (const auto& [port, type] : kInputs) {
            QCOMPARE(description("body.regression_swivel", port).contains("Not read"), !regressionReads.contains(port));
            QCOMPARE(description("body.pole_swivel", port).contains("Not read"), !poleReads.contains(port));
        }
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
            for (const char* port : {"shoulder", "waist", "tool"})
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
            const QString to = from == kEstimators[0] ? kEstimators[1] : kEstimators[0];
            QCOMPARE(doc.replacementTypes(n), QStringList{to});
            const int links = int(doc.links().size());
            QString why;
            QVERIFY2(doc.replaceNode(n, to, &why), qPrintable(why));
            QCOMPARE(doc.node(n)->type, to);
            QCOMPARE(int(doc.links().size()), links);
            QCOMPARE(doc.replacementTypes(n), QStringList{from});
        }
    }
};

QTEST_GUILESS_MAIN(TestSwivelInterface)
#include "tst_swivel_interface.moc"
