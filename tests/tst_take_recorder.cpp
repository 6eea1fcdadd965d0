// Recording that survives a crash: take::TakeRecorder (rows exact, columns, times
// that never go back, samples the reader would refuse written invalid, a file that
// cannot be written), io.take_recorder in a graph, `kinegraph-cli run --record-take
// --bvh-out` replaying bit for bit through source.take, and a live recording killed
// with SIGKILL mid-take read back with the reader's warnings.
#include "support/cli_process.h"

#include "app/cli_common.h"
#include "runs/graph_edit.h"
#include "runs/offline_run.h"
#include "graph/compiler.h"
#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "graph/probe.h"
#include "graph/scheduler.h"
#include "mocap/bvh_reader.h"
#include "nodes/builtin_library.h"
#include "take/take.h"
#include "take/take_recorder.h"

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <csignal>
#include <cstring>
#include <random>

#include <sys/types.h>
#include <signal.h>

using namespace kg;

namespace {

const QString kSword = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword.kgraph");
const QString kSwordTake = QStringLiteral(KG_SOURCE_DIR "/examples/takes/sword-02_07.csv");

TrackerSample sample(double x, double t, bool valid = true)
{
    TrackerSample s;
    s.pose.position = Vec3(x, 1.0 / 3.0 + x, -x * 1e-7);
    s.pose.rotation = Quat(Eigen::AngleAxisd(x, Vec3(0.3, 0.8, 0.1).normalized()));
    s.timestamp = t;
    s.quality = 1.0f;
    s.valid = valid;
    return s;
}

// Pushes, waiting while the queue is full (the offline way).
void pushAll(take::TakeRecorder& r, double time, const TrackerSample* s, std::uint32_t columns)
{
    while (!r.push(time, s, columns))
        QThread::yieldCurrentThread();
}

// The body.pose outputs of `graph` (with `sets`) run offline for `frames` at 60 Hz.
std::vector<Pose> runPoses(const QString& graph, const QStringList& sets, int frames)
{
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);
    GraphDocument doc(registry);
    cli::loadGraphOrThrow(graph, doc);
    runs::GraphEditor(doc, graph).applySets(sets);
    ProbeSet probes;
    auto ring = probes.add(doc.findNode("pose"), "pose", typeId<Pose>(), std::size_t(frames) + 16);
    Scheduler s;
    s.submit(runs::compileForRun(doc, &probes, 60.0, graph, runs::Mismatches::Refuse));
    s.runOffline(frames, 60.0);
    std::vector<Pose> poses;
    ring->drain([&](std::int64_t, double, const void* v) { poses.push_back(*static_cast<const Pose*>(v)); });
    return poses;
}

bool samePoseBits(const Pose& a, const Pose& b)
{
    if (a.jointCount != b.jointCount)
        return false;
    for (int j = 0; j < a.jointCount; ++j) {
        const auto& x = a.joints[std::size_t(j)];
        const auto& y = b.joints[std::size_t(j)];
        if (std::memcmp(x.position.data(), y.position.data(), sizeof(double) * 3) != 0
            || std::memcmp(x.rotation.coeffs().data(), y.rotation.coeffs().data(), sizeof(double) * 4) != 0)
            return false;
    }
    return true;
}

} // namespace

class TestTakeRecorder : public QObject {
    Q_OBJECT

private slots:
    // Every number exact (shortest round trip), the columns of the first frame's
    // mask in order, invalid samples as invalid rows, times as pushed.
    void recordedTakeReadsBackExactly()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("t.csv");
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-2, 2);
        std::vector<std::array<TrackerSample, 3>> pushed;
        {
            take::TakeRecorder r(path, {"shoulder", "waist", "tool"}, 120.0, "unit test");
            for (int f = 0; f < 1000; ++f) {   // several queue's worth: the producer waits
                const double t = f / 120.0;
                std::array<TrackerSample, 3> s{sample(u(rng), t), sample(u(rng), t, f % 7 != 0), sample(u(rng), t)};
                pushAll(r, t, s.data(), 0b101);   // shoulder and tool
                pushed.push_back(s);
            }
            QString why;
            QVERIFY2(r.finish(&why), qPrintable(why));
            QCOMPARE(r.framesWritten(), std::int64_t(1000));
            QCOMPARE(r.framesDropped(), std::int64_t(0));
        }
        take::Take t;
        QString why;
        QVERIFY2(take::loadTake(path, &t, &why), qPrintable(why));
        QVERIFY(t.warning.isEmpty());
        QCOMPARE(t.trackers, QStringList({"shoulder", "tool"}));
        QCOMPARE(t.rate, 120.0);
        QCOMPARE(t.source, QString("unit test"));
        QCOMPARE(t.frameCount(), 1000);
        for (int f = 0; f < 1000; ++f) {
            QCOMPARE(t.times[size_t(f)], f / 120.0);
            for (int k : {0, 1}) {
                const TrackerSample& in = pushed[size_t(f)][size_t(k == 0 ? 0 : 2)];
                const TrackerSample& out = t.samples[size_t(k)][size_t(f)];
                QCOMPARE(out.valid, in.valid);
                QVERIFY(out.pose.position == in.pose.position);
                QVERIFY(out.pose.rotation.coeffs() == in.pose.rotation.coeffs());
            }
        }
    }

    // A seek back (the editor's transport looping) is written 1/rate after the
    // previous frame; restart() writes the take again from its first frame; a valid
    // sample the reader would refuse is written invalid and counted.
    void timesNeverGoBackAndRestartRewrites()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("t.csv");
        take::TakeRecorder r(path, {"shoulder"}, 10.0, {});
        TrackerSample s = sample(0.5, 0);
        for (double t : {0.0, 0.1, 0.2, 0.05, 0.15})
            pushAll(r, t, &s, 1);
        TrackerSample bad = sample(0.5, 0);
        bad.pose.position.x() = std::nan("");
        pushAll(r, 0.3, &bad, 1);
        QString why;
        QVERIFY(r.finish(&why));
        QCOMPARE(r.invalidated(), std::int64_t(1));
        take::Take t;
        QVERIFY2(take::loadTake(path, &t, &why), qPrintable(why));
        QCOMPARE(t.frameCount(), 6);
        const std::vector<double> want{0.0, 0.1, 0.2, 0.2 + 0.1, 0.2 + 0.1 + 0.1, 0.2 + 0.1 + 0.1 + 0.1};
        for (int f = 0; f < 6; ++f)
            QCOMPARE(t.times[size_t(f)], want[size_t(f)]);
        QVERIFY(!t.samples[0][5].valid);

        const QString again = tmp.filePath("again.csv");
        take::TakeRecorder r2(again, {"waist"}, 10.0, {});
        for (double tm : {0.0, 0.1, 0.2})
            pushAll(r2, tm, &s, 1);
        r2.restart();
        for (double tm : {0.0, 0.1})
            pushAll(r2, tm, &s, 1);
        QVERIFY(r2.finish(&why));
        QVERIFY2(take::loadTake(again, &t, &why), qPrintable(why));
        QCOMPARE(t.frameCount(), 2);
    }

    void unwritableFileFailsNamingIt()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("no/such/folder/t.csv");
        take::TakeRecorder r(path, {"shoulder"}, 60.0, {});
        const TrackerSample s = sample(0, 0);
        pushAll(r, 0, &s, 1);
        pushAll(r, 1, &s, 1);
        QString why;
        QVERIFY(!r.finish(&why));
        QVERIFY2(why.startsWith(path + ": cannot open"), qPrintable(why));
        QVERIFY(r.failed());
        QCOMPARE(r.framesWritten(), std::int64_t(0));
        QCOMPARE(r.framesDropped(), std::int64_t(2));
    }

    // io.take_recorder on some of source.take's ports: the take it writes holds the
    // connected trackers only, frame for frame what source.take gave; the node's
    // outputs count the frames; a folder that does not exist fails the compile.
    void nodeRecordsTheConnectedTrackers()
    {
        QTemporaryDir tmp;
        const QString out = tmp.filePath("rec.csv");
        NodeRegistry registry;
        nodes::registerBuiltinNodes(registry);
        GraphDocument doc(registry);
        runs::GraphEditor g(doc, "test");
        const NodeId src = g.add("source.take", "take");
        g.setParam(src, "file", kSwordTake);
        const NodeId rec = g.add("io.take_recorder", "rec");
        QVERIFY(registry.find("io.take_recorder")->category == "IO");
        g.setParam(rec, "file", out);
        for (const char* port : {"shoulder", "tool", "left_elbow"})
            g.connect(src, port, rec, port);
        ProbeSet probes;
        auto frames = probes.add(rec, "frames", typeId<Scalar>(), 512);
        auto dropped = probes.add(rec, "dropped", typeId<Scalar>(), 512);
        auto shoulder = probes.add(src, "shoulder", typeId<TrackerSample>(), 512);
        runs::OfflineRunOptions o;
        o.frames = 300;
        o.rate = 60.0;
        o.drainEvery = 100;
        std::vector<TrackerSample> played;
        double lastFrames = 0, lastDropped = -1;
        o.drain = [&] {
            shoulder->drain([&](std::int64_t, double, const void* v) { played.push_back(*static_cast<const TrackerSample*>(v)); });
            frames->drain([&](std::int64_t, double, const void* v) { lastFrames = *static_cast<const double*>(v); });
            dropped->drain([&](std::int64_t, double, const void* v) { lastDropped = *static_cast<const double*>(v); });
        };
        const runs::OfflineRunResult result = runs::runPlanOffline(runs::compileForRun(doc, &probes, 60.0, "test", runs::Mismatches::Refuse), o);
        QVERIFY2(result.problems.isEmpty(), qPrintable(result.problems.join("; ")));
        QCOMPARE(lastFrames, 300.0);
        QCOMPARE(lastDropped, 0.0);
        take::Take t;
        QString why;
        QVERIFY2(take::loadTake(out, &t, &why), qPrintable(why));
        QCOMPARE(t.trackers, QStringList({"shoulder", "tool", "left_elbow"}));
        QCOMPARE(t.frameCount(), 300);
        QCOMPARE(int(played.size()), 300);
        for (int f = 0; f < 300; ++f) {
            QCOMPARE(t.times[size_t(f)], double(f) / 60.0);
            QVERIFY(t.samples[0][size_t(f)].pose.position == played[size_t(f)].pose.position);
            QVERIFY(t.samples[0][size_t(f)].pose.rotation.coeffs() == played[size_t(f)].pose.rotation.coeffs());
        }

        g.setParam(rec, "file", tmp.filePath("missing/rec.csv"));
        Compiler compiler;
        const CompileResult bad = compiler.compile(doc, nullptr, PrepareContext{60.0});
        QVERIFY(!bad.ok());
        QVERIFY2(bad.errors.first().message.contains("cannot write the take: the folder"), qPrintable(bad.errors.first().message));
    }

    // The sword example recorded with --record-take (and --bvh-out), then played from
    // the recorded take: the same body.pose outputs, bit for bit, every frame, and
    // the same BVH file byte for byte.
    void recordedTakeReplaysBitForBit()
    {
        QTemporaryDir tmp;
        const QString takeFile = tmp.filePath("sword-rec.csv"), a = tmp.filePath("a.bvh"), b = tmp.filePath("b.bvh");
        test::CliResult r = test::runCli({"run", kSword, "--frames", "600", "--record-take", takeFile, "--bvh-out", a});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("take: 600 frames recorded to") && r.out.contains("(0 dropped)"), qPrintable(r.out));
        QVERIFY2(r.out.contains("bvh: 600 frames written"), qPrintable(r.out));
        QVERIFY(!QFile::exists(a + ".part"));
        take::Take t;
        QString why;
        QVERIFY2(take::loadTake(takeFile, &t, &why), qPrintable(why));
        take::Take original;
        QVERIFY2(take::loadTake(kSwordTake, &original, &why), qPrintable(why));
        QCOMPARE(t.trackers, original.trackers);   // every tracker the source gives
        QCOMPARE(t.frameCount(), 600);

        r = test::runCli({"run", kSword, "--frames", "600", "--set", "take.file=" + takeFile, "--bvh-out", b});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile fa(a), fb(b);
        QVERIFY(fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly));
        QVERIFY(fa.readAll() == fb.readAll());

        const std::vector<Pose> live = runPoses(kSword, {}, 600);
        const std::vector<Pose> replay = runPoses(kSword, {"take.file=" + takeFile}, 600);
        QCOMPARE(int(live.size()), 600);
        QCOMPARE(int(replay.size()), 600);
        for (int f = 0; f < 600; ++f)
            QVERIFY2(samePoseBits(live[size_t(f)], replay[size_t(f)]), qPrintable(QString("frame %1").arg(f)));
    }

    void cliRecordTakeErrors()
    {
        QTemporaryDir tmp;
        QVERIFY(test::oneLineError(test::runCli({"run", KG_SOURCE_DIR "/examples/graphs/muladd-chain.kgraph", "--record-take",
                                                 tmp.filePath("x.csv")}),
                                   "the graph has no source.take, source.tracker or source.vmc_in node"));
        QVERIFY(test::oneLineError(test::runCli({"run", kSword, "--record-take", tmp.filePath("x.csv"), "--source", "pose"}),
                                   "node 'pose' is a body.pose, not a source.take, source.tracker or source.vmc_in"));
        QVERIFY(test::oneLineError(test::runCli({"run", kSword, "--source", "take"}), "--source needs --record-take", 2));
        QVERIFY(!QFile::exists(tmp.filePath("x.csv")));
    }

    // A live recording (the FASTRAK emulator over a pty, real time on the device
    // clock) killed with SIGKILL mid-take: the take (T.csv) and the BVH (O.bvh.part)
    // read back with their complete frames and the readers' warnings.
    void killedLiveRecordingReadsBack()
    {
        QTemporaryDir tmp;
        QProcess emu;
        emu.start(QStringLiteral(KG_EMU_PATH), {"--take", kSwordTake, "--loop", "--duration", "120"});
        QVERIFY(emu.waitForStarted(5000));
        for (int i = 0; i < 100 && !emu.canReadLine(); ++i)
            emu.waitForReadyRead(100);
        const QString link = QString::fromUtf8(emu.readLine()).trimmed();
        QVERIFY(!link.isEmpty());
        const QString takeFile = tmp.filePath("live.csv"), bvh = tmp.filePath("live.bvh");
        QProcess cli;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("KINEGRAPH_PLUGIN_PATH", QString());
        cli.setProcessEnvironment(env);
        cli.start(QStringLiteral(KG_CLI_PATH),
                  {"run", KG_SOURCE_DIR "/examples/graphs/live-fastrak.kgraph", "--set",
                   QStringLiteral("tracker.source=fastrak:%1?gap=0&reset=0.05").arg(link), "--frames", "100000",
                   "--record-take", takeFile, "--bvh-out", bvh, "--quiet"});
        QVERIFY(cli.waitForStarted(10000));
        // Wait (not a timed assertion: a generous bound on a run that streams at
        // 40 Hz) until both files hold a good number of frames.
        auto lines = [](const QString& f) {
            QFile file(f);
            return file.open(QIODevice::ReadOnly) ? int(file.readAll().count('\n')) : 0;
        };
        QTRY_VERIFY_WITH_TIMEOUT(lines(takeFile) > 80 && lines(bvh + ".part") > 200, 60000);
        QVERIFY(cli.state() == QProcess::Running);
        ::kill(pid_t(cli.processId()), SIGKILL);
        QVERIFY(cli.waitForFinished(10000));
        QCOMPARE(cli.exitStatus(), QProcess::CrashExit);
        emu.kill();
        emu.waitForFinished(5000);

        take::Take t;
        QString why;
        QVERIFY2(take::loadTake(takeFile, &t, &why), qPrintable(why));
        QVERIFY(t.frameCount() > 70);
        QCOMPARE(t.trackers, QStringList({"shoulder", "waist", "tool"}));
        QFile raw(takeFile);
        QVERIFY(raw.open(QIODevice::ReadOnly));
        const bool cutMidLine = !raw.readAll().endsWith('\n');
        QCOMPARE(!t.warning.isEmpty(), cutMidLine);   // a cut line is said, a whole file is not
        if (cutMidLine)
            QVERIFY2(t.warning.contains("the last line is incomplete"), qPrintable(t.warning));
        qInfo("take: %d frames read back%s", t.frameCount(), cutMidLine ? " (the last line was cut)" : "");

        QVERIFY(!QFile::exists(bvh));   // the killed run never finished it
        mocap::BvhReadOptions o;
        o.metresPerUnit = 1.0;
        const std::optional<mocap::MotionClip> clip = mocap::readBvhFile(bvh + ".part", &why, o);
        QVERIFY2(clip, qPrintable(why));
        QVERIFY(clip->frameCount() > 20);
        QVERIFY2(clip->warning.contains("'Frames:' says"), qPrintable(clip->warning));
        QCOMPARE(clip->checkConsistency(), QString());
        qInfo("bvh: %d frames read back: %s", clip->frameCount(), qPrintable(clip->warning));
    }
};

QTEST_GUILESS_MAIN(TestTakeRecorder)
#include "tst_take_recorder.moc"
