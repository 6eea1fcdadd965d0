// source.vmc_in: trackers from other apps over the VMC protocol (OSC over UDP):
// SlimeVR's server, a SteamVR bridge, phone apps, Virtual Motion Capture. The output
// ports are source.tracker's, so a pipeline takes either (Replace With swaps them).
//
// `serials` maps roles (the output port names) to the senders' serials
// ("shoulder=LHR-1234,waist=LHR-5678,tool=LHR-9ABC"; the optional trackers --
// elbows, knees, ankles -- the same way). Each frame a port outputs its serial's
// newest pose converted from Unity's frame (timestamp: the arrival, steady clock);
// a serial not heard for `timeout` holds its last pose with valid false and the
// problem says so, as source.tracker does. A frame reads each serial's newest pose:
// a graph that falls behind its datagrams (ticks queue in the clock) gives a late
// frame the poses of a later datagram, as source.tracker does with a device -- the
// newest data, not the frame's own. The graph's frames are the shoulder's
// datagrams (vmc_listener.h: arrival time, or the sender's /VMC/Ext/T with
// clock = sender), so a batch run and the editor run on this clock.
// Nodes naming one address and port share its listener (VmcListener::acquire), so
// a recompile does not lose the socket. Binds to `address` (127.0.0.1 unless the user names another: 0.0.0.0 listens on
// every interface, so other machines can send) and `port`.
// Threads: configure binds and starts the listener (the compiling thread, graph/node.h); process reads
// the slots lock-free and allocates nothing.
#include "nodes/body/body_nodes.h"
#include "graph/live_source.h"
#include "take_playback.h"
#include "vmc_listener.h"

#include "graph/node_spec.h"
#include "io/bounded_file.h"
#include "net/osc_sender.h"
#include "nodes/io/live_io_nodes.h"

namespace kg::nodes {
namespace {

constexpr int kConnected = kTrackerPortCount, kStreaming = kConnected + 1, kRate = kConnected + 2,
              kDropped = kConnected + 3, kAge = kConnected + 4;

enum class VmcClock { Arrival, Sender };
constexpr EnumName<VmcClock> kClocks[] = {{VmcClock::Arrival, "arrival"}, {VmcClock::Sender, "sender"}};

struct VmcInState {
    std::array<std::uint64_t, kTrackerPortCount> sequence{};
    std::array<TrackerSample, kTrackerPortCount> last{};
};

class VmcInNode final : public SpecNode<VmcInNode, VmcInState>, public LiveSource {
public:
    static NodeSpec<VmcInNode> spec();

    void process(const FrameContext&, const PortIO& io) override
    {
        const double now = net::steadyNow();
        double age = -1;
        bool anyFresh = false;
        for (int i = 0; i < kTrackerPortCount; ++i) {
            TrackerSample& out = io.output<TrackerSample>(i);
            const int slot = slotOf_[size_t(i)];
            if (slot < 0) {
                out = TrackerSample{};
                continue;
            }
            VmcSample s;
            listener_->read(slot, &s);
            const double sampleAge = s.sequence ? now - s.arrival : 1e9;
            if (i == 0)
                age = s.sequence ? sampleAge : -1;
            const bool fresh = s.sequence != 0 && sampleAge <= timeout_;
            TrackerSample& last = state_.last[size_t(i)];
            if (fresh && s.sequence != state_.sequence[size_t(i)]) {
                state_.sequence[size_t(i)] = s.sequence;
                last.pose = s.pose();
                last.timestamp = s.arrival;
                last.quality = 1.0f;
            }
            out = last;
            out.valid = fresh;
            anyFresh = anyFresh || fresh;
        }
        const double sinceDatagram = listener_->lastDatagram() >= 0 ? now - listener_->lastDatagram() : 1e9;
        io.output<Scalar>(kConnected) = sinceDatagram <= timeout_ ? 1 : 0;
        io.output<Scalar>(kStreaming) = anyFresh ? 1 : 0;
        io.output<Scalar>(kRate) = listener_->rate(slotOf_[0]);
        io.output<Scalar>(kDropped) = double(listener_->malformed());
        io.output<Scalar>(kAge) = age;
        if (sinceDatagram > timeout_)
            reportProblem("nothing received on the port (is the sender pointed at this address and port?): holding the last poses");
        else if (age < 0 || age > timeout_)
            reportProblem("no recent pose for the shoulder's serial (see serials): holding its last pose");
        else if (listener_->lastMalformed() >= 0 && now - listener_->lastMalformed() < 1.0)
            reportProblem("malformed datagrams dropped (their reason: the log / kinegraph-cli run's summary)");
        else
            clearProblem();
    }

    // The ports `serials` maps (what a recording of this source records).
    bool servesOutput(int output) const override { return output >= kTrackerPortCount || slotOf_[size_t(output)] >= 0; }

    QString unservedOutput(int output) const override
    {
        if (output >= kTrackerPortCount || slotOf_[size_t(output)] >= 0)
            return {};
        return QStringLiteral("serials '%1' gives no serial for '%2'")
            .arg(io::quoteInput(serials_, 80), QLatin1String(kTrackerPorts[output]));
    }

    // LiveSource
    bool isLive() const override { return true; }
    void attachClock(ExternalClock* clock) override
    {
        listener_->attachClock(clock, slotOf_[0], clock_ == VmcClock::Sender, timeout_);
    }
    double liveRate() const override { return rate_; }
    QString liveStatus() const override
    {
        QString s = QStringLiteral("vmc udp %1:%2: %3 datagrams, %4 malformed, %5 untimed, %6 unknown serials, shoulder %7 Hz")
                        .arg(address_)
                        .arg(listener_->port())
                        .arg(listener_->datagrams())
                        .arg(listener_->malformed())
                        .arg(listener_->untimed())
                        .arg(listener_->unknownSerials())
                        .arg(listener_->rate(slotOf_[0]), 0, 'f', 1);
        const QString e = listener_->lastError();
        return e.isEmpty() ? s : s + QStringLiteral(" (last malformed: %1)").arg(e);
    }

private:
    bool configured(QString* error) override
    {
        if (!(timeout_ > 0)) {
            *error = QStringLiteral("timeout: must be above 0 s");
            return false;
        }
        QString why;
        listener_ = VmcListener::acquire(address_.trimmed(), port_, &why);
        if (!listener_) {
            *error = QStringLiteral("address/port: %1").arg(why);
            return false;
        }
        slotOf_.fill(-1);
        for (const QString& raw : serials_.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            const QString item = raw.trimmed();
            const QString role = item.section(QLatin1Char('='), 0, 0).trimmed();
            const QString serial = item.section(QLatin1Char('='), 1).trimmed();
            int port = -1;
            for (int i = 0; i < kTrackerPortCount; ++i)
                if (role == QLatin1String(kTrackerPorts[i]))
                    port = i;
            if (port < 0 || serial.isEmpty() || !item.contains(QLatin1Char('='))) {
                *error = QStringLiteral("serials: '%1' is not ROLE=SERIAL (a tracker port name and the sender's serial)")
                             .arg(io::quoteInput(item, 60));
                return false;
            }
            if (slotOf_[size_t(port)] >= 0) {
                *error = QStringLiteral("serials: '%1' is given twice").arg(role);
                return false;
            }
            const int slot = listener_->slotFor(serial.toStdString());
            if (slot < 0) {
                *error = QStringLiteral("serials: '%1': a serial is at most %2 bytes, and a port's listener takes at most %3")
                             .arg(io::quoteInput(serial, 60))
                             .arg(VmcListener::kMaxSerial)
                             .arg(VmcListener::kMaxSlots);
                return false;
            }
            slotOf_[size_t(port)] = slot;
        }
        if (slotOf_[0] < 0) {
            *error = QStringLiteral("serials: no serial for the shoulder (its datagrams are the graph's frames)");
            return false;
        }
        return true;
    }

    QString serials_, address_;
    int port_ = 39539;
    double timeout_ = 0.25;
    double rate_ = 60;
    VmcClock clock_ = VmcClock::Arrival;
    std::array<int, kTrackerPortCount> slotOf_{};
    std::shared_ptr<VmcListener> listener_;
};

NodeSpec<VmcInNode> VmcInNode::spec()
{
    using N = VmcInNode;
    NodeSpec<N> s("source.vmc_in", "VMC In", "Sources",
                  "Trackers from other apps over the VMC protocol (/VMC/Ext/Tra|Hmd|Con/Pos on a UDP port: SlimeVR, "
                  "SteamVR bridges, phone apps), mapped by serial to the tracker ports.");
    for (int i = 0; i < kTrackerPortCount; ++i)
        s.out<TrackerSample>(i, kTrackerPorts[i], "World, metres: the mapped serial's newest pose (valid false when silent).");
    return s.out<Scalar>(kConnected, "connected", "1 while datagrams arrive (within timeout).")
        .out<Scalar>(kStreaming, "streaming", "1 while a mapped serial is fresh.")
        .out<Scalar>(kRate, "rate", "The shoulder serial's poses per second, over the last second (Hz).")
        .out<Scalar>(kDropped, "dropped", "Malformed datagrams and messages so far.")
        .out<Scalar>(kAge, "age", "Seconds since the shoulder's newest pose (-1 before the first).")
        .string("serials", &N::serials_, QStringLiteral("shoulder=shoulder,waist=waist,tool=tool"),
                "ROLE=SERIAL pairs (roles: the output port names; serials: the sender's /VMC/Ext/Tra/Pos names).")
        .string("address", &N::address_, QStringLiteral("127.0.0.1"),
                "The address to listen on: 127.0.0.1 hears this machine only; 0.0.0.0 every interface (other machines).")
        .integer("port", &N::port_, 39539, {0, 65535}, "", "The UDP port to listen on (VMC's Marionette default: 39539).")
        .scalar("timeout", &N::timeout_, 0.25, {0.001, 10.0}, "s", "A serial silent for longer is invalid (holds its last pose).")
        .scalar("rate", &N::rate_, 60.0, {1.0, 1000.0}, "Hz", "The sender's nominal rate (the graph's nominal rate).")
        .choice("clock", &N::clock_, kClocks, VmcClock::Arrival,
                "Frame times: arrival (this machine's clock) or sender (the datagram's /VMC/Ext/T, no network jitter).");
}

} // namespace

NodeTypeInfo vmcInNodeType() { return VmcInNode::spec().info(); }

} // namespace kg::nodes
