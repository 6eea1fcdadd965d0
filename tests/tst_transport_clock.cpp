// TransportClock: play, pause, step, seek, speed and loop for the editor. Graph time
// is exact (seek time + k / rate, dt = 1 / rate) whatever the wall clock does; speed
// paces only the wall clock; a paused clock blocks without spinning; late frames are
// counted (and a pause never is), also by FixedRateClock, and read through the
// Scheduler. source.take follows seeks (binary search) with the samples a fresh run
// at that time gives. Timing checks use loose bounds: the machine is shared.
#include "graph/graph_file.h"
#include "graph/scheduler.h"
#include "graph/transport_clock.h"
#include "support/node_harness.h"
#include "support/test_nodes.h"

#include <QTest>

#include <pthread.h>

#include <chrono>
#include <ctime>
#include <map>
#include <thread>
#include <vector>

using namespace kg;
using namespace std::chrono_literals;

namespace {

struct Sample {
    std::int64_t frame;
    double time;
    double value;
};

std::vector<Sample> drainScalars(ProbeRing& ring)
{
    std::vector<Sample> out;
    ring.drain([&](std::int64_t f, double t, const void* v) { out.push_back({f, t, *static_cast<const double*>(v)}); });
    return out;
}

// A counter (its time output) and a clock (its dt output), probed, running under a
// TransportClock.
struct Rig {
    Rig(const NodeRegistry& registry, double rate, bool playing = false) : doc(registry), rate(rate)
    {
        test::buildGraph(doc, "n=test.counter c=time.clock", {});
        time = probes.add(doc.findNode("n"), "time", typeId<Scalar>(), 1 << 14);
        dt = probes.add(doc.findNode("c"), "dt", typeId<Scalar>(), 1 << 14);
        scheduler.submit(test::compileOrFail(doc, &probes, rate));
        auto owned = std::make_unique<TransportClock>(rate, playing);
        clock = owned.get();
        scheduler.start(std::move(owned));
    }
    ~Rig() { scheduler.stop(); }
    std::vector<double> times()
    {
        for (const Sample& s : drainScalars(*time))
            seen.push_back(s.value);
        return seen;
    }

    GraphDocument doc;
    double rate;
    ProbeSet probes;
    std::shared_ptr<ProbeRing> time, dt;
    Scheduler scheduler;
    TransportClock* clock = nullptr;   // owned by the scheduler while it runs
    std::vector<double> seen;
};

// CPU time a thread has used.
std::chrono::nanoseconds threadCpuTime(std::thread& t)
{
    clockid_t id;
    if (pthread_getcpuclockid(t.native_handle(), &id) != 0)
        return std::chrono::nanoseconds(-1);
    timespec ts{};
    clock_gettime(id, &ts);
    return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
}

} // namespace

class TestTransportClock : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    // A run shows its first frame at once, then a paused clock cooks nothing.
    void pausedRunShowsTheFirstFrameAndWaits()
    {
        Rig rig(registry_, 100.0);
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(1));
        QVERIFY(!rig.clock->playing());
        std::this_thread::sleep_for(150ms);
        QCOMPARE(rig.scheduler.framesCooked(), std::int64_t(1));
        QCOMPARE(rig.clock->framesCooked(), std::int64_t(1));
        QCOMPARE(rig.clock->time(), 0.0);
        QCOMPARE(rig.times(), std::vector<double>{0.0});
    }

    void pauseStopsFrames()
    {
        Rig rig(registry_, 100.0);
        rig.clock->play();
        QVERIFY(rig.clock->playing());
        QTRY_VERIFY(rig.scheduler.framesCooked() > 10);
        rig.clock->pause();
        std::this_thread::sleep_for(30ms);   // a frame in flight at the pause completes
        const std::int64_t n = rig.scheduler.framesCooked();
        std::this_thread::sleep_for(150ms);
        QCOMPARE(rig.scheduler.framesCooked(), n);
        // Every frame 1 / rate after the one before, dt = 1 / rate.
        const std::vector<double> t = rig.times();
        QCOMPARE(std::int64_t(t.size()), n);
        for (std::size_t k = 0; k < t.size(); ++k)
            QCOMPARE(t[k], double(k) / 100.0);
        for (const Sample& d : drainScalars(*rig.dt))
            QCOMPARE(d.value, 1.0 / 100.0);
    }

    void stepCooksExactlyOneFrame()
    {
        Rig rig(registry_, 100.0);
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(1));
        rig.clock->step();
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(2));
        std::this_thread::sleep_for(60ms);
        QCOMPARE(rig.scheduler.framesCooked(), std::int64_t(2));
        for (int i = 0; i < 3; ++i)
            rig.clock->step();
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(5));
        std::this_thread::sleep_for(60ms);
        QCOMPARE(rig.scheduler.framesCooked(), std::int64_t(5));
        QCOMPARE(rig.times(), (std::vector<double>{0.0, 0.01, 0.02, 0.03, 0.04}));
        QCOMPARE(rig.clock->time(), 0.04);

        // While playing, step pauses and cooks one more.
        rig.clock->play();
        QTRY_VERIFY(rig.scheduler.framesCooked() > 10);
        rig.clock->step();
        QVERIFY(!rig.clock->playing());
        std::this_thread::sleep_for(40ms);
        const std::int64_t n = rig.scheduler.framesCooked();
        std::this_thread::sleep_for(100ms);
        QCOMPARE(rig.scheduler.framesCooked(), n);
    }

    // The next frame after a seek has the seek's time, at once (paused too); frames
    // after it are k / rate later.
    void seekSetsTheNextFramesTime()
    {
        Rig rig(registry_, 100.0);
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(1));
        rig.clock->seek(2.5);
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(2));
        QCOMPARE(rig.clock->time(), 2.5);
        rig.clock->step();
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(3));
        QCOMPARE(rig.times(), (std::vector<double>{0.0, 2.5, 2.5 + 1.0 / 100.0}));
        rig.clock->seek(std::nan(""));   // ignored
        std::this_thread::sleep_for(30ms);
        QCOMPARE(rig.scheduler.framesCooked(), std::int64_t(3));

        // Seek while playing: the frames go on from there.
        rig.clock->play();
        QTRY_VERIFY(rig.scheduler.framesCooked() > 8);
        rig.clock->seek(1.0);
        QTRY_VERIFY(rig.clock->time() >= 1.0 && rig.clock->time() < 2.0);
        QTRY_VERIFY(rig.clock->time() > 1.1);
        rig.clock->pause();
        std::this_thread::sleep_for(30ms);
        const std::vector<double> t = rig.times();
        const auto first = std::find(t.begin() + 3, t.end(), 1.0);
        QVERIFY(first != t.end());
        for (auto it = first; it != t.end(); ++it)
            QCOMPARE(*it, 1.0 + double(it - first) / 100.0);   // exactly, relative to the seek
    }

    // Speed paces the wall clock only: at speed 2 about twice the frames in the same
    // wall time, at 0.5 about half; dt and the step in time stay 1 / rate.
    void speedPacesTheWallClock()
    {
        Rig rig(registry_, 50.0);
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(1));
        auto framesIn = [&](double speed) {
            rig.clock->setSpeed(speed);
            rig.clock->play();
            std::this_thread::sleep_for(50ms);   // settle
            const std::int64_t a = rig.scheduler.framesCooked();
            std::this_thread::sleep_for(600ms);
            const std::int64_t b = rig.scheduler.framesCooked();
            rig.clock->pause();
            return double(b - a);
        };
        const double normal = framesIn(1.0);
        const double fast = framesIn(2.0);
        const double slow = framesIn(0.5);
        QCOMPARE(rig.clock->speed(), 0.5);
        QVERIFY2(normal > 15 && normal < 45, qPrintable(QString::number(normal)));   // ~30
        QVERIFY2(fast > 1.4 * normal && fast < 2.8 * normal, qPrintable(QString("%1 vs %2").arg(fast).arg(normal)));
        QVERIFY2(slow > 0.25 * normal && slow < 0.75 * normal, qPrintable(QString("%1 vs %2").arg(slow).arg(normal)));
        rig.clock->setSpeed(0.0);    // ignored
        rig.clock->setSpeed(-2.0);
        QCOMPARE(rig.clock->speed(), 0.5);
        std::this_thread::sleep_for(30ms);
        const std::vector<double> t = rig.times();
        for (std::size_t k = 0; k < t.size(); ++k)
            QCOMPARE(t[k], double(k) / 50.0);
        for (const Sample& d : drainScalars(*rig.dt))
            QCOMPARE(d.value, 1.0 / 50.0);
    }

    // With loop on, a frame at or past the length plays at 0 instead.
    void loopWrapsToZero()
    {
        Rig rig(registry_, 100.0);
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(1));
        rig.clock->setLoop(true, 0.05);
        QVERIFY(rig.clock->looping());
        QCOMPARE(rig.clock->loopLength(), 0.05);
        for (int i = 0; i < 11; ++i)
            rig.clock->step();
        QTRY_COMPARE(rig.scheduler.framesCooked(), std::int64_t(12));
        QCOMPARE(rig.times(),
                 (std::vector<double>{0.0, 0.01, 0.02, 0.03, 0.04, 0.0, 0.01, 0.02, 0.03, 0.04, 0.0, 0.01}));
        // Playing, it keeps wrapping.
        rig.clock->play();
        QTRY_VERIFY(rig.scheduler.framesCooked() > 40);
        rig.clock->setLoop(false, 0.05);
        QTRY_VERIFY(rig.clock->time() > 0.06);
        rig.clock->pause();
        std::this_thread::sleep_for(30ms);
        const std::vector<double> t = rig.times();
        int wraps = 0;
        int count = 0;   // frames since the last wrap
        for (std::size_t k = 1; k < t.size(); ++k) {
            if (t[k] == 0.0) {
                ++wraps;
                QCOMPARE(t[k - 1], 0.04);   // the last frame before the length
                count = 0;
            } else {
                QCOMPARE(t[k], double(++count) / 100.0);
            }
        }
        QVERIFY(wraps >= 4);
    }

    // Paused, the thread sleeps: no spinning while it waits; any thread may control.
    void pausedClockDoesNotSpin()
    {
        TransportClock clock(100.0);
        std::atomic<bool> stop{false};
        std::atomic<int> frames{0};
        std::thread runner([&] {
            FrameContext f;
            while (clock.waitForFrame(f, stop))
                frames.fetch_add(1);
        });
        QTRY_COMPARE(frames.load(), 1);
        const auto before = threadCpuTime(runner);
        std::this_thread::sleep_for(300ms);
        const auto used = threadCpuTime(runner) - before;
        QVERIFY2(used >= 0ns && used < 30ms, qPrintable(QString::number(double(used.count()) / 1e6) + " ms"));
        QCOMPARE(frames.load(), 1);
        std::thread([&] { clock.play(); }).join();   // another thread
        QTRY_VERIFY(frames.load() > 5);
        std::thread([&] { clock.pause(); }).join();
        std::this_thread::sleep_for(30ms);
        const int n = frames.load();
        std::this_thread::sleep_for(100ms);
        QCOMPARE(frames.load(), n);
        stop = true;
        clock.wake();
        runner.join();
    }

    // A frame that begins more than a period after it was due is late; time spent
    // paused is not. Driven by hand (rate 20: a 50 ms period).
    void lateFramesAreCountedButPausesAreNot()
    {
        std::atomic<bool> stop{false};
        FrameContext f;
        {
            TransportClock clock(20.0, true);
            QVERIFY(clock.waitForFrame(f, stop));   // the first, at once
            QVERIFY(clock.waitForFrame(f, stop));   // on time
            QCOMPARE(clock.lateFrames(), 0u);
            std::this_thread::sleep_for(180ms);     // a slow frame: the next is due 50 ms in
            QVERIFY(clock.waitForFrame(f, stop));
            QCOMPARE(clock.lateFrames(), 1u);
            QVERIFY(clock.waitForFrame(f, stop));   // the schedule restarted: on time again
            QCOMPARE(clock.lateFrames(), 1u);
            clock.pause();
            std::this_thread::sleep_for(200ms);
            clock.play();
            QVERIFY(clock.waitForFrame(f, stop));
            QVERIFY(clock.waitForFrame(f, stop));
            QCOMPARE(clock.lateFrames(), 1u);
            clock.setSpeed(0.25);
            std::this_thread::sleep_for(100ms);
            QVERIFY(clock.waitForFrame(f, stop));   // a speed change restarts the schedule too
            QCOMPARE(clock.lateFrames(), 1u);
            QCOMPARE(f.time, 6.0 / 20.0);           // graph time: frame count / rate
        }
        {
            FixedRateClock clock(20.0);
            f.frame = 0;
            QVERIFY(clock.waitForFrame(f, stop));
            f.frame = 1;
            QVERIFY(clock.waitForFrame(f, stop));
            std::this_thread::sleep_for(180ms);
            for (int i = 2; i < 6; ++i) {
                f.frame = i;
                QVERIFY(clock.waitForFrame(f, stop));
            }
            // Due at 100, 150, 200, 250 ms, begun at ~230: two more than a period late.
            QVERIFY2(clock.lateFrames() >= 1 && clock.lateFrames() <= 3, qPrintable(QString::number(clock.lateFrames())));
        }
        {
            FixedRateClock clock(20.0, true);
            for (int i = 0; i < 5; ++i) {
                f.frame = i;
                QVERIFY(clock.waitForFrame(f, stop));
                std::this_thread::sleep_for(i == 2 ? 200ms : 0ms);
            }
            QCOMPARE(clock.lateFrames(), 0u);   // free-running: nothing is due
        }
    }

    // The Scheduler reads the running clock's count; 0 when not running.
    void schedulerReportsLateFrames()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter b=test.burn", {"n.count->b.x"}));
        QVERIFY(doc.setParam(doc.findNode("b"), "iterations", 5000000));   // milliseconds a frame
        Scheduler s;
        s.submit(test::compileOrFail(doc, nullptr, 500.0));
        QCOMPARE(s.lateFrames(), 0u);
        auto clock = std::make_unique<TransportClock>(500.0, true);
        TransportClock* c = clock.get();
        QVERIFY(s.start(std::move(clock)));
        QCOMPARE(s.clock(), c);
        QTRY_VERIFY(s.lateFrames() >= 3);
        QVERIFY(s.lateFrames() <= c->lateFrames());
        s.stop();
        QCOMPARE(s.lateFrames(), 0u);
        QVERIFY(!s.clock());
    }

    // source.take: a jump (back, or forward by more than a few frames) finds the frame
    // by binary search; either way the samples are those of a fresh run at that time.
    void takeFollowsSeeks()
    {
        const QVariantMap params{{"file", KG_SOURCE_DIR "/examples/takes/sword-02_07.csv"}};
        test::Harness playing(registry_, "source.take", params);
        QVERIFY(playing.configured());
        const NodeTypeInfo* type = registry_.find("source.take");
        const int takeFrame = type->outputIndex("take_frame");
        const int shoulder = type->outputIndex("shoulder");
        auto check = [&](std::int64_t frame) {
            playing.run(frame, 60.0);
            test::Harness fresh(registry_, "source.take", params);
            fresh.run(frame, 60.0);
            QCOMPARE(playing.out<Scalar>(takeFrame), fresh.out<Scalar>(takeFrame));
            QCOMPARE(playing.out<TrackerSample>(shoulder).timestamp, fresh.out<TrackerSample>(shoulder).timestamp);
            QVERIFY(playing.out<TrackerSample>(shoulder).pose.position
                    == fresh.out<TrackerSample>(shoulder).pose.position);
        };
        std::vector<std::int64_t> frames;
        for (std::int64_t f = 0; f < 12; ++f)
            frames.push_back(f);
        for (std::int64_t f : {600, 100, 101, 102, 103, 104, 105, 110, 111, 900, 3, 2, 2000, 1100, 0, 5, 6, 7})
            frames.push_back(f);
        std::map<std::int64_t, double> played;
        for (std::int64_t f : frames) {
            check(f);
            if (QTest::currentTestFailed()) {
                qWarning("at frame %lld", static_cast<long long>(f));
                return;
            }
            played[f] = playing.out<Scalar>(takeFrame);
        }
        // The jumps did land far apart in the take (60 Hz run, ~60 Hz take).
        QVERIFY(played[600] > played[100] + 450);
        QVERIFY(played[900] > played[600] + 250);
    }

    // Through the transport: seeking a take back and forth plays what a fresh offline
    // run plays at those times.
    void transportSeeksATake()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/sword-paper.kgraph", doc).ok);
        ProbeSet probes;
        auto frame = probes.add(doc.findNode("take"), "take_frame", typeId<Scalar>(), 1024);
        std::vector<double> offline;
        {
            Scheduler s;
            s.submit(test::compileOrFail(doc, &probes, 60.0));
            s.runOffline(400, 60.0);
            for (const Sample& x : drainScalars(*frame))
                offline.push_back(x.value);
        }
        Scheduler s;
        s.submit(test::compileOrFail(doc, &probes, 60.0));
        auto owned = std::make_unique<TransportClock>(60.0);
        TransportClock* clock = owned.get();
        QVERIFY(s.start(std::move(owned)));
        std::int64_t cooked = 1;
        QTRY_COMPARE(s.framesCooked(), cooked);
        for (int f : {300, 60, 61, 350, 10}) {
            if (f == 61)
                clock->step();
            else
                clock->seek(double(f) / 60.0);
            ++cooked;
            QTRY_COMPARE(s.framesCooked(), cooked);
        }
        s.stop();
        std::vector<double> seen;
        for (const Sample& x : drainScalars(*frame))
            seen.push_back(x.value);
        QCOMPARE(seen, (std::vector<double>{offline[0], offline[300], offline[60], offline[61], offline[350], offline[10]}));
        QVERIFY(offline[300] != offline[60]);
    }
};

QTEST_GUILESS_MAIN(TestTransportClock)
#include "tst_transport_clock.moc"
