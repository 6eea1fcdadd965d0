// Every graph in examples/graphs loads, compiles and runs; the bundled ones also
// compute what their comments say.
#include "runs/graph_edit.h"
#include "graph/graph_file.h"
#include "graph/scheduler.h"
#include "net/udp_socket.h"
#include "support/test_nodes.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <cmath>

using namespace kg;

class TestExamples : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

    std::vector<double> runAndProbe(GraphDocument& doc, const QString& node, const QString& port, int frames,
                                    double rate)
    {
        ProbeSet probes;
        auto ring = probes.add(doc.findNode(node), port, typeId<Scalar>(), std::size_t(frames));
        Scheduler s;
        s.submit(test::compileOrFail(doc, &probes, rate));
        s.runOffline(frames, rate);
        std::vector<double> out;
        ring->drain([&](std::int64_t, double, const void* v) { out.push_back(*static_cast<const double*>(v)); });
        return out;
    }

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void everyExampleLoadsAndRuns_data()
    {
        QTest::addColumn<QString>("path");
        const QDir dir(KG_SOURCE_DIR "/examples/graphs");
        const QStringList files = dir.entryList({"*.kgraph"}, QDir::Files, QDir::Name);
        QVERIFY(!files.isEmpty());
        for (const QString& f : files)
            QTest::newRow(qPrintable(f)) << dir.absoluteFilePath(f);
    }

    void everyExampleLoadsAndRuns()
    {
        QFETCH(QString, path);
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraph(path, doc);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        QVERIFY2(r.warnings.isEmpty(), qPrintable(r.warnings.isEmpty() ? QString() : r.warnings.first().text()));
        QVERIFY(!doc.nodeIds().isEmpty());
        for (NodeId id : doc.nodeIds())
            QVERIFY2(doc.hasPosition(id), qPrintable(doc.node(id)->name + " has no editor position"));
        const QByteArray saved = graphToJson(doc);
        // A live example (source.tracker on a device) runs here on the take it was
        // built for; tst_fastrak_live runs it live against the emulator.
        for (NodeId id : doc.nodeIds())
            if (doc.node(id)->type == QLatin1String("source.tracker")
                && !doc.node(id)->params.value("source").toString().startsWith("take:"))
                runs::GraphEditor(doc, path).applySets({QStringLiteral("%1.source=take:%2")
                                                           .arg(doc.node(id)->name, KG_SOURCE_DIR "/examples/takes/sword-02_07.csv")});
        // A streaming output sends to a port this test listens on (what it sends:
        // tst_live_receivers), so nothing refuses it.
        net::UdpReceiver sink;
        QString sinkError;
        QVERIFY2(sink.bind("127.0.0.1", 0, &sinkError), qPrintable(sinkError));
        for (NodeId id : doc.nodeIds())
            if (doc.node(id)->type == QLatin1String("io.vmc_out") || doc.node(id)->type == QLatin1String("io.vrchat_trackers"))
                runs::GraphEditor(doc, path).applySets({QStringLiteral("%1.port=%2").arg(doc.node(id)->name).arg(sink.port())});
        Scheduler s;
        s.submit(test::compileOrFail(doc));
        QCOMPARE(s.runOffline(600, 60.0), 600);
        const Plan* plan = s.currentPlan();
        QVERIFY(plan);
        QCOMPARE(plan->opCount(), std::size_t(doc.nodeIds().size()));
        for (std::size_t i = 0; i < plan->opCount(); ++i)
            QVERIFY2(!plan->node(i).problem(),
                     qPrintable(plan->opInfo(i).name + ": " + QString::fromLatin1(plan->node(i).problem())));
        // Saving and reloading changes nothing, and the file is in the canonical form
        // (what the editor saves; kinegraph-cli format writes it).
        GraphDocument again(registry_);
        QVERIFY(loadGraphFromJson(saved, path, again).ok);
        QCOMPARE(graphToJson(again), saved);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY2(file.readAll() == saved, "not canonical: run kinegraph-cli format on it");
    }

    void turningTrackerChannelsRoundTrip()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/turning-tracker.kgraph", doc).ok);
        const auto err = runAndProbe(doc, "yaw_error", "out", 480, 60.0);
        QCOMPARE(err.size(), 480u);
        for (double e : err)
            QVERIFY(std::abs(e) < 1e-9);
        const auto ry = runAndProbe(doc, "channels", "ry", 480, 60.0);
        QVERIFY(*std::max_element(ry.begin(), ry.end()) > 59.0);   // the triangle turn reaches +-60 deg
        QVERIFY(*std::min_element(ry.begin(), ry.end()) < -59.0);
    }

    void muladdChainComputesSine()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/muladd-chain.kgraph", doc).ok);
        const auto y = runAndProbe(doc, "sine", "out", 300, 50.0);
        for (std::size_t i = 0; i < y.size(); ++i)
            QVERIFY(std::abs(y[i] - std::sin(double(i) / 50.0)) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestExamples)
#include "tst_examples.moc"
