// Graph fragments (copy, paste, duplicate): a fragment holds the chosen nodes in the
// graph-file format with the links among them and their positions and bypass flags;
// pasting adds them in one undo step with new ids and unique names, internal links
// only, positions shifted; a corrupt fragment is refused with its JSON path and
// changes nothing. The whole-graph writer and the fragment writer are one.
#include "graph/graph_file.h"
#include "graph/graph_fragment.h"
#include "support/test_nodes.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <QTest>

using namespace kg;

class TestGraphFragment : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

    // take -> shoulder -> upper_state of sword-paper.kgraph: two links among them, more to
    // the rest of the graph.
    QList<NodeId> chain(const GraphDocument& doc)
    {
        return {doc.findNode("take"), doc.findNode("shoulder"), doc.findNode("upper_state")};
    }

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void fragmentHoldsTheNodesAndTheirInternalLinks()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-paper.kgraph", doc).ok);
        QVERIFY(doc.setBypassed(doc.findNode("upper_state"), true));
        const QJsonObject f = graphFragmentToJson(doc, chain(doc));
        QCOMPARE(f.value("format").toString(), QString("kinegraph-graph"));
        QCOMPARE(f.value("version").toInt(), kGraphFormatVersion);
        const QJsonArray nodes = f.value("nodes").toArray();
        QCOMPARE(nodes.size(), 3);
        QCOMPARE(nodes[0].toObject().value("name").toString(), QString("take"));
        QCOMPARE(nodes[0].toObject().value("params").toObject().value("file").toString(),
                 doc.node(doc.findNode("take"))->params.value("file").toString());
        QCOMPARE(nodes[2].toObject().value("bypass").toBool(), true);
        const QJsonArray links = f.value("links").toArray();
        QCOMPARE(links.size(), 2);
        for (const QJsonValue& l : links) {
            const QSet<NodeId> chosen{chain(doc)[0], chain(doc)[1], chain(doc)[2]};
            QVERIFY(chosen.contains(l.toObject().value("from").toObject().value("node").toInt()));
            QVERIFY(chosen.contains(l.toObject().value("to").toObject().value("node").toInt()));
        }
        const QJsonObject layout = f.value("layout").toObject();
        QCOMPARE(layout.value("nodes").toObject().size(), 3);
        QVERIFY(!layout.contains("comments"));   // a fragment has no comments, no probes
        QVERIFY(!layout.contains("probes"));
        // Ids the document does not have are skipped.
        QCOMPARE(graphFragmentToJson(doc, {4242}).value("nodes").toArray().size(), 0);
    }

    void pasteIntoTheSameDocument()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-paper.kgraph", doc).ok);
        const QList<NodeId> copied = chain(doc);
        QVERIFY(doc.setBypassed(copied[1], true));
        // Through the clipboard's bytes, as the editor does.
        const QByteArray clip = QJsonDocument(graphFragmentToJson(doc, copied)).toJson(QJsonDocument::Compact);
        const QByteArray before = graphToJson(doc);
        const int linkCount = int(doc.links().size());
        const int steps = doc.undoStack()->count();
        const QPointF offset(40, 25);
        QString why;
        const QList<NodeId> pasted = pasteGraphFragment(doc, QJsonDocument::fromJson(clip).object(), offset, &why);
        QVERIFY2(pasted.size() == 3, qPrintable(why));
        QCOMPARE(doc.undoStack()->count(), steps + 1);
        QCOMPARE(doc.undoStack()->text(steps), QString("Paste 3 nodes"));
        QSet<QString> names;
        for (int i = 0; i < 3; ++i) {
            const NodeRecord* from = doc.node(copied[i]);
            const NodeRecord* to = doc.node(pasted[i]);
            QVERIFY(to);
            QVERIFY(!copied.contains(pasted[i]));
            QVERIFY(to->name != from->name);
            QVERIFY(GraphDocument::isValidNodeName(to->name));
            names.insert(to->name);
            QCOMPARE(to->type, from->type);
            QCOMPARE(to->params, from->params);
            QCOMPARE(to->bypassed, from->bypassed);
            QCOMPARE(doc.position(pasted[i]), doc.position(copied[i]) + offset);
        }
        QCOMPARE(names.size(), 3);
        QCOMPARE(doc.node(pasted[0])->name, QString("take1"));   // the stem and the first free number
        for (NodeId id : doc.nodeIds())
            if (!pasted.contains(id))
                QVERIFY(!names.contains(doc.node(id)->name));
        // Two new links, both between pasted nodes, mirroring the copied ones.
        QCOMPARE(doc.links().size(), linkCount + 2);
        const QSet<NodeId> fresh(pasted.begin(), pasted.end());
        int internal = 0;
        for (const Link& l : doc.links()) {
            const bool a = fresh.contains(l.fromNode), b = fresh.contains(l.toNode);
            QCOMPARE(a, b);   // no link between a pasted node and the rest
            if (a)
                ++internal;
        }
        QCOMPARE(internal, 2);
        QVERIFY(doc.links().contains(Link{pasted[0], "shoulder", pasted[1], "tracker"}));
        QVERIFY(doc.links().contains(Link{pasted[1], "segment", pasted[2], "segment"}));

        // One undo removes all three; redo brings them back with the same ids.
        doc.undoStack()->undo();
        QCOMPARE(graphToJson(doc), before);
        doc.undoStack()->redo();
        for (NodeId id : pasted)
            QVERIFY(doc.node(id));
        QCOMPARE(doc.links().size(), linkCount + 2);

        // Pasting again (a second duplicate) finds yet other names.
        const QList<NodeId> again = pasteGraphFragment(doc, QJsonDocument::fromJson(clip).object(), offset * 2, &why);
        QCOMPARE(again.size(), 3);
        QCOMPARE(doc.node(again[0])->name, QString("take2"));
    }

    void pasteIntoAnotherDocumentKeepsFreeNames()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-paper.kgraph", doc).ok);
        GraphDocument other(registry_);
        QVERIFY(test::buildGraph(other, "shoulder=math.muladd", {}));
        const QList<NodeId> pasted = pasteGraphFragment(other, graphFragmentToJson(doc, chain(doc)), {});
        QCOMPARE(pasted.size(), 3);
        QCOMPARE(other.node(pasted[0])->name, QString("take"));
        QCOMPARE(other.node(pasted[1])->name, QString("shoulder1"));   // "shoulder" is taken there
        QCOMPARE(other.node(pasted[2])->name, QString("upper_state"));
        QCOMPARE(other.links().size(), 2);
        // The pasted take keeps its relative file parameter as written.
        QCOMPARE(other.node(pasted[0])->params.value("file"), doc.node(chain(doc)[0])->params.value("file"));
        // An empty fragment adds nothing and is no error.
        QString why;
        QVERIFY(pasteGraphFragment(other, graphFragmentToJson(doc, {}), {}, &why).isEmpty());
        QVERIFY(why.isEmpty());
        QCOMPARE(other.undoStack()->count(), 2);   // the build's add and the one paste
    }

    void corruptFragmentsChangeNothing_data()
    {
        QTest::addColumn<QString>("what");
        QTest::addColumn<QString>("path");
        QTest::newRow("unknown type") << "type" << "$.nodes[1].type";
        QTest::newRow("bad parameter") << "param" << "$.nodes[0].params.start";
        QTest::newRow("dangling link") << "link" << "$.links[0].to.node";
        QTest::newRow("refused link") << "port" << "$.links[1]";
        QTest::newRow("not a graph") << "format" << "$.format";
        QTest::newRow("duplicate id") << "id" << "$.nodes[2].id";
    }

    void corruptFragmentsChangeNothing()
    {
        QFETCH(QString, what);
        QFETCH(QString, path);
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-paper.kgraph", doc).ok);
        QJsonObject f = graphFragmentToJson(doc, chain(doc));
        QJsonArray nodes = f.value("nodes").toArray();
        QJsonArray links = f.value("links").toArray();
        auto setIn = [](QJsonArray& array, int i, const QString& key, const QJsonValue& v) {
            QJsonObject o = array[i].toObject();
            o[key] = v;
            array[i] = o;
        };
        if (what == "type") {
            setIn(nodes, 1, "type", "no.such.type");
        } else if (what == "param") {
            QJsonObject params = nodes[0].toObject().value("params").toObject();
            params["start"] = "soon";
            setIn(nodes, 0, "params", params);
        } else if (what == "link") {
            setIn(links, 0, "to", QJsonObject{{"node", 999}, {"port", "tracker"}});
        } else if (what == "port") {
            // links[1] is shoulder.segment -> upper_state.segment: point it at a port
            // the yaw state does not have.
            setIn(links, 1, "to", QJsonObject{{"node", nodes[2].toObject().value("id")}, {"port", "nope"}});
        } else if (what == "format") {
            f["format"] = "something-else";
        } else if (what == "id") {
            setIn(nodes, 2, "id", nodes[0].toObject().value("id"));
        }
        f["nodes"] = nodes;
        f["links"] = links;
        const QByteArray before = graphToJson(doc);
        const int steps = doc.undoStack()->count();
        QString why;
        QVERIFY(pasteGraphFragment(doc, f, QPointF(10, 10), &why).isEmpty());
        QVERIFY2(why.contains(path), qPrintable(why));
        QVERIFY2(why.startsWith("fragment: "), qPrintable(why));
        QCOMPARE(graphToJson(doc), before);
        QCOMPARE(doc.undoStack()->count(), steps);
    }

    // One writer: saving a loaded example writes the file as committed (the
    // fragment writer is the same code with comments, probes and subnetworks left out).
    void wholeGraphWriterUnchanged()
    {
        for (const char* name : {"sword-paper.kgraph", "turning-tracker.kgraph"}) {
            const QString path = QString(KG_SOURCE_DIR "/examples/graphs/") + name;
            GraphDocument doc(registry_);
            QVERIFY(loadGraph(path, doc).ok);
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QJsonObject file = QJsonDocument::fromJson(f.readAll()).object();
            QCOMPARE(QJsonDocument::fromJson(graphToJson(doc)).object(), file);
            QJsonObject fragment = graphFragmentToJson(doc, doc.nodeIds());
            QJsonObject layout = file.value("layout").toObject();
            layout.remove("comments");
            layout.remove("probes");
            layout.remove("subnetworks");   // layout of the whole graph, as comments are
            QJsonObject expected = file;
            expected["layout"] = layout;
            expected.remove("sport");   // the graph's own, as its rate: not a fragment's
            QCOMPARE(fragment, expected);
        }
    }
};

QTEST_GUILESS_MAIN(TestGraphFragment)
#include "tst_graph_fragment.moc"
