// A second tracker vendor, registered from outside nodes/ (devices/live_tracker.h):
// source.tracker opens it by its URI scheme, checks its stations against the
// vendor's capabilities, runs at its cycle rate and outputs its poses placed in the
// world by the node's transmitter_position / transmitter_yaw, knowing nothing of the
// vendor. Issue 23, section 3: the node used to call the Polhemus conversion and
// keep the Polhemus models' rates and station limits itself.
#include "devices/live_tracker.h"
#include "graph/compiler.h"
#include "graph/graph_document.h"
#include "graph/live_source.h"
#include "graph/node_registry.h"
#include "graph/probe.h"
#include "graph/scheduler.h"
#include "nodes/builtin_library.h"

#include <QTest>

#include <atomic>

using namespace kg;

namespace {

// Three stations of six, at 50 Hz; station s stands at (s, 0, 0) m in the tracker's
// frame, turned 90 deg about +y.
class FakeTracker final : public devices::LiveTracker {
public:
    devices::TrackerCapabilities capabilities() const override
    {
        devices::TrackerCapabilities c;
        c.model = QStringLiteral("Fake Rig");
        c.label = QStringLiteral("fake:rig");
        c.maxStations = 6;
        c.activeStations = 0b000111;
        c.cycleRateHz = 50;
        c.units = QStringLiteral("m");
        return c;
    }
    bool readStation(int station, devices::TrackerWorldSample* out, std::uint64_t known) const noexcept override
    {
        if (station < 1 || station > 6)
            return false;
        reads.fetch_add(1, std::memory_order_relaxed);
        out->sequence = 1;
        out->arrival = devices::steadySeconds();
        out->quality = 1.0f;
        out->converted = known != 1;
        if (out->converted)
            out->pose = Transform{Vec3(station, 0, 0), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()))};
        return true;
    }
    bool connected() const noexcept override { return true; }
    bool streaming() const noexcept override { return true; }
    double rateHz() const noexcept override { return 50; }
    std::uint64_t dropped() const noexcept override { return 0; }
    QString statusLine() const override { return QStringLiteral("connected, streaming"); }
    void attachClock(ExternalClock*) noexcept override {}
    mutable std::atomic<int> reads{0};
};

std::shared_ptr<FakeTracker> g_fake;

} // namespace

class TestTrackerVendor : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase()
    {
        nodes::registerBuiltinNodes(registry_);
        g_fake = std::make_shared<FakeTracker>();
        devices::TrackerVendor v;
        v.name = QStringLiteral("fake");
        v.schemes = {QStringLiteral("fake")};
        v.open = [](const QString& uri, QString* error) -> std::shared_ptr<devices::LiveTracker> {
            if (!uri.startsWith(QLatin1String("fake:rig"))) {
                *error = QStringLiteral("%1: no such rig").arg(uri);
                return nullptr;
            }
            return g_fake;
        };
        QVERIFY(devices::registerTrackerVendor(v));
        // A scheme that is taken is refused (the built-in Polhemus one here).
        devices::TrackerVendor clash;
        clash.name = QStringLiteral("clash");
        clash.schemes = {QStringLiteral("fastrak")};
        clash.open = v.open;
        QVERIFY(!devices::registerTrackerVendor(clash));
        QCOMPARE(devices::trackerVendorFor(QStringLiteral("fastrak:/dev/ttyUSB0"))->name, QStringLiteral("polhemus"));
        QCOMPARE(devices::trackerVendorFor(QStringLiteral("fake:rig"))->name, QStringLiteral("fake"));
        QVERIFY(!devices::trackerVendorFor(QStringLiteral("take:x.csv")));
    }

    void theNodeRunsAVendorItDoesNotKnow()
    {
        GraphDocument doc(registry_);
        const NodeId n = doc.addNode(QStringLiteral("source.tracker"), QStringLiteral("tracker"));
        QVERIFY(doc.setParam(n, QStringLiteral("source"), QStringLiteral("fake:rig")));
        QVERIFY(doc.setParam(n, QStringLiteral("stations"), QStringLiteral("shoulder=1,waist=2,tool=3")));
        QVERIFY(doc.setParam(n, QStringLiteral("transmitter_yaw"), 90.0));
        ProbeSet probes;
        auto shoulder = probes.add(n, QStringLiteral("shoulder"), typeId<TrackerSample>(), 64);
        auto tool = probes.add(n, QStringLiteral("tool"), typeId<TrackerSample>(), 64);
        Compiler compiler;
        CompileResult r = compiler.compile(doc, &probes, {});
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        LiveSource* live = findLiveSource(*r.plan);
        QVERIFY(live);
        QCOMPARE(live->liveRate(), 50.0);   // the vendor's cycle rate
        QVERIFY2(live->liveStatus().startsWith(QLatin1String("fake:rig: connected")), qPrintable(live->liveStatus()));
        Scheduler scheduler;
        scheduler.submit(std::move(r.plan));
        QCOMPARE(scheduler.runOffline(5, 50.0), std::int64_t(5));
        int samples = 0;
        shoulder->drain([&](std::int64_t, double, const void* v) {
            const auto& s = *static_cast<const TrackerSample*>(v);
            QVERIFY(s.valid);
            // Station 1 at (1, 0, 0) in the tracker's frame; the reference 2 m up, turned
            // 90 deg about +y: (0, 2, -1) in the world.
            QVERIFY2((s.pose.position - Vec3(0, 2, -1)).norm() < 1e-9, qPrintable(QStringLiteral("%1 %2 %3")
                                                                               .arg(s.pose.position.x()).arg(s.pose.position.y())
                                                                               .arg(s.pose.position.z())));
            QVERIFY(s.pose.rotation.angularDistance(Quat(Eigen::AngleAxisd(M_PI, Vec3::UnitY()))) < 1e-9);
            ++samples;
        });
        QCOMPARE(samples, 5);
        tool->drain([&](std::int64_t, double, const void* v) {
            QVERIFY((static_cast<const TrackerSample*>(v)->pose.position - Vec3(0, 2, -3)).norm() < 1e-9);
        });
    }

    void stationsAreCheckedAgainstTheVendorsCapabilities()
    {
        GraphDocument doc(registry_);
        const NodeId n = doc.addNode(QStringLiteral("source.tracker"), QStringLiteral("tracker"));
        QVERIFY(doc.setParam(n, QStringLiteral("source"), QStringLiteral("fake:rig")));
        Compiler compiler;
        QVERIFY(doc.setParam(n, QStringLiteral("stations"), QStringLiteral("shoulder=1,waist=2,tool=7")));
        CompileResult r = compiler.compile(doc, nullptr, {});
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QLatin1String("a station 1..6")), qPrintable(r.errorText()));
        QVERIFY(doc.setParam(n, QStringLiteral("stations"), QStringLiteral("shoulder=1,waist=2,tool=5")));
        r = compiler.compile(doc, nullptr, {});
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QLatin1String("tool is on station 5, which the source does not activate")),
                 qPrintable(r.errorText()));
        QVERIFY(doc.setParam(n, QStringLiteral("source"), QStringLiteral("fake:other")));
        r = compiler.compile(doc, nullptr, {});
        QVERIFY2(r.errorText().contains(QLatin1String("source: fake:other: no such rig")), qPrintable(r.errorText()));
    }
};

QTEST_GUILESS_MAIN(TestTrackerVendor)
#include "tst_tracker_vendor.moc"
