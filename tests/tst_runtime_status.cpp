// What the status bar and the time slider read from GraphRuntime's status snapshot:
// the running plan's source duration (the longest take; -1 without one), the
// scheduler's last and largest frame times, and the late frames of the real-time
// clock (0 offline and when stopped).
#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "graph/transport_clock.h"
#include "support/test_nodes.h"
#include "take/take.h"

#include <QTest>

using namespace kg;

class TestRuntimeStatus : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void sourceDurationIsTheLongestSource()
    {
        take::Take t;
        QString why;
        QVERIFY2(take::loadTake(KG_SOURCE_DIR "/examples/takes/sword-02_07.csv", &t, &why), qPrintable(why));
        const double length = t.times.back() - t.times.front() + 1.0 / t.rate;
        QVERIFY(length > 10.0);

        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-paper.kgraph", doc).ok);
        GraphRuntime rt(doc, 60.0);
        rt.refreshStatus();
        QCOMPARE(rt.status()->sourceDuration, -1.0);   // nothing runs yet
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(3, 60.0);
        rt.refreshStatus();
        QCOMPARE(rt.status()->sourceDuration, length);

        // A second take player starting 4 s in is shorter: the longest counts.
        const NodeId late = doc.addNode("source.take", "later");
        QVERIFY(doc.setParam(late, "file", doc.paramValue(doc.findNode("take"), "file")));
        QVERIFY(doc.setParam(late, "start", 4.0));
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(1, 60.0);
        rt.refreshStatus();
        QCOMPARE(rt.status()->sourceDuration, length);
        QVERIFY(doc.setParam(doc.findNode("take"), "start", 6.0));
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(1, 60.0);
        rt.refreshStatus();
        QCOMPARE(rt.status()->sourceDuration, length - 4.0);

        // Nothing finite plays: -1.
        GraphDocument plain(registry_);
        QVERIFY(test::buildGraph(plain, "n=test.counter", {}));
        GraphRuntime rt2(plain, 60.0);
        QVERIFY(rt2.sync());
        rt2.scheduler().runOffline(1, 60.0);
        rt2.refreshStatus();
        QCOMPARE(rt2.status()->sourceDuration, -1.0);
        QCOMPARE(rt2.status()->nodes.size(), 1u);
    }

    void frameTimesAndLateFrames()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter b=test.burn", {"n.count->b.x"}));
        const NodeId burn = doc.findNode("b");
        QVERIFY(doc.setParam(burn, "iterations", 200000));
        GraphRuntime rt(doc, 500.0);
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(20, 500.0);
        rt.refreshStatus();
        const auto offline = rt.status();
        QVERIFY(offline->lastFrameNs > 0);
        QVERIFY(offline->maxFrameNs >= offline->lastFrameNs);
        QCOMPARE(offline->maxFrameNs, rt.scheduler().maxFrameNs());
        QCOMPARE(offline->lateFrames, 0u);   // offline: no clock
        QCOMPARE(offline->framesCooked, std::int64_t(20));

        // Real time, each frame several periods long: the clock counts late frames
        // and the snapshot shows them.
        QVERIFY(doc.setParam(burn, "iterations", 5000000));
        QVERIFY(rt.sync());
        QVERIFY(rt.scheduler().start(std::make_unique<TransportClock>(500.0, true)));
        QTRY_VERIFY([&] {
            rt.refreshStatus();
            return rt.status()->lateFrames >= 3;
        }());
        const auto running = rt.status();
        QVERIFY(running->maxFrameNs > 2'000'000u);   // longer than the 2 ms period
        QVERIFY(running->lastFrameNs > 0);
        rt.scheduler().stop();
        rt.refreshStatus();
        QCOMPARE(rt.status()->lateFrames, 0u);
        QVERIFY(running->lateFrames >= 3);   // a snapshot is a value: unchanged
    }
};

QTEST_GUILESS_MAIN(TestRuntimeStatus)
#include "tst_runtime_status.moc"
