// Graph files: save/load round trip, every load error with its JSON path, unknown
// node types and parameters, and atomic saving.
#include "graph/compiler.h"
#include "graph/graph_file.h"
#include "graph/graph_rate.h"
#include "graph/params.h"
#include "support/test_nodes.h"

#include <QDir>
#include <cmath>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

namespace kg {
namespace {

// A complete version-1 document around the given nodes, links and layout texts.
QByteArray graphJson(const QByteArray& nodes, const QByteArray& links = "[]", const QByteArray& layout = "{}")
{
    return R"({"format": "kinegraph-graph", "version": 1, "nodes": )" + nodes + R"(, "links": )" + links
        + R"(, "layout": )" + layout + "}";
}

QByteArray linkJson(int from, const char* fromPort, int to, const char* toPort)
{
    return QStringLiteral(R"({"from": {"node": %1, "port": "%2"}, "to": {"node": %3, "port": "%4"}})")
        .arg(from)
        .arg(QLatin1String(fromPort))
        .arg(to)
        .arg(QLatin1String(toPort))
        .toUtf8();
}

// Two math.muladd nodes (ids 1, 2: Scalar a, b, c -> out), for link errors.
const QByteArray kTwoMulAdds =
    R"([{"id": 1, "type": "math.muladd", "name": "m1"}, {"id": 2, "type": "math.muladd", "name": "m2"}])";

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool isEmpty(const GraphDocument& doc)
{
    return doc.nodeIds().isEmpty() && doc.links().isEmpty() && doc.layout().positions.isEmpty()
        && doc.comments().isEmpty() && doc.probes().isEmpty();
}

} // namespace

class TestGraphFile : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void roundTripKeepsEverything();
    void loadErrors_data();
    void loadErrors();
    void generatedNamesAvoidNamesClaimedLater();
    void probesOnMissingNodesOrPortsAreWarnings();
    void failedLoadClearsPreviousContents();
    void unknownNodeTypeIsKept();
    void unknownParameterIsAWarning();
    void loadMissingFileNamesPath();
    void saveIntoMissingDirectoryFails();
    void failedSaveKeepsOldFile();
    void saveElsewhereRebasesRelativeFilePaths();
    void rateIsSavedAndChecked();

private:
    NodeRegistry registry_;
};

void TestGraphFile::roundTripKeepsEverything()
{
    GraphDocument doc(registry_);
    QVERIFY(test::buildGraph(doc,
                             "osc=time.oscillator waist=transform.compose apply=transform.apply offset=const.vec3 "
                             "chan=transform.decompose diff=math.scalar",
                             {"osc.value->waist.ry", "waist.out->apply.transform", "offset.value->apply.p",
                              "waist.out->chan.in", "chan.ry->diff.a", "osc.value->diff.b"}));
    const NodeId osc = doc.findNode("osc"), waist = doc.findNode("waist"), offset = doc.findNode("offset");
    const NodeId diff = doc.findNode("diff");
    QVERIFY(doc.setParam(osc, "waveform", "triangle"));          // enum
    QVERIFY(doc.setParam(osc, "frequency", 0.25));               // scalar
    QVERIFY(doc.setParam(osc, "phase", -45.5));
    QVERIFY(doc.setParam(waist, "tz", 0.1));
    QVERIFY(doc.setParam(offset, "value", QVariantList{0.5, -1.25, 3.0}));   // vec3
    QVERIFY(doc.setParam(diff, "op", "subtract"));
    QVERIFY(doc.moveNodes({{osc, QPointF(0, 120)}}));
    QVERIFY(doc.moveNodes({{waist, QPointF(240.5, -40)}, {diff, QPointF(720, 40.25)}}));
    QCOMPARE(doc.addComment({QStringLiteral("Yaw check: \"quoted\", ünïcode"), QRectF(-20, -60, 800, 40.5)}), 0);
    QVERIFY(doc.addProbe(diff, "out"));
    QVERIFY(doc.addProbe(osc, "value"));
    QVERIFY(doc.addProbe(diff, "out"));   // kept once
    QVERIFY(!doc.undoStack()->isClean());

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("round.kgraph");
    QString error;
    QVERIFY2(saveGraph(path, doc, &error), qPrintable(error));
    QVERIFY(doc.undoStack()->isClean());   // saved

    GraphDocument loaded(registry_);
    const GraphLoadResult r = loadGraph(path, loaded);
    QVERIFY2(r.ok, qPrintable(r.errorText()));
    QVERIFY(r.warnings.isEmpty());
    QCOMPARE(loaded.undoStack()->count(), 0);   // a loaded file is not an edit
    QVERIFY(loaded.undoStack()->isClean());

    QCOMPARE(loaded.nodeIds(), doc.nodeIds());
    for (NodeId id : doc.nodeIds()) {
        QCOMPARE(loaded.node(id)->type, doc.node(id)->type);
        QCOMPARE(loaded.node(id)->name, doc.node(id)->name);
        QCOMPARE(loaded.node(id)->params, doc.node(id)->params);
    }
    QCOMPARE(loaded.paramValue(osc, "waveform").toString(), QStringLiteral("triangle"));
    QCOMPARE(loaded.paramValue(osc, "phase").toDouble(), -45.5);
    QCOMPARE(loaded.paramValue(offset, "value").toList(), (QVariantList{0.5, -1.25, 3.0}));
    QCOMPARE(loaded.links().size(), doc.links().size());
    QVERIFY(loaded.links() == doc.links());
    QCOMPARE(loaded.layout().positions, doc.layout().positions);
    QCOMPARE(loaded.comments().size(), 1);
    QCOMPARE(loaded.comments()[0].text, doc.comments()[0].text);
    QCOMPARE(loaded.comments()[0].rect, doc.comments()[0].rect);
    QCOMPARE(loaded.probes(), (QList<ProbeRef>{{diff, "out"}, {osc, "value"}}));
    QCOMPARE(loaded.nextId(), doc.nextId());   // new nodes never reuse a loaded id

    // Saving what was loaded gives the same bytes: the format is canonical.
    const QString again = dir.filePath("again.kgraph");
    QVERIFY2(saveGraph(again, loaded, &error), qPrintable(error));
    const QByteArray first = readAll(path);
    QVERIFY(!first.isEmpty());
    QCOMPARE(readAll(again), first);
    QCOMPARE(graphToJson(loaded), first);
}

void TestGraphFile::loadErrors_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("path");      // JSON path of the first error
    QTest::addColumn<QString>("message");   // a substring of its message

    const QByteArray osc = R"([{"id": 1, "type": "time.oscillator", "name": "osc", "params": )";
    const QByteArray compose = R"({"id": 3, "type": "transform.compose", "name": "waist"})";
    const QByteArray withCompose = kTwoMulAdds.chopped(1) + ", " + compose + "]";

    QTest::newRow("invalid JSON") << QByteArray("{\n  \"format\": \"kinegraph-graph\",\n  \"version\": 1,,\n}")
                                  << "$" << "line 3, column";
    QTest::newRow("empty file") << QByteArray() << "$" << "not valid JSON";
    QTest::newRow("top level array") << QByteArray("[1, 2]") << "$" << "expected a JSON object";
    QTest::newRow("missing format") << QByteArray(R"({"version": 1, "nodes": []})") << "$.format"
                                    << "not a Kinegraph graph file";
    QTest::newRow("wrong format") << QByteArray(R"({"format": "other", "version": 1, "nodes": []})") << "$.format"
                                  << "kinegraph-graph";
    QTest::newRow("missing version") << QByteArray(R"({"format": "kinegraph-graph", "nodes": []})") << "$.version"
                                     << "positive integer";
    QTest::newRow("version as text") << QByteArray(R"({"format": "kinegraph-graph", "version": "1", "nodes": []})")
                                     << "$.version" << "positive integer";
    QTest::newRow("version 0") << QByteArray(R"({"format": "kinegraph-graph", "version": 0, "nodes": []})")
                               << "$.version" << "positive integer";
    QTest::newRow("version 1.5") << QByteArray(R"({"format": "kinegraph-graph", "version": 1.5, "nodes": []})")
                                 << "$.version" << "positive integer";
    QTest::newRow("newer version") << QByteArray(R"({"format": "kinegraph-graph", "version": 99, "nodes": []})")
                                   << "$.version" << "newer Kinegraph (graph format version 99; this build reads up "
                                                     "to version 1)";
    QTest::newRow("missing nodes") << QByteArray(R"({"format": "kinegraph-graph", "version": 1})") << "$.nodes"
                                   << "expected an array";
    QTest::newRow("nodes not an array") << graphJson("{}") << "$.nodes" << "expected an array";
    QTest::newRow("node not an object") << graphJson("[5]") << "$.nodes[0]" << "expected a node object";
    QTest::newRow("missing id") << graphJson(R"([{"type": "math.muladd"}])") << "$.nodes[0].id"
                                << "positive integer id";
    QTest::newRow("id 0") << graphJson(R"([{"id": 0, "type": "math.muladd"}])") << "$.nodes[0].id"
                          << "positive integer id";
    QTest::newRow("id -1") << graphJson(R"([{"id": -1, "type": "math.muladd"}])") << "$.nodes[0].id"
                           << "positive integer id";
    QTest::newRow("id 1.5") << graphJson(R"([{"id": 1.5, "type": "math.muladd"}])") << "$.nodes[0].id"
                            << "positive integer id";
    QTest::newRow("id as text") << graphJson(R"([{"id": "1", "type": "math.muladd"}])") << "$.nodes[0].id"
                                << "positive integer id";
    QTest::newRow("duplicate id") << graphJson(R"([{"id": 4, "type": "math.muladd"}, {"id": 4, "type": "math.unary"}])")
                                  << "$.nodes[1].id" << "id 4 is used by another node";
    QTest::newRow("missing type") << graphJson(R"([{"id": 1, "name": "m"}])") << "$.nodes[0].type"
                                  << "expected a node type name";
    QTest::newRow("type not text") << graphJson(R"([{"id": 1, "type": 7}])") << "$.nodes[0].type"
                                   << "expected a node type name";
    QTest::newRow("duplicate name")
        << graphJson(R"([{"id": 1, "type": "math.muladd", "name": "m"}, {"id": 2, "type": "math.unary", "name": "m"}])")
        << "$.nodes[1].name" << "name 'm' is used by another node";
    QTest::newRow("params not an object") << graphJson(osc + "[1, 2]}]") << "$.nodes[0].params"
                                          << "expected an object of parameter values";
    QTest::newRow("text for a scalar") << graphJson(osc + R"({"amplitude": "loud"}}])") << "$.nodes[0].params.amplitude"
                                       << "expected a number, got the string \"loud\"";
    QTest::newRow("phase out of range") << graphJson(osc + R"({"phase": 999}}])") << "$.nodes[0].params.phase"
                                        << "999 is outside the range [-360, 360] deg";
    QTest::newRow("bad enum value") << graphJson(osc + R"({"waveform": "wobble"}}])") << "$.nodes[0].params.waveform"
                                    << "expected one of sine, square, triangle, saw, got 'wobble'";
    QTest::newRow("bad vec3")
        << graphJson(R"([{"id": 1, "type": "const.vec3", "name": "v", "params": {"value": [1, 2]}}])")
        << "$.nodes[0].params.value" << "three numbers";
    QTest::newRow("links not an array") << graphJson(kTwoMulAdds, "{}") << "$.links" << "expected an array of links";
    QTest::newRow("link not an object") << graphJson(kTwoMulAdds, "[3]") << "$.links[0]" << "expected a link object";
    QTest::newRow("link end not an object")
        << graphJson(kTwoMulAdds, R"([{"from": 1, "to": {"node": 2, "port": "a"}}])") << "$.links[0].from"
        << "expected {\"node\": id, \"port\": name}";
    QTest::newRow("link from missing node") << graphJson(kTwoMulAdds, "[" + linkJson(9, "out", 2, "a") + "]")
                                            << "$.links[0].from.node" << "no node with id 9";
    QTest::newRow("link to missing node") << graphJson(kTwoMulAdds, "[" + linkJson(1, "out", 8, "a") + "]")
                                          << "$.links[0].to.node" << "no node with id 8";
    QTest::newRow("link node id as text")
        << graphJson(kTwoMulAdds, R"([{"from": {"node": "1", "port": "out"}, "to": {"node": 2, "port": "a"}}])")
        << "$.links[0].from.node" << "expected a node id";
    QTest::newRow("link without port")
        << graphJson(kTwoMulAdds, R"([{"from": {"node": 1}, "to": {"node": 2, "port": "a"}}])")
        << "$.links[0].from.port" << "expected a port name";
    QTest::newRow("unknown output port") << graphJson(kTwoMulAdds, "[" + linkJson(1, "nope", 2, "a") + "]")
                                         << "$.links[0]" << "unknown port: m1.nope: no such output on m1 (math.muladd)";
    QTest::newRow("unknown input port") << graphJson(kTwoMulAdds, "[" + linkJson(1, "out", 2, "zz") + "]")
                                        << "$.links[0]" << "unknown port: m2.zz: no such input on m2 (math.muladd)";
    QTest::newRow("link to itself") << graphJson(kTwoMulAdds, "[" + linkJson(1, "out", 1, "a") + "]") << "$.links[0]"
                                    << "same node";
    QTest::newRow("transform into scalar") << graphJson(withCompose, "[" + linkJson(3, "out", 1, "a") + "]")
                                           << "$.links[0]" << "type mismatch: m1.a takes Scalar, but waist.out is Transform";
    QTest::newRow("cycle") << graphJson(kTwoMulAdds, "[" + linkJson(1, "out", 2, "a") + ", " + linkJson(2, "out", 1, "b")
                                                         + "]")
                           << "$.links[1]" << "cycle";
    QTest::newRow("input driven twice")
        << graphJson(withCompose, "[" + linkJson(1, "out", 3, "tx") + ", " + linkJson(2, "out", 3, "tx") + "]")
        << "$.links[1]" << "input already driven: waist.tx is already driven by m1.out";
    QTest::newRow("duplicate link")
        << graphJson(kTwoMulAdds, "[" + linkJson(1, "out", 2, "a") + ", " + linkJson(1, "out", 2, "a") + "]")
        << "$.links[1]" << "already driven";
    QTest::newRow("layout not an object") << graphJson(kTwoMulAdds, "[]", "[]") << "$.layout" << "expected an object";
    QTest::newRow("position of one number") << graphJson(kTwoMulAdds, "[]", R"({"nodes": {"2": [5]}})")
                                            << "$.layout.nodes.2" << "expected [x, y]";
    QTest::newRow("position with text") << graphJson(kTwoMulAdds, "[]", R"({"nodes": {"1": ["x", 0]}})")
                                        << "$.layout.nodes.1" << "expected [x, y]";
    QTest::newRow("position not an array") << graphJson(kTwoMulAdds, "[]", R"({"nodes": {"1": {"x": 0, "y": 0}}})")
                                           << "$.layout.nodes.1" << "expected [x, y]";
    QTest::newRow("comment text not text")
        << graphJson(kTwoMulAdds, "[]", R"({"comments": [{"text": 5, "rect": [0, 0, 10, 10]}]})")
        << "$.layout.comments[0]" << "expected {\"text\"";
    QTest::newRow("comment rect too short")
        << graphJson(kTwoMulAdds, "[]", R"({"comments": [{"text": "hi", "rect": [0, 0, 10]}]})")
        << "$.layout.comments[0]" << "rect";
    QTest::newRow("comment not an object") << graphJson(kTwoMulAdds, "[]", R"({"comments": ["hi"]})")
                                           << "$.layout.comments[0]" << "expected {\"text\"";
    QTest::newRow("comment rect with text")
        << graphJson(kTwoMulAdds, "[]", R"({"comments": [{"text": "hi", "rect": [0, "top", 10, 10]}]})")
        << "$.layout.comments[0]" << "rect";
    QTest::newRow("positions not an object") << graphJson(kTwoMulAdds, "[]", R"({"nodes": [[0, 0]]})")
                                             << "$.layout.nodes" << "expected an object";
    QTest::newRow("probes not an array") << graphJson(kTwoMulAdds, "[]", R"({"probes": {"node": 1}})")
                                         << "$.layout.probes" << "expected an array";
    QTest::newRow("probe without a port") << graphJson(kTwoMulAdds, "[]", R"({"probes": [{"node": 1}]})")
                                          << "$.layout.probes[0]" << "expected {\"node\": id, \"port\"";
    QTest::newRow("comments not an array") << graphJson(kTwoMulAdds, "[]", R"({"comments": {"text": "hi"}})")
                                           << "$.layout.comments" << "expected an array";
    QTest::newRow("name not text") << graphJson(R"([{"id": 1, "type": "math.muladd", "name": 5}])")
                                   << "$.nodes[0].name" << "expected a node name";
    QTest::newRow("name --set cannot address") << graphJson(R"([{"id": 1, "type": "math.muladd", "name": "a.b"}])")
                                               << "$.nodes[0].name" << "not a valid node name";
    QTest::newRow("version beyond int range")
        << QByteArray(R"({"format": "kinegraph-graph", "version": 2147483648, "nodes": []})") << "$.version"
        << "newer Kinegraph (graph format version 2147483648";
}

// A node without a name gets a generated one that never takes a name a later node
// of the file claims.
void TestGraphFile::probesOnMissingNodesOrPortsAreWarnings()
{
    GraphDocument doc(registry_);
    const GraphLoadResult r = loadGraphFromJson(
        graphJson(kTwoMulAdds, "[]", R"({"probes": [{"node": 7, "port": "out"}, {"node": 2, "port": "nope"}, {"node": 1, "port": "out"}]})"),
        "p.kgraph", doc);
    QVERIFY2(r.ok, qPrintable(r.errorText()));
    QCOMPARE(r.warnings.size(), 2);
    QCOMPARE(r.warnings[0].jsonPath, QStringLiteral("$.layout.probes[0]"));
    QVERIFY(r.warnings[1].message.contains("no output 'nope'"));
    // The unknown port is kept (a plugin may add it); the missing node's probe is not.
    QCOMPARE(doc.probes(), (QList<ProbeRef>{{2, "nope"}, {1, "out"}}));
    // Removing a node removes its probes.
    QVERIFY(doc.removeNode(1));
    QCOMPARE(doc.probes(), (QList<ProbeRef>{{2, "nope"}}));
}

void TestGraphFile::generatedNamesAvoidNamesClaimedLater()
{
    GraphDocument doc(registry_);
    const GraphLoadResult r = loadGraphFromJson(
        graphJson(R"([{"id": 1, "type": "math.muladd"}, {"id": 2, "type": "math.muladd", "name": "muladd1"}])"),
        "names.kgraph", doc);
    QVERIFY2(r.ok, qPrintable(r.errorText()));
    QCOMPARE(doc.node(2)->name, QString("muladd1"));
    QCOMPARE(doc.node(1)->name, QString("muladd2"));
}

void TestGraphFile::loadErrors()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, path);
    QFETCH(QString, message);

    GraphDocument doc(registry_);
    const QString file = QStringLiteral("broken.kgraph");
    const GraphLoadResult r = loadGraphFromJson(json, file, doc);
    QVERIFY(!r.ok);
    QVERIFY(!r.errors.isEmpty());
    const GraphFileIssue& e = r.errors.first();
    QCOMPARE(e.file, file);
    QCOMPARE(e.jsonPath, path);
    QVERIFY2(e.message.contains(message), qPrintable(e.message));
    QVERIFY2(e.text().startsWith(file + ": " + path + ": "), qPrintable(e.text()));
    QVERIFY2(r.errorText().startsWith(file + ": "), qPrintable(r.errorText()));
    for (const GraphFileIssue& other : r.errors)
        QVERIFY2(other.text().startsWith(file + ": "), qPrintable(other.text()));
    QVERIFY(isEmpty(doc));
}

void TestGraphFile::failedLoadClearsPreviousContents()
{
    const QByteArray good = graphJson(kTwoMulAdds, "[" + linkJson(1, "out", 2, "a") + "]",
                                      R"({"nodes": {"1": [1, 2]}, "comments": [{"text": "c", "rect": [0, 0, 1, 1]}]})");
    // Errors found after nodes, links and positions were already taken in.
    const QList<QByteArray> bad = {
        graphJson(kTwoMulAdds, "[" + linkJson(1, "out", 2, "a") + ", " + linkJson(1, "nope", 2, "b") + "]"),
        graphJson(kTwoMulAdds, "[" + linkJson(1, "out", 2, "a") + "]",
                  R"({"nodes": {"1": [1, 2]}, "comments": [{"text": "c", "rect": [0, 0, 1, 1]}, {"rect": []}]})"),
        graphJson(R"([{"id": 1, "type": "math.muladd", "name": "m1"}, {"id": 2, "type": "math.muladd", "params": {"b": "x"}}])"),
    };
    for (const QByteArray& json : bad) {
        GraphDocument doc(registry_);
        const GraphLoadResult ok = loadGraphFromJson(good, "good.kgraph", doc);
        QVERIFY2(ok.ok, qPrintable(ok.errorText()));
        QCOMPARE(doc.nodeIds().size(), 2);
        QCOMPARE(doc.comments().size(), 1);

        const GraphLoadResult r = loadGraphFromJson(json, "bad.kgraph", doc);
        QVERIFY(!r.ok);
        QVERIFY(isEmpty(doc));
        QCOMPARE(doc.nextId(), 1);
        QCOMPARE(doc.undoStack()->count(), 0);
    }
}

void TestGraphFile::unknownNodeTypeIsKept()
{
    // Canonical form (as graphToJson writes it), so the text must survive unchanged.
    const QByteArray json = graphJson(
        R"([{"id": 1, "type": "time.clock", "name": "clock"},
            {"id": 2, "type": "plugin.fancy", "name": "fancy",
             "params": {"gain": 2.5, "mode": "wide", "taps": [1, 2, 3], "nested": {"k": true}}},
            {"id": 3, "type": "math.muladd", "name": "m", "params": {"b": 3}}])",
        "[" + linkJson(1, "time", 2, "in") + ", " + linkJson(2, "out", 3, "a") + "]",
        R"({"nodes": {"2": [10, 20]}, "comments": []})");
    GraphDocument doc(registry_);
    const GraphLoadResult r = loadGraphFromJson(json, "plugin.kgraph", doc);
    QVERIFY2(r.ok, qPrintable(r.errorText()));
    QCOMPARE(r.warnings.size(), 1);
    QCOMPARE(r.warnings[0].jsonPath, QStringLiteral("$.nodes[1].type"));
    QVERIFY2(r.warnings[0].message.contains("plugin.fancy"), qPrintable(r.warnings[0].message));
    QVERIFY(r.warnings[0].text().startsWith("plugin.kgraph: $.nodes[1].type: "));

    const NodeRecord* fancy = doc.node(2);
    QVERIFY(fancy);
    QCOMPARE(fancy->type, QStringLiteral("plugin.fancy"));
    QCOMPARE(fancy->name, QStringLiteral("fancy"));
    QVERIFY(!doc.typeOf(2));
    QCOMPARE(fancy->params.value("gain").toDouble(), 2.5);
    QCOMPARE(fancy->params.value("mode").toString(), QStringLiteral("wide"));
    QCOMPARE(fancy->params.value("taps").toList().size(), 3);
    QCOMPARE(doc.links().size(), 2);
    QVERIFY(doc.links().contains(Link{1, "time", 2, "in"}));
    QVERIFY(doc.links().contains(Link{2, "out", 3, "a"}));
    QCOMPARE(doc.position(2), QPointF(10, 20));

    // Nothing lost on saving: the same JSON comes back, and reloading is stable.
    const QByteArray saved = graphToJson(doc);
    QCOMPARE(QJsonDocument::fromJson(saved), QJsonDocument::fromJson(json));
    GraphDocument again(registry_);
    QVERIFY(loadGraphFromJson(saved, "saved.kgraph", again).ok);
    QCOMPARE(graphToJson(again), saved);

    Compiler compiler;
    const CompileResult c = compiler.compile(doc, nullptr, PrepareContext{60.0});
    QVERIFY(!c.ok());
    QVERIFY(!c.plan);
    QCOMPARE(c.errors.first().node, NodeId(2));
    QVERIFY2(c.errors.first().message.contains("fancy") && c.errors.first().message.contains("plugin.fancy"),
             qPrintable(c.errorText()));
}

void TestGraphFile::unknownParameterIsAWarning()
{
    GraphDocument doc(registry_);
    const GraphLoadResult r = loadGraphFromJson(
        graphJson(R"([{"id": 1, "type": "math.muladd", "name": "m", "params": {"b": 2, "bogus": 1}}])"), "p.kgraph",
        doc);
    QVERIFY2(r.ok, qPrintable(r.errorText()));
    QVERIFY(r.errors.isEmpty());
    QCOMPARE(r.warnings.size(), 1);
    QCOMPARE(r.warnings[0].jsonPath, QStringLiteral("$.nodes[0].params.bogus"));
    QVERIFY2(r.warnings[0].message.contains("bogus"), qPrintable(r.warnings[0].message));
    QCOMPARE(doc.paramValue(1, "b").toDouble(), 2.0);
    QVERIFY(!doc.node(1)->params.contains("bogus"));
}

void TestGraphFile::loadMissingFileNamesPath()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("absent.kgraph");
    GraphDocument doc(registry_);
    QVERIFY(test::buildGraph(doc, "m=math.muladd", {}));
    QVERIFY(doc.moveNodes({{1, QPointF(1, 1)}}));
    const GraphLoadResult r = loadGraph(path, doc);
    QVERIFY(!r.ok);
    QCOMPARE(r.errors.size(), 1);
    QCOMPARE(r.errors[0].file, path);
    QVERIFY2(r.errorText().startsWith(path + ": "), qPrintable(r.errorText()));
    QVERIFY2(r.errorText().contains("cannot open"), qPrintable(r.errorText()));
    QVERIFY(isEmpty(doc));
}

void TestGraphFile::saveIntoMissingDirectoryFails()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    GraphDocument doc(registry_);
    QVERIFY(test::buildGraph(doc, "m=math.muladd", {}));
    const QString path = dir.filePath("no/such/dir/g.kgraph");
    QString error;
    QVERIFY(!saveGraph(path, doc, &error));
    QVERIFY2(error.startsWith(path + ": "), qPrintable(error));
    QVERIFY(!QFile::exists(path));
    QVERIFY(!QDir(dir.filePath("no")).exists());
}

void TestGraphFile::failedSaveKeepsOldFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(QDir(dir.path()).mkdir("ro"));
    const QString sub = dir.filePath("ro");
    const QString path = sub + "/g.kgraph";
    GraphDocument doc(registry_);
    QVERIFY(test::buildGraph(doc, "m=math.muladd", {}));
    QString error;
    QVERIFY2(saveGraph(path, doc, &error), qPrintable(error));
    const QByteArray before = readAll(path);
    QVERIFY(!before.isEmpty());

    QVERIFY(test::buildGraph(doc, "u=math.unary", {"m.out->u.x"}));
    QVERIFY(QFile::setPermissions(sub, QFile::ReadOwner | QFile::ExeOwner));
    struct RestoreWritable {
        QString dir;
        ~RestoreWritable() { QFile::setPermissions(dir, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner); }
    } restore{sub};
    {
        QFile probe(sub + "/probe");
        if (probe.open(QIODevice::WriteOnly))
            QSKIP("a read-only directory is still writable here (running as root?)");
    }
    QVERIFY(!saveGraph(path, doc, &error));
    QVERIFY2(error.startsWith(path + ": "), qPrintable(error));
    QCOMPARE(readAll(path), before);
    QCOMPARE(QDir(sub).entryList(QDir::Files | QDir::Hidden), QStringList{"g.kgraph"});   // no temp file left
}


// Save As into another folder: a relative file parameter names the same file from
// there (the editor's Save As of an example pointed nowhere: ../takes/... kept as it
// was). Near: relative; far (more than two folders up): absolute.
void TestGraphFile::saveElsewhereRebasesRelativeFilePaths()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString graphs = dir.filePath("project/graphs");
    QVERIFY(QDir().mkpath(graphs));
    GraphDocument doc(registry_);
    doc.setBaseDirectory(graphs);
    const NodeId rel = doc.addNode("source.take", "rel");
    const NodeId abs = doc.addNode("source.take", "abs");
    const NodeId mem = doc.addNode("source.take", "mem");
    QVERIFY(doc.setParam(rel, "file", "../takes/t.csv"));
    QVERIFY(doc.setParam(abs, "file", dir.filePath("elsewhere/u.csv")));
    QVERIFY(doc.setParam(mem, "file", "memory:take"));
    const QString takeFile = QDir::cleanPath(dir.filePath("project/takes/t.csv"));
    QString error;
    int rebased = -1;
    // The same folder: nothing moves.
    QVERIFY2(saveGraph(graphs + "/g.kgraph", doc, &error, &rebased), qPrintable(error));
    QCOMPARE(rebased, 0);
    QCOMPARE(doc.paramValue(rel, "file").toString(), QString("../takes/t.csv"));
    // One folder down: one more step up, in the file and in the document.
    QVERIFY(QDir().mkpath(graphs + "/sub"));
    QVERIFY2(saveGraph(graphs + "/sub/g.kgraph", doc, &error, &rebased), qPrintable(error));
    QCOMPARE(rebased, 1);
    QCOMPARE(doc.paramValue(rel, "file").toString(), QString("../../takes/t.csv"));
    QCOMPARE(doc.baseDirectory(), graphs + "/sub");
    GraphDocument reopened(registry_);
    QVERIFY(loadGraph(graphs + "/sub/g.kgraph", reopened).ok);
    QCOMPARE(QDir::cleanPath(resolveFilePath(reopened.paramValue(reopened.findNode("rel"), "file").toString(),
                                             reopened.baseDirectory())),
             takeFile);
    QCOMPARE(reopened.paramValue(reopened.findNode("abs"), "file").toString(), dir.filePath("elsewhere/u.csv"));
    QCOMPARE(reopened.paramValue(reopened.findNode("mem"), "file").toString(), QString("memory:take"));
    // Far away: absolute.
    const QString far = dir.filePath("a/b/c");
    QVERIFY(QDir().mkpath(far));
    QVERIFY2(saveGraph(far + "/g.kgraph", doc, &error, &rebased), qPrintable(error));
    QCOMPARE(rebased, 1);
    QCOMPARE(doc.paramValue(rel, "file").toString(), takeFile);
    QVERIFY(doc.undoStack()->isClean());
}

// "rate": saved when the document has one, read back, refused when it is no rate.
void TestGraphFile::rateIsSavedAndChecked()
{
    QTemporaryDir dir;
    GraphDocument doc(registry_);
    QVERIFY(test::buildGraph(doc, "m=math.muladd", {}));
    QVERIFY(!doc.hasRate());
    QCOMPARE(doc.rate(), kDefaultGraphRate);
    QVERIFY(!graphToJson(doc).contains("\"rate\""));   // files without one stay as they were
    QString error;
    QVERIFY(!doc.setRate(0, &error));
    QVERIFY2(error.contains("(0, 10000]"), qPrintable(error));
    QVERIFY(!doc.setRate(std::nan(""), &error));
    QVERIFY(doc.setRate(120));
    QCOMPARE(doc.rate(), 120.0);
    QVERIFY(!doc.undoStack()->isClean());   // a change of the graph, saved with it
    doc.undoStack()->undo();
    QVERIFY(!doc.hasRate());
    doc.undoStack()->redo();
    const QString path = dir.filePath("g.kgraph");
    QVERIFY2(saveGraph(path, doc, &error), qPrintable(error));
    GraphDocument loaded(registry_);
    QVERIFY(loadGraph(path, loaded).ok);
    QCOMPARE(loaded.rate(), 120.0);
    for (const char* bad : {"0", "-5", "\"fast\"", "20000"}) {
        QByteArray text = readAll(path);
        text.replace("\"rate\": 120", QByteArray("\"rate\": ") + bad);
        GraphDocument d(registry_);
        const GraphLoadResult r = loadGraphFromJson(text, "bad.kgraph", d);
        QVERIFY2(!r.ok && r.errorText().contains("$.rate"), qPrintable(QString(bad) + ": " + r.errorText()));
    }
}

} // namespace kg

QTEST_GUILESS_MAIN(kg::TestGraphFile)
#include "tst_graph_file.moc"
