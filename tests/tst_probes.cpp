// Probes: the SPSC ring across threads, overflow accounting, every value type, and
// taps added and removed while a real-time run goes on (GraphRuntime).
#include "graph/graph_runtime.h"
#include "support/test_nodes.h"

#include <QTest>

#include <thread>

using namespace kg;

class TestProbes : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    void ringAcrossThreadsKeepsOrderAndValues()
    {
        ProbeRing ring(typeId<Vec3>(), 64);   // small: the producer laps the consumer often
        constexpr std::int64_t kCount = 200000;
        std::uint64_t refused = 0;
        std::thread producer([&] {
            for (std::int64_t i = 0; i < kCount;) {
                const Vec3 v(double(i), -double(i), 0.5 * double(i));
                if (ring.push(i, double(i) * 0.01, &v))
                    ++i;   // retry when full: this test wants every sample
                else {
                    ++refused;
                    std::this_thread::yield();
                }
            }
        });
        std::int64_t expected = 0;
        bool ok = true;
        while (expected < kCount) {
            ring.drain([&](std::int64_t f, double t, const void* p) {
                const Vec3& v = *static_cast<const Vec3*>(p);
                ok = ok && f == expected && t == double(f) * 0.01 && v == Vec3(double(f), -double(f), 0.5 * double(f));
                ++expected;
            });
        }
        producer.join();
        QVERIFY(ok);
        QCOMPARE(ring.pushed(), std::uint64_t(kCount));
        QCOMPARE(ring.dropped(), refused);   // every refused push was counted as a drop
        QCOMPARE(ring.available(), 0u);
    }

    void fullRingDropsNewSamplesAndCounts()
    {
        ProbeRing ring(typeId<Scalar>(), 8);
        for (int i = 0; i < 20; ++i) {
            const double v = i;
            ring.push(i, 0.0, &v);
        }
        QCOMPARE(ring.available(), 8u);
        QCOMPARE(ring.dropped(), 12u);
        std::vector<double> got;
        ring.drain([&](std::int64_t, double, const void* v) { got.push_back(*static_cast<const double*>(v)); }, 3);
        QCOMPARE(got, (std::vector<double>{0, 1, 2}));   // oldest kept, newest dropped
        QCOMPARE(ring.available(), 5u);
    }

    void everyBuiltinTypeRoundTripsThroughARing()
    {
        Transform t{Vec3(1, 2, 3), Quat(Eigen::AngleAxisd(0.5, Vec3::UnitY()))};
        TrackerSample s{t, 12.5, 0.75f, true};
        State st;
        st.value = 2;
        st.setLabel("left");
        Pose pose;
        pose.jointCount = 3;
        pose.joints[2] = t;
        auto roundTrip = [](TypeId type, const void* value, void* out) {
            ProbeRing ring(type, 4);
            ring.push(7, 0.5, value);
            const TypeInfo* info = TypeTable::instance().find(type);
            return ring.drain([&](std::int64_t, double, const void* v) { info->copy(out, v); }) == 1;
        };
        Transform t2;
        QVERIFY(roundTrip(typeId<Transform>(), &t, &t2));
        QVERIFY(t2.position == t.position && t2.rotation.coeffs() == t.rotation.coeffs());
        TrackerSample s2;
        QVERIFY(roundTrip(typeId<TrackerSample>(), &s, &s2));
        QCOMPARE(s2.timestamp, 12.5);
        QCOMPARE(s2.quality, 0.75f);
        QVERIFY(s2.valid);
        State st2;
        QVERIFY(roundTrip(typeId<State>(), &st, &st2));
        QCOMPARE(st2.value, 2);
        QCOMPARE(QString(st2.label.data()), QString("left"));
        Pose pose2;
        QVERIFY(roundTrip(typeId<Pose>(), &pose, &pose2));
        QCOMPARE(pose2.jointCount, 3);
        QVERIFY(pose2.joints[2].position == t.position);
    }

    // Adding and removing probes recompiles and swaps the plan; the real-time run
    // continues (same frame counter, counter state unbroken).
    void probesComeAndGoWithoutRestart()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter", {}));
        GraphRuntime runtime(doc, 1000.0);
        QVERIFY(runtime.sync());
        QVERIFY(runtime.scheduler().start(std::make_unique<FixedRateClock>(1000.0)));
        QTRY_VERIFY(runtime.scheduler().framesCooked() > 20);

        QString why;
        auto count = runtime.addProbe(doc.findNode("n"), "count", 1 << 14, &why);
        QVERIFY2(count, qPrintable(why));
        QVERIFY(!runtime.addProbe(doc.findNode("n"), "nope", 16, &why));
        QVERIFY(why.contains("n.nope"));
        QVERIFY(runtime.sync());
        QTRY_VERIFY(count->available() > 20);
        auto frame = runtime.addProbe(doc.findNode("n"), "frame", 1 << 14);
        QVERIFY(runtime.sync());
        QTRY_VERIFY(frame->available() > 20);
        QVERIFY(runtime.removeProbe(count));
        QVERIFY(runtime.sync());
        // Once the swap happened nothing more arrives on the removed probe.
        QTRY_COMPARE(runtime.scheduler().currentPlan()->tapCount(), 1u);
        const std::size_t stopped = count->available();
        QTRY_VERIFY(frame->available() > 200);
        QCOMPARE(count->available(), stopped);
        runtime.scheduler().stop();

        std::vector<double> counts;
        count->drain([&](std::int64_t f, double, const void* v) {
            counts.push_back(*static_cast<const double*>(v) - double(f));   // count = frame + 1 always
        });
        QVERIFY(!counts.empty());
        for (double d : counts)
            QCOMPARE(d, 1.0);
        QVERIFY(runtime.compiles() >= 3);
        QCOMPARE(runtime.scheduler().planSwaps(), std::uint64_t(runtime.compiles()));
    }

    // Replacing a node keeps the probes on the outputs it keeps: the same ring and the
    // same history go on through the swap (a scope's trace does not restart); an
    // undone removal of a probed node keeps them too. A probe removed for good has
    // no ring once the document says so.
    void probesSurviveAReplace()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.a"}));
        const NodeId m = doc.findNode("m");
        GraphRuntime runtime(doc, 100.0);
        QVERIFY(runtime.addProbe(m, "out"));
        QVERIFY(runtime.sync());
        const auto ring = runtime.ring(m, "out");
        QVERIFY(ring);
        runtime.scheduler().runOffline(10, 100.0, [&](std::int64_t) { runtime.drainProbes(); });
        QCOMPARE(runtime.history(m, "out")->size(), std::size_t(10));
        QVERIFY(doc.replacementTypes(m).contains("math.scalar"));
        QVERIFY(doc.replaceNode(m, "math.scalar"));
        QCOMPARE(runtime.ring(m, "out"), ring);
        QVERIFY(runtime.sync());
        QCOMPARE(runtime.ring(m, "out"), ring);
        runtime.scheduler().runOffline(10, 100.0, [&](std::int64_t) { runtime.drainProbes(); });
        QCOMPARE(runtime.history(m, "out")->size(), std::size_t(20));
        // Removed and the removal undone: still the same tap.
        QVERIFY(doc.removeNode(m));
        QVERIFY(!runtime.ring(m, "out"));   // the document no longer lists it
        doc.undoStack()->undo();
        QVERIFY(runtime.sync());
        QCOMPARE(runtime.ring(m, "out"), ring);
        QCOMPARE(runtime.history(m, "out")->size(), std::size_t(20));
        // Removed for good: gone at the next compile.
        QVERIFY(doc.removeProbe(m, "out"));
        QVERIFY(!runtime.ring(m, "out"));
        QVERIFY(runtime.sync());
        QVERIFY(!runtime.history(m, "out"));
        runtime.scheduler().runOffline(1, 100.0);   // the new plan is taken at a frame boundary
        QCOMPARE(runtime.scheduler().currentPlan()->tapCount(), 0u);
    }

    void runtimeKeepsLastGoodPlanOnBadEdit()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter", {}));
        GraphRuntime runtime(doc, 100.0);
        QVERIFY(runtime.sync());
        doc.applyInsertNode({50, "missing.type", "ghost", {}});
        QVERIFY(!runtime.sync());
        QCOMPARE(runtime.lastErrors().size(), 1);
        QVERIFY(runtime.lastErrors().first().message.contains("ghost"));
        QCOMPARE(runtime.scheduler().runOffline(3, 100.0), 3);   // the last good plan still runs
        QCOMPARE(runtime.scheduler().currentPlan()->opCount(), 1u);
        doc.applyRemoveNode(50);
        QVERIFY(runtime.sync());
        QVERIFY(runtime.lastErrors().isEmpty());
    }

    void editsAreCoalescedIntoOneCompile()
    {
        GraphDocument doc(registry_);
        GraphRuntime runtime(doc, 100.0);
        QVERIFY(test::buildGraph(doc, "a=time.clock b=math.muladd c=math.muladd", {"a.time->b.a", "b.out->c.a"}));
        QCOMPARE(runtime.compiles(), 0);
        QTRY_COMPARE(runtime.compiles(), 1);   // queued: one compile for five edits
        QCOMPARE(runtime.scheduler().currentPlan(), nullptr);   // picked up at the next frame
        runtime.scheduler().runOffline(1, 100);
        QCOMPARE(runtime.scheduler().currentPlan()->opCount(), 3u);
    }
};

QTEST_GUILESS_MAIN(TestProbes)
#include "tst_probes.moc"
