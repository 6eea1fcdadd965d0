// kinegraph-bench-live: what the live outputs cost the frame thread, and how long a
// frame takes to reach the wire. Medians and 99th percentiles.
//
//   vmc_send_ns_per_frame, vrchat_send_ns_per_frame: io.vmc_out's and
//     io.vrchat_trackers' cook time on the scheduler thread in the live example
//     (copy into the sender's queue), every frame sampled; beside them, body.pose's
//     cook time in the same frames as the baseline (ratio).
//   vmc_frame_to_wire_us: an ExternalClock tick (a frame published, as a device
//     publishes it) -> the pipeline's frame -> io.vmc_out -> the sender thread ->
//     the datagram carrying that frame's /VMC/Ext/T received by a loopback socket in
//     this process; 2000 frames at 500 Hz.
//   device_to_wire_us: kinegraph-fastrak-emu over a pty streaming the sword take
//     into examples/graphs/live-fastrak.kgraph with its io.vmc_out on: from the last
//     byte of a cycle's last record written to the pty (the emulator's --stamps) to
//     the datagram of the frame that cycle made, received on loopback; the FASTRAK's
//     own latency (~4 ms) is not in it.
#include "runs/graph_edit.h"
#include "runs/offline_run.h"
#include "graph/frame_clock.h"
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "graph/scheduler.h"
#include "net/osc_packet.h"
#include "net/osc_sender.h"
#include "net/udp_socket.h"
#include "nodes/builtin_library.h"
#include "graph/live_source.h"

#include <QCoreApplication>
#include <QFile>
#include <QProcess>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

using namespace kg;

namespace {

struct Arrival {
    double t;            // steady seconds, when recv returned
    float frameTime;     // the datagram's /VMC/Ext/T; NaN when it has none
    bool frameStart;     // carries /VMC/Ext/OK (or, VRChat, any first datagram)
};

// Receives on a loopback port until stopped, stamping each datagram.
class Sink {
public:
    Sink()
    {
        QString err;
        if (!rx_.bind("127.0.0.1", 0, &err))
            qFatal("%s", qPrintable(err));
        arrivals_.reserve(1 << 16);
        thread_ = std::thread([this] {
            std::vector<std::uint8_t> buf(65536);
            while (!stop_.load()) {
                bool truncated = false;
                const long n = rx_.receive(buf.data(), buf.size(), 20, &truncated);
                if (n <= 0)
                    continue;
                const double t = net::steadyNow();
                Arrival a{t, std::nanf(""), false};
                QString e;
                net::readOscPacket(buf.data(), std::size_t(n), [&](const net::OscMessageView& m) {
                    if (std::strcmp(m.address, "/VMC/Ext/T") == 0)
                        a.frameTime = m.floatArg(0);
                    if (std::strcmp(m.address, "/VMC/Ext/OK") == 0)
                        a.frameStart = true;
                }, &e);
                arrivals_.push_back(a);
            }
        });
    }
    ~Sink() { stopNow(); }
    void stopNow()
    {
        stop_.store(true);
        if (thread_.joinable())
            thread_.join();
    }
    int port() const { return rx_.port(); }
    const std::vector<Arrival>& arrivals() const { return arrivals_; }   // after stopNow()

private:
    net::UdpReceiver rx_;
    std::vector<Arrival> arrivals_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return std::nan("");
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(double(v.size()) * p))];
}

void report(const char* name, const char* unit, const std::vector<double>& v)
{
    std::printf("%s_p50: %.2f %s\n%s_p99: %.2f %s   (n = %zu)\n", name, percentile(v, 0.5), unit, name, percentile(v, 0.99),
                unit, v.size());
}

int opIndex(const Plan& plan, const char* name)
{
    for (std::size_t i = 0; i < plan.opCount(); ++i)
        if (plan.opInfo(i).name == QLatin1String(name))
            return int(i);
    qFatal("no node %s", name);
}

void frameToWire(const NodeRegistry& registry)
{
    const QString path = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/live-vmc.kgraph");
    GraphDocument doc(registry);
    if (!loadGraph(path, doc).ok)
        qFatal("cannot load %s", qPrintable(path));
    Sink vmc, vrc;
    runs::GraphEditor(doc, path).applySets({QStringLiteral("vmc.port=%1").arg(vmc.port()), "vmc.max_rate=1000",
                                           QStringLiteral("vrchat.port=%1").arg(vrc.port()), "vrchat.max_rate=1000"});
    constexpr int kFrames = 2000, kWarmup = 100;
    constexpr double kRate = 500;
    std::unique_ptr<Plan> plan = runs::compileForRun(doc, nullptr, kRate, path, runs::Mismatches::Refuse);
    const int vmcOp = opIndex(*plan, "vmc"), vrcOp = opIndex(*plan, "vrchat"), poseOp = opIndex(*plan, "pose");
    Scheduler s;
    s.setProfileInterval(1);
    s.submit(std::move(plan));
    auto owned = std::make_unique<ExternalClock>(kRate);
    ExternalClock* clock = owned.get();
    s.start(std::move(owned));
    std::vector<double> ticks, vmcNs, vrcNs, poseNs;
    double next = net::steadyNow();
    for (int k = 0; k < kFrames; ++k) {
        while (net::steadyNow() < next)
            std::this_thread::sleep_for(std::chrono::microseconds(50));
        const double t = net::steadyNow();
        ticks.push_back(t);
        clock->tick(t);
        while (s.framesCooked() < k + 1)
            std::this_thread::yield();
        const Plan* p = s.currentPlan();
        if (k >= kWarmup) {
            vmcNs.push_back(p->opStats(std::size_t(vmcOp)).lastNs.load());
            vrcNs.push_back(p->opStats(std::size_t(vrcOp)).lastNs.load());
            poseNs.push_back(p->opStats(std::size_t(poseOp)).lastNs.load());
        }
        next += 1.0 / kRate;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    s.stop();
    vmc.stopNow();
    vrc.stopNow();
    report("vmc_send_ns_per_frame", "ns", vmcNs);
    report("vrchat_send_ns_per_frame", "ns", vrcNs);
    report("baseline_body_pose_ns_per_frame", "ns", poseNs);
    std::printf("vmc_send_over_body_pose: %.2f\nvrchat_send_over_body_pose: %.2f\n",
                percentile(vmcNs, 0.5) / percentile(poseNs, 0.5), percentile(vrcNs, 0.5) / percentile(poseNs, 0.5));
    std::vector<double> wire;
    std::size_t largestFrames = 0;
    for (const Arrival& a : vmc.arrivals()) {
        if (std::isnan(a.frameTime))
            continue;
        const int k = int(std::lround(double(a.frameTime) * kRate));   // ticks are 1/kRate apart, from frame 0
        if (k < kWarmup || k >= kFrames)
            continue;
        wire.push_back((a.t - (ticks[0] + a.frameTime)) * 1e6);
        ++largestFrames;
    }
    report("vmc_frame_to_wire_us", "us", wire);
    std::printf("vmc_datagrams: %zu for %d frames; vrchat_datagrams: %zu\n", vmc.arrivals().size(), kFrames,
                vrc.arrivals().size());
}

void deviceToWire(const NodeRegistry& registry)
{
    QProcess emu;
    const QString stamps = QStringLiteral("/tmp/kinegraph-bench-live-stamps-%1.txt").arg(QCoreApplication::applicationPid());
    const QString link = QStringLiteral("/tmp/kinegraph-bench-live-%1").arg(QCoreApplication::applicationPid());
    constexpr int kFrames = 600;   // 15 s of FASTRAK cycles (40 Hz with three stations)
    emu.start(QStringLiteral(KG_EMU_PATH), {"--take", KG_SOURCE_DIR "/examples/takes/sword-02_07.csv", "--loop", "--link", link,
                                            "--stamps", stamps, "--duration", QString::number(kFrames / 40.0 + 3)});
    if (!emu.waitForStarted() || !emu.waitForReadyRead(10000))
        qFatal("the emulator did not start");
    const QString path = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/live-fastrak.kgraph");
    GraphDocument doc(registry);
    if (!loadGraph(path, doc).ok)
        qFatal("cannot load %s", qPrintable(path));
    Sink vmc;
    runs::GraphEditor(doc, path).applySets({"tracker.source=fastrak:" + link, "vmc.enabled=true",
                                           QStringLiteral("vmc.port=%1").arg(vmc.port()), "vmc.max_rate=1000"});
    std::unique_ptr<Plan> plan = runs::compileForRun(doc, nullptr, 40.0, path, runs::Mismatches::Refuse);
    LiveSource* live = findLiveSource(*plan);
    if (!live)
        qFatal("no live source");
    runs::OfflineRunOptions o;
    o.frames = kFrames;
    o.rate = live->liveRate();
    o.label = path;
    runs::runPlanLive(std::move(plan), *live, o, 20.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    vmc.stopNow();
    emu.terminate();
    emu.waitForFinished(10000);
    QFile f(stamps);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("no stamps from the emulator");
    std::vector<double> written;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (!line.isEmpty())
            written.push_back(line.toDouble());
    QFile::remove(stamps);
    // Each frame's datagram against the newest cycle end written before it (the
    // pipeline keeps up: a frame takes far less than a cycle's 25 ms).
    std::vector<double> latency;
    for (const Arrival& a : vmc.arrivals()) {
        if (!a.frameStart)
            continue;
        const auto it = std::upper_bound(written.begin(), written.end(), a.t);
        if (it == written.begin())
            continue;
        latency.push_back((a.t - *(it - 1)) * 1e6);
    }
    if (latency.size() > 50)
        latency.erase(latency.begin(), latency.begin() + 20);   // warm-up
    report("device_to_wire_us", "us", latency);
    std::printf("device cycles written: %zu, frames on the wire: %zu\n", written.size(), latency.size());
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    NodeRegistry registry;
    nodes::registerBuiltinNodes(registry);
    std::printf("kinegraph-bench-live (%s build)\n", KG_BENCH_BUILD_TYPE);
    frameToWire(registry);
    deviceToWire(registry);
    return 0;
}
