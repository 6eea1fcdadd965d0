// Playback (graph/playback.h): the runtime owns its run. Play, pause, step, seek,
// speed, loop and stop are asked of GraphRuntime::playback() with no view at all
// (issue 22: the editor's transport built its own clock and started the runtime's
// scheduler itself); a rate change while playing goes on from the current time; the
// run ends, and says so, when the runtime goes.
#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "graph/node_registry.h"
#include "graph/playback.h"
#include "nodes/builtin_library.h"

#include <QSignalSpy>
#include <QTest>

#include <memory>

using namespace kg;

class TestPlayback : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

    bool loadSword(GraphDocument& doc)
    {
        return loadGraph(QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword.kgraph"), doc).ok;
    }

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }

    void stepSeekPlayPauseStopWithNoView()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadSword(doc));
        GraphRuntime runtime(doc);
        runtime.setStatusInterval(20);
        Playback& playback = runtime.playback();
        QVERIFY(!playback.running());
        QCOMPARE(playback.time(), 0.0);

        playback.step();   // from stopped: a paused run at time 0, then one step
        QVERIFY(playback.running());
        QVERIFY(!playback.playing());
        QTRY_VERIFY(std::abs(playback.time() - 1.0 / 60.0) < 1e-9);

        playback.seek(2.0);   // paused: one frame is cooked at the new time
        QTRY_VERIFY(std::abs(playback.time() - 2.0) < 1e-9);
        QVERIFY(!playback.playing());

        playback.play();
        QVERIFY(playback.playing());
        QTRY_VERIFY(playback.time() > 2.1);
        playback.pause();
        QVERIFY(!playback.playing());
        QTest::qWait(50);   // the frame in flight at pause lands
        const double held = playback.time();
        QTest::qWait(150);
        QCOMPARE(playback.time(), held);

        QSignalSpy ending(&playback, &Playback::runEnding);
        playback.stop();
        QCOMPARE(ending.count(), 1);
        QVERIFY(!playback.running());
        QCOMPARE(playback.time(), 0.0);
        QVERIFY(!runtime.scheduler().running());
        playback.stop();   // stopping a stopped run ends nothing
        QCOMPARE(ending.count(), 1);
    }

    void aRateChangeWhilePlayingGoesOnFromTheCurrentTime()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadSword(doc));
        GraphRuntime runtime(doc);
        runtime.setStatusInterval(20);
        Playback& playback = runtime.playback();
        playback.setSpeed(4.0);
        playback.play();
        QTRY_VERIFY(playback.time() > 1.0);
        const double before = playback.time();
        const std::int64_t cooked = runtime.scheduler().framesCooked();
        QVERIFY(runtime.setRate(120.0));
        QTRY_VERIFY(runtime.scheduler().framesCooked() > cooked + 60);
        QVERIFY(playback.playing());
        QVERIFY2(playback.time() > before, "the rate change went back in time");
        QCOMPARE(playback.speed(), 4.0);
        // A step is now 1/120 s.
        playback.pause();
        QTest::qWait(50);
        const double paused = playback.time();
        playback.step();
        QTRY_VERIFY(std::abs(playback.time() - (paused + 1.0 / 120.0)) < 1e-9);
        playback.stop();
    }

    void loopWrapsAtTheTakesEnd()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadSword(doc));
        GraphRuntime runtime(doc);
        runtime.setStatusInterval(20);
        Playback& playback = runtime.playback();
        QVERIFY(playback.loop());
        playback.seek(0.0);
        QTRY_VERIFY(playback.duration() > 18.0);
        const double length = playback.duration();
        playback.seek(length - 0.2);
        playback.setSpeed(2.0);
        playback.play();
        QTRY_VERIFY_WITH_TIMEOUT(playback.time() < 1.0, 5000);   // wrapped, still playing
        QVERIFY(playback.playing());
        playback.setLoop(false);
        playback.seek(length - 0.2);
        QTRY_VERIFY_WITH_TIMEOUT(playback.time() >= length - 1e-6, 5000);
        QTest::qWait(200);
        QVERIFY2(playback.time() >= length - 1.0 / 60.0 - 1e-6, "with loop off the time does not wrap");
        playback.stop();
    }

    void theRunEndsWithTheRuntime()
    {
        GraphDocument doc(registry_);
        QVERIFY(loadSword(doc));
        auto runtime = std::make_unique<GraphRuntime>(doc);
        int endings = 0;
        QObject::connect(&runtime->playback(), &Playback::runEnding, [&endings] { ++endings; });
        runtime->playback().play();
        QVERIFY(runtime->playback().running());
        runtime.reset();
        QCOMPARE(endings, 1);
    }
};

QTEST_MAIN(TestPlayback)
#include "tst_playback.moc"
