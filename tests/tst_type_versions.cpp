// Node type versions in graph files: old parameters upgraded on load, newer versions
// and failed upgrades refused with the file, JSON path, node and both versions, an
// unknown type's version kept for saving, version 1 left out of the file.
#include "graph/graph_file.h"
#include "support/test_nodes.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

namespace kg {
namespace {

QByteArray graphJson(const QByteArray& nodes)
{
    return R"({"format": "kinegraph-graph", "version": 1, "nodes": )" + nodes + R"(, "links": [], "layout": {}})";
}

QJsonObject savedNode(const GraphDocument& doc, int index)
{
    return QJsonDocument::fromJson(graphToJson(doc)).object().value("nodes").toArray().at(index).toObject();
}

} // namespace

class TestTypeVersions : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase()
    {
        test::registerTestNodes(registry_);
        test::registerVersionedTestNodes(registry_);
        QCOMPARE(registry_.find("test.gain")->version, 2);
        // The same type without an upgrade hook.
        NodeTypeInfo noHook = *registry_.find("test.gain");
        noHook.typeName = "test.gain_nohook";
        noHook.upgrade = {};
        QVERIFY(registry_.add(noHook));
    }

    void oldVersionIsUpgradedBeforeValidation_data()
    {
        QTest::addColumn<QByteArray>("versionKey");
        QTest::newRow("absent means 1") << QByteArray();
        QTest::newRow("explicit 1") << QByteArray(R"("typeVersion": 1, )");
    }

    void oldVersionIsUpgradedBeforeValidation()
    {
        QFETCH(QByteArray, versionKey);
        GraphDocument doc(registry_);
        // "percent" is not a parameter of version 2: without the upgrade it would be a
        // warning and the gain would stay at its default.
        const GraphLoadResult r = loadGraphFromJson(
            graphJson(R"([{"id": 1, "type": "test.gain", "name": "g", )" + versionKey
                      + R"("params": {"percent": 250, "bias": 1}}])"),
            "old.kgraph", doc);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        QVERIFY2(r.warnings.isEmpty(), qPrintable(r.warnings.isEmpty() ? QString() : r.warnings.first().text()));
        const NodeRecord* g = doc.node(1);
        QCOMPARE(g->typeVersion, 2);
        QCOMPARE(g->params.keys(), (QStringList{"bias", "gain"}));
        QCOMPARE(doc.paramValue(1, "gain").toDouble(), 2.5);
        QCOMPARE(doc.paramValue(1, "bias").toDouble(), 1.0);
        // Saved in the current version's form.
        const QJsonObject saved = savedNode(doc, 0);
        QCOMPARE(saved.value("typeVersion").toInt(), 2);
        QCOMPARE(saved.value("params").toObject().value("gain").toDouble(), 2.5);
        QVERIFY(!saved.value("params").toObject().contains("percent"));
        GraphDocument again(registry_);
        QVERIFY(loadGraphFromJson(graphToJson(doc), "again.kgraph", again).ok);
        QCOMPARE(graphToJson(again), graphToJson(doc));
    }

    void upgradedValuesAreStillChecked()
    {
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraphFromJson(
            graphJson(R"([{"id": 1, "type": "test.gain", "name": "g", "params": {"percent": 50, "extra": 1}}])"),
            "old.kgraph", doc);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        QCOMPARE(r.warnings.size(), 1);   // "extra" is no parameter of either version
        QCOMPARE(r.warnings[0].jsonPath, QStringLiteral("$.nodes[0].params.extra"));
        QCOMPARE(doc.paramValue(1, "gain").toDouble(), 0.5);
    }

    void newerVersionIsRefused()
    {
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraphFromJson(
            graphJson(R"([{"id": 1, "type": "math.muladd", "name": "m"},
                          {"id": 2, "type": "test.gain", "name": "g", "typeVersion": 3, "params": {"gain": 2}}])"),
            "new.kgraph", doc);
        QVERIFY(!r.ok);
        QCOMPARE(r.errors.size(), 1);
        const GraphFileIssue& e = r.errors[0];
        QCOMPARE(e.file, QStringLiteral("new.kgraph"));
        QCOMPARE(e.jsonPath, QStringLiteral("$.nodes[1].typeVersion"));
        QVERIFY2(e.message.contains("node g (test.gain)"), qPrintable(e.message));
        QVERIFY2(e.message.contains("type version 3") && e.message.contains("version 2"), qPrintable(e.message));
        QVERIFY2(e.text().startsWith("new.kgraph: $.nodes[1].typeVersion: "), qPrintable(e.text()));
        QVERIFY(doc.nodeIds().isEmpty());   // a failed load leaves the document empty
    }

    void failedUpgradeIsAnError()
    {
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraphFromJson(
            graphJson(R"([{"id": 4, "type": "test.gain", "name": "g", "params": {"percent": "lots"}}])"), "bad.kgraph",
            doc);
        QVERIFY(!r.ok);
        QCOMPARE(r.errors.size(), 1);
        const GraphFileIssue& e = r.errors[0];
        QCOMPARE(e.jsonPath, QStringLiteral("$.nodes[0].params"));
        QVERIFY2(e.message.contains("node g (test.gain)"), qPrintable(e.message));
        QVERIFY2(e.message.contains("from type version 1 to 2"), qPrintable(e.message));
        QVERIFY2(e.message.contains("percent: expected a number"), qPrintable(e.message));   // the hook's reason
        QVERIFY2(e.text().startsWith("bad.kgraph: $.nodes[0].params: "), qPrintable(e.text()));
        QVERIFY(doc.nodeIds().isEmpty());
    }

    void noUpgradeHookLoadsParamsAsWritten()
    {
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraphFromJson(
            graphJson(R"([{"id": 1, "type": "test.gain_nohook", "name": "g", "params": {"gain": 3}}])"), "a.kgraph",
            doc);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        QCOMPARE(doc.node(1)->typeVersion, 2);
        QCOMPARE(doc.paramValue(1, "gain").toDouble(), 3.0);
    }

    void unknownTypeKeepsItsVersion()
    {
        // Canonical form, so the saved text must be the same JSON.
        const QByteArray json = graphJson(
            R"([{"id": 1, "type": "plugin.fancy", "name": "fancy", "typeVersion": 7, "params": {"k": 1}},
                {"id": 2, "type": "plugin.plain", "name": "plain"}])");
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraphFromJson(json, "plugin.kgraph", doc);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        QCOMPARE(r.warnings.size(), 2);   // the unknown types
        QCOMPARE(doc.node(1)->typeVersion, 7);
        QCOMPARE(doc.node(2)->typeVersion, 1);
        const QJsonValue nodes = QJsonDocument::fromJson(json).object().value("nodes");
        QCOMPARE(QJsonDocument::fromJson(graphToJson(doc)).object().value("nodes"), nodes);
        QCOMPARE(savedNode(doc, 0).value("typeVersion").toInt(), 7);
        QVERIFY(!savedNode(doc, 1).contains("typeVersion"));
    }

    void versionOneIsLeftOut()
    {
        GraphDocument doc(registry_);
        QVERIFY(doc.addNode("math.muladd", "m") != kInvalidNode);
        QVERIFY(doc.addNode("test.gain", "g") != kInvalidNode);
        QCOMPARE(doc.node(2)->typeVersion, 2);
        QVERIFY(!graphToJson(doc).contains("\"typeVersion\": 1"));
        QVERIFY(!savedNode(doc, 0).contains("typeVersion"));
        QCOMPARE(savedNode(doc, 1).value("typeVersion").toInt(), 2);
    }

    void badVersionValues_data()
    {
        QTest::addColumn<QByteArray>("value");
        QTest::newRow("zero") << QByteArray("0");
        QTest::newRow("negative") << QByteArray("-2");
        QTest::newRow("fraction") << QByteArray("1.5");
        QTest::newRow("text") << QByteArray(R"("2")");
    }

    void badVersionValues()
    {
        QFETCH(QByteArray, value);
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraphFromJson(
            graphJson(R"([{"id": 1, "type": "test.gain", "name": "g", "typeVersion": )" + value + "}]"), "v.kgraph",
            doc);
        QVERIFY(!r.ok);
        QCOMPARE(r.errors[0].jsonPath, QStringLiteral("$.nodes[0].typeVersion"));
        QVERIFY2(r.errors[0].message.contains("positive integer"), qPrintable(r.errors[0].message));
    }

    void registryRefusesVersionBelowOne()
    {
        NodeRegistry registry;
        NodeTypeInfo t = *registry_.find("test.gain");
        t.typeName = "test.gain_v0";
        t.version = 0;
        QString why;
        QVERIFY(!registry.add(t, &why));
        QVERIFY2(why.contains("test.gain_v0") && why.contains("version 0"), qPrintable(why));
        QVERIFY(!registry.find("test.gain_v0"));
    }
};

} // namespace kg

QTEST_GUILESS_MAIN(kg::TestTypeVersions)
#include "tst_type_versions.moc"
