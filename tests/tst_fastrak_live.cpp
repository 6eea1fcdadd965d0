// The FASTRAK driver against the emulator over a real pseudo-terminal: streaming in
// ASCII and binary, the accelerated ten-minute fault run (every record accounted
// for, every fault counted with its reason, the pipeline cooking throughout), an
// unplug and replug, and `kinegraph-cli run` on the live example.
#include "support/cli_process.h"
#include "support/mocap_data.h"

#include "app/cli_common.h"
#include "runs/graph_edit.h"
#include "runs/offline_run.h"
#include "devices/device_hub.h"
#include "devices/serial_transport.h"
#include "devices/tracker_device.h"
#include "graph/compiler.h"
#include "graph/frame_clock.h"
#include "graph/graph_document.h"
#include "graph/node_registry.h"
#include "graph/probe.h"
#include "graph/scheduler.h"
#include "nodes/builtin_library.h"
#include "graph/live_source.h"
#include "body/body_file.h"
#include "take/take.h"
#include "support/fastrak_emulator.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <chrono>
#include <thread>

using namespace kg;
using namespace kg::devices;
using kg::test::Emulator;

namespace {

const QString kTake = QStringLiteral(KG_SOURCE_DIR "/examples/takes/sword-02_07.csv");

polhemus::SessionConfig fastConfig(bool binary)
{
    polhemus::SessionConfig c;
    c.binary = binary;
    c.commandGapSeconds = 0;
    c.resetSeconds = 0.05;
    c.stallSeconds = 0.2;
    c.lostSeconds = 1.5;
    return c;
}

std::unique_ptr<TrackerDevice> makeDevice(const QString& link, const polhemus::SessionConfig& c)
{
    auto d = std::make_unique<TrackerDevice>(c, [link] { return std::make_unique<SerialTransport>(link, 115200); }, link);
    d->reopenSeconds = 0.2;
    return d;
}

// Waits until the device's delivered + dropped count has not moved for `quietMs`.
void waitForQuiet(const TrackerDevice& d, int quietMs)
{
    std::uint64_t last = ~0ull;
    QElapsedTimer t;
    t.start();
    for (;;) {
        const DeviceStatus s = d.status();
        const std::uint64_t now = s.delivered + s.dropped;
        if (now != last) {
            last = now;
            t.restart();
        } else if (t.elapsed() > quietMs) {
            return;
        }
        QTest::qWait(20);
    }
}

double nearestTakeDistance(const take::Take& take, int column, const Transform& pose, double* angleDeg)
{
    double best = 1e9;
    for (int f = 0; f < take.frameCount(); ++f) {
        const TrackerSample& s = take.samples[size_t(column)][size_t(f)];
        const double d = (s.pose.position - pose.position).norm();
        if (d < best) {
            best = d;
            *angleDeg = s.pose.rotation.angularDistance(pose.rotation) * 180.0 / 3.14159265358979;
        }
    }
    return best;
}

} // namespace

class TestFastrakLive : public QObject {
    Q_OBJECT
private slots:
    void streamsTheTake_data()
    {
        QTest::addColumn<bool>("binary");
        QTest::newRow("ascii") << false;
        QTest::newRow("binary") << true;
    }
    void streamsTheTake()
    {
        QFETCH(bool, binary);
        Emulator emu;
        QVERIFY(emu.start({"--take", kTake, "--duration", "3"}));
        auto device = makeDevice(emu.link, fastConfig(binary));
        device->start();
        // The real rate: 120 Hz shared by three stations.
        QTRY_VERIFY_WITH_TIMEOUT(device->status().streaming, 5000);
        QTest::qWait(1500);
        const double rate = device->rateHz();
        QVERIFY2(rate > 34 && rate < 46, qPrintable(QString::number(rate)));
        const QJsonObject sent = emu.finish(10000);
        waitForQuiet(*device, 300);
        const DeviceStatus s = device->status();
        QCOMPARE(qint64(s.delivered), sent.value("good").toInteger());
        QCOMPARE(qint64(s.dropped), qint64(0));
        QCOMPARE(s.activeStations, 0x7u);
        QCOMPARE(s.stationStatus[0], ' ');
        // The poses come back in the world frame: each station's newest record is
        // one of the take's samples of its tracker (ASCII: 0.01 cm, 0.0001 quaternion).
        take::Take take;
        QString error;
        QVERIFY2(take::loadTake(kTake, &take, &error), qPrintable(error));
        Transform mount;
        mount.position = Vec3(0, 2, 0);
        const char* roles[] = {"shoulder", "waist", "tool"};
        for (int st = 1; st <= 3; ++st) {
            StationSample sample;
            QVERIFY(device->feed().read(st, &sample));
            QVERIFY(sample.sequence > 0);
            Transform pose;
            QVERIFY(polhemus::recordToWorld(sample.record, polhemus::Units::Centimetres, mount, &pose));
            double angle = 0;
            const double d = nearestTakeDistance(take, take.trackerIndex(roles[st - 1]), pose, &angle);
            QVERIFY2(d < 0.001 && angle < 0.05, qPrintable(QStringLiteral("station %1: %2 m, %3 deg").arg(st).arg(d).arg(angle)));
        }
    }

    void faultRunOfTenMinutes()
    {
        // 600 s of device time at 40x: 72,000 record slots, a fault every 10 s on average.
        Emulator emu;
        QVERIFY(emu.start({"--take", kTake, "--loop", "--speed", "40", "--duration", "600", "--faults",
                           "garbage,truncate,station,stall,disconnect", "--fault-every", "10", "--seed", "5",
                           "--stall-seconds", "0.4", "--disconnect-seconds", "0.2"}));
        // The pipeline: the live example on the emulator, real time on the device clock.
        NodeRegistry registry;
        nodes::registerBuiltinNodes(registry);
        GraphDocument doc(registry);
        const QString graph = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/live-fastrak.kgraph");
        cli::loadGraphOrThrow(graph, doc);
        const QString source = QStringLiteral("fastrak:%1?gap=0&reset=0.05&stall=0.2&lost=1.5").arg(emu.link);
        runs::GraphEditor(doc, graph).applySets({QStringLiteral("tracker.source=") + source});
        ProbeSet probes;
        const NodeId tracker = doc.findNode("tracker");
        auto shoulder = probes.add(tracker, "shoulder", typeId<TrackerSample>(), 1 << 14);
        std::unique_ptr<Plan> plan = runs::compileForRun(doc, &probes, 40.0, graph, runs::Mismatches::Refuse);
        LiveSource* live = findLiveSource(*plan);
        QVERIFY(live);
        DeviceUri uri;
        QString error;
        QVERIFY2(parseDeviceUri(source, &uri, &error), qPrintable(error));
        std::shared_ptr<TrackerDevice> device = DeviceHub::global().acquire(uri);   // the node's own
        device->reopenSeconds = 0.2;
        Scheduler scheduler;
        scheduler.submit(std::move(plan));
        auto clock = std::make_unique<ExternalClock>(live->liveRate());
        ExternalClock* clockPtr = clock.get();
        live->attachClock(clockPtr);
        QVERIFY(scheduler.start(std::move(clock)));

        int invalid = 0, valid = 0, heldWrong = 0;
        Transform lastValid;
        bool haveValid = false;
        auto drain = [&] {
            shoulder->drain([&](std::int64_t, double, const void* v) {
                const auto& s = *static_cast<const TrackerSample*>(v);
                if (s.valid) {
                    ++valid;
                    lastValid = s.pose;
                    haveValid = true;
                } else {
                    ++invalid;
                    if (haveValid && (s.pose.position - lastValid.position).norm() > 1e-12)
                        ++heldWrong;   // a dropout must hold the last good pose
                }
            });
        };
        while (emu.process.state() != QProcess::NotRunning) {
            drain();
            emu.process.waitForFinished(50);
        }
        const QJsonObject sent = emu.finish(1000);
        waitForQuiet(*device, 500);
        drain();
        live->attachClock(nullptr);
        scheduler.stop();
        const DeviceStatus s = device->status();
        qInfo("emulator: %s", QJsonDocument(sent).toJson(QJsonDocument::Compact).constData());
        qInfo("driver: delivered %llu dropped %llu (truncated %llu, bad_station %llu, bad_field %llu, bad_terminator %llu, "
              "out_of_range %llu) garbage %llu bytes, stalls %llu, reconnects %llu; frames cooked %lld, overruns %llu",
              (unsigned long long)s.delivered, (unsigned long long)s.dropped,
              (unsigned long long)s.faults[size_t(polhemus::ParseFault::Truncated)],
              (unsigned long long)s.faults[size_t(polhemus::ParseFault::BadStation)],
              (unsigned long long)s.faults[size_t(polhemus::ParseFault::BadField)],
              (unsigned long long)s.faults[size_t(polhemus::ParseFault::BadTerminator)],
              (unsigned long long)s.faults[size_t(polhemus::ParseFault::OutOfRange)], (unsigned long long)s.garbageBytes,
              (unsigned long long)s.stalls, (unsigned long long)s.reconnects, (long long)scheduler.framesCooked(),
              (unsigned long long)clockPtr->overruns());
        QVERIFY(sent.value("sent").toInteger() >= 70000);
        QVERIFY(sent.value("truncated").toInteger() > 0 && sent.value("station").toInteger() > 0);
        QVERIFY(sent.value("stalls").toInteger() > 0 && sent.value("disconnects").toInteger() > 0);
        QVERIFY(sent.value("garbage_bytes").toInteger() > 0);
        // Every record accounted for, each fault with its reason.
        QCOMPARE(qint64(s.delivered + s.dropped), sent.value("sent").toInteger());
        QCOMPARE(qint64(s.delivered), sent.value("good").toInteger());
        QCOMPARE(qint64(s.faults[size_t(polhemus::ParseFault::Truncated)]), sent.value("truncated").toInteger());
        QCOMPARE(qint64(s.faults[size_t(polhemus::ParseFault::BadStation)]), sent.value("station").toInteger());
        QVERIFY(qint64(s.garbageBytes) >= sent.value("garbage_bytes").toInteger());
        QCOMPARE(qint64(s.reconnects), sent.value("disconnects").toInteger());
        QVERIFY(qint64(s.stalls) >= sent.value("stalls").toInteger());
        // The pipeline cooked a frame per device cycle throughout, and held the last
        // good pose (valid false) while the device was away.
        QVERIFY(scheduler.framesCooked() > qint64(s.delivered / 3) * 9 / 10);
        QVERIFY(valid > 0 && invalid > 0);
        QCOMPARE(heldWrong, 0);
    }

    void unplugAndReplugResumes()
    {
        Emulator emu;
        QVERIFY(emu.start({"--take", kTake, "--loop", "--duration", "6", "--faults", "disconnect", "--fault-every", "1.5",
                           "--seed", "2", "--disconnect-seconds", "0.3"}));
        auto device = makeDevice(emu.link, fastConfig(true));
        device->start();
        QTRY_VERIFY_WITH_TIMEOUT(device->status().reconnects >= 1, 10000);
        const std::uint64_t before = device->status().delivered;
        QTRY_VERIFY_WITH_TIMEOUT(device->status().streaming && device->status().delivered > before + 20, 5000);
        emu.finish(20000);
    }

    void cliRunsTheLiveExample()
    {
        Emulator emu;
        QVERIFY(emu.start({"--take", kTake, "--loop", "--duration", "60"}));
        const test::CliProcessResult r = test::runCliProcess(
            {"run", KG_SOURCE_DIR "/examples/graphs/live-fastrak.kgraph", "--set",
             QStringLiteral("tracker.source=fastrak:%1?gap=0&reset=0.05").arg(emu.link), "--frames", "80"},
            30000);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.out.contains("frames: 80 at 40 Hz"), r.out.constData());
        QVERIFY2(r.out.contains("live: fastrak:") && r.out.contains("connected, streaming"), r.out.constData());
    }

    // Performer set-up on live trackers: the emulator streams CMU 02_07 through the
    // virtual capture from its stillest half second (18.25 s on; see
    // tst_calibration), stations 1-3 the trunk and tool trackers, 4 the left knee;
    // `calibrate` averages half a second of the live stream. The body must agree
    // with the one `convert` measures with its calibration frame in that window: the
    // tracker offsets within 8 deg of convert's (the stance assumption absorbs the
    // trunk's tilt, 5.8 and 5.5 deg here: tst_calibration shows it is that), the left
    // knee's calibration swivel within 0.5 deg (the leg the knee tracker sees), the
    // other limbs convert's, as the base body gives them.
    void calibratesOnTheEmulatorStreamingMocap()
    {
        REQUIRE_MOCAP_DATA(dir);
        QTemporaryDir tmp;
        const QString bodyFile = tmp.filePath("02_07.json"), out = tmp.filePath("cal.json");
        const test::CliProcessResult conv = test::runCliProcess(
            {"convert", dir + "/02_07_iclone.bvh", "--calibration-frame", "1110", "--take", tmp.filePath("02_07.csv"), "--body", bodyFile});
        QVERIFY2(conv.exitCode == 0, conv.err.constData());
        Emulator emu;
        QVERIFY(emu.start({"--mocap", dir + "/02_07_iclone.bvh", "--start", "18.25", "--duration", "20", "--station4", "left_knee"}));
        const test::CliProcessResult r = test::runCliProcess(
            {"calibrate", KG_SOURCE_DIR "/examples/graphs/live-fastrak.kgraph", "--set",
             QStringLiteral("tracker.source=fastrak:%1?gap=0&reset=0.05&stations=1,2,3,4").arg(emu.link), "--set",
             "tracker.stations=shoulder=1,waist=2,tool=3,left_knee=4", "--set", "performer.file=" + bodyFile, "--body",
             bodyFile, "--seconds", "0.5", "--out", out},
            30000);
        QVERIFY2(r.exitCode == 0, (r.err + r.out).constData());
        qInfo("%s", r.out.trimmed().constData());
        body::BodyDimensions convert, cal;
        QString why;
        QVERIFY2(body::loadBodyFile(bodyFile, &convert, &why), qPrintable(why));
        QVERIFY2(body::loadBodyFile(out, &cal, &why), qPrintable(why));
        const double shoulder = cal.shoulderTrackerToChest.rotation.angularDistance(convert.shoulderTrackerToChest.rotation) * 57.2957795;
        const double waist = cal.waistTrackerToWaist.rotation.angularDistance(convert.waistTrackerToWaist.rotation) * 57.2957795;
        const double knee = cal.calibrationSwivel[size_t(body::Limb::LeftLeg)] - convert.calibrationSwivel[size_t(body::Limb::LeftLeg)];
        qInfo("live calibration vs convert: shoulder offset %.2f deg, waist offset %.2f deg, left knee swivel %+.2f deg", shoulder, waist, knee);
        QVERIFY(shoulder < 8.0 && waist < 8.0);
        QVERIFY(std::abs(knee) < 0.5);
        QCOMPARE(cal.calibrationSwivel[size_t(body::Limb::RightLeg)], convert.calibrationSwivel[size_t(body::Limb::RightLeg)]);
        QCOMPARE(cal.shoulderTrackerToChest.position, convert.shoulderTrackerToChest.position);
        emu.finish(1000);
    }

    void cliListsDevices()
    {
        // CI machines have no trackers: both lists are there, and say so.
        const test::CliProcessResult r = test::runCliProcess({"devices"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.out.contains("serial ports: ") && r.out.contains("polhemus usb: "), r.out.constData());
        const test::CliProcessResult bad = test::runCliProcess({"devices", "extra"});
        QCOMPARE(bad.exitCode, 2);
    }

    void cliNamesAnAbsentDevice()
    {
        const test::CliProcessResult r = test::runCliProcess(
            {"run", KG_SOURCE_DIR "/examples/graphs/live-fastrak.kgraph", "--set",
             "tracker.source=fastrak:/dev/kinegraph-no-such-port", "--frames", "10"},
            60000);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("/dev/kinegraph-no-such-port") && r.err.contains("no frame for"), r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestFastrakLive)
#include "tst_fastrak_live.moc"
