// source.tracker: the trackers from a live device or a recording, chosen by the
// `source` URI: a live tracker of whichever vendor claims its scheme
// (devices/live_tracker.h; built in: fastrak:PORT, liberty:usb, patriot:usb, nodes
// naming the same URI sharing one device thread), or a recording: take:FILE.csv or
// mocap:FILE.bvh|.amc (played as source.take plays a take; mocap through the virtual
// capture). The output ports are source.take's, so the pipelines and `calibrate` read
// either node alike.
//
// Live: `stations` maps roles to the device's stations ("shoulder=1,waist=2,tool=3";
// a connected role port without a station fails the compile). Each frame a port
// outputs its station's newest pose, which the device gives in its reference frame in
// Kinegraph's axes and metres, placed in the world by transmitter_position and
// transmitter_yaw (where the user put the tracker's reference; the node knows no
// vendor: its capabilities give the stations and the rate); when the device is not streaming or the
// station's newest record is older than `timeout`, the port holds the last good pose
// with valid false (the pipeline's nodes hold on invalid samples) and problem() says
// why. Records are converted only when a new one arrived. Status outputs: connected,
// streaming, rate (records per second per station, measured), dropped (malformed
// records so far), age (seconds since the shoulder's newest record).
// Threads: configure on the compiling thread (graph/node.h: the editor's compile
// worker; acquires the device, which may open a port); process on the scheduler
// thread reads the device lock-free and allocates nothing.
#include "nodes/body/body_nodes.h"
#include "graph/live_source.h"
#include "take_playback.h"

#include "capture/mocap_take.h"
#include "devices/live_tracker.h"
#include "devices/device_uri.h"
#include "graph/frame_clock.h"
#include "graph/node_spec.h"
#include "graph/resource_cache.h"
#include "io/bounded_file.h"
#include "take/take.h"

#include <QFileInfo>

#include <cmath>

namespace kg::nodes {
namespace {

constexpr int kConnected = kTrackerPortCount, kStreaming = kConnected + 1, kRate = kConnected + 2,
              kDropped = kConnected + 3, kAge = kConnected + 4;

struct LiveState {
    int cursor = 0;
    std::array<std::uint64_t, kTrackerPortCount> sequence{};
    std::array<TrackerSample, kTrackerPortCount> last{};
};

class TrackerSourceNode final : public SpecNode<TrackerSourceNode, LiveState>, public LiveSource {
public:
    static NodeSpec<TrackerSourceNode> spec();

    double sourceDuration() const override { return device_ ? -1.0 : playback_.duration(start_); }

    void process(const FrameContext& f, const PortIO& io) override
    {
        if (!device_) {
            TrackerSample* out[kTrackerPortCount];
            for (int i = 0; i < kTrackerPortCount; ++i)
                out[i] = &io.output<TrackerSample>(i);
            bool finished = false;
            playback_.play(f.time, start_, loop_, &state_.cursor, out, &finished);
            io.output<Scalar>(kConnected) = 1;
            io.output<Scalar>(kStreaming) = finished ? 0 : 1;
            io.output<Scalar>(kRate) = playback_.take->rate;
            io.output<Scalar>(kDropped) = 0;
            io.output<Scalar>(kAge) = 0;
            if (!warning_.isEmpty())
                reportProblem(warning_.constData());   // lives as long as this instance
            return;
        }
        const bool streaming = device_->streaming();
        const double now = devices::steadySeconds();
        double age = -1;
        for (int i = 0; i < kTrackerPortCount; ++i) {
            TrackerSample& out = io.output<TrackerSample>(i);
            const int station = station_[size_t(i)];
            if (station == 0) {
                out = TrackerSample{};
                continue;
            }
            // The device's pose in its reference frame (metres, Kinegraph's axes),
            // converted only when the record is new.
            devices::TrackerWorldSample s;
            device_->readStation(station, &s, state_.sequence[size_t(i)]);
            TrackerSample& last = state_.last[size_t(i)];
            const double sampleAge = s.sequence ? now - s.arrival : 1e9;
            if (i == 0)
                age = s.sequence ? sampleAge : -1;
            // Only a record that will be output as valid replaces the held pose: a
            // dropout holds the last good one exactly.
            bool fresh = s.sequence != 0 && streaming && sampleAge <= timeout_;
            if (fresh && s.sequence != state_.sequence[size_t(i)]) {
                fresh = s.converted;
                if (fresh) {
                    state_.sequence[size_t(i)] = s.sequence;
                    last.pose = mount_ * s.pose;   // where the user placed the tracker's reference
                    last.timestamp = s.arrival;
                    last.quality = s.quality;
                }
            }
            out = last;
            out.valid = fresh;
        }
        io.output<Scalar>(kConnected) = device_->connected() ? 1 : 0;
        io.output<Scalar>(kStreaming) = streaming ? 1 : 0;
        io.output<Scalar>(kRate) = device_->rateHz();
        io.output<Scalar>(kDropped) = double(device_->dropped());
        io.output<Scalar>(kAge) = age;
        if (!device_->connected())
            reportProblem("device not connected (what is there: Devices beside `source` in the inspector, or kinegraph-cli "
                          "devices): holding the last poses");
        else if (!streaming)
            reportProblem("device connected but not streaming (configuring, or stalled): holding the last poses");
        else if (age > timeout_ || age < 0)
            reportProblem("no recent record from the shoulder's station: holding its last pose");
        else
            clearProblem();
    }

    QString unservedOutput(int output) const override
    {
        if (output >= kTrackerPortCount)
            return {};
        if (!device_)
            return output < kRequiredTrackerPorts ? playback_.missingTracker(output, recordingPath_) : QString();
        if (station_[size_t(output)] == 0)
            return QStringLiteral("stations '%1' gives no station for '%2'")
                .arg(io::quoteInput(stations_, 80), QLatin1String(kTrackerPorts[output]));
        return {};
    }

    // A tracker port carries a mapped station (live) or the recording's tracker of that name.
    bool servesOutput(int port) const override
    {
        if (port < 0 || port >= kTrackerPortCount)
            return true;
        return device_ ? station_[size_t(port)] != 0 : playback_.column[size_t(port)] >= 0;
    }

    // LiveSource
    bool isLive() const override { return device_ != nullptr; }
    void attachClock(ExternalClock* clock) override
    {
        if (device_)
            device_->attachClock(clock);
    }
    double liveRate() const override { return device_ ? caps_.cycleRateHz : 0; }
    QString liveStatus() const override
    {
        return device_ ? QStringLiteral("%1: %2").arg(caps_.label, device_->statusLine()) : QString();
    }

private:
    bool configured(QString* error) override
    {
        if (!(timeout_ > 0)) {
            *error = QStringLiteral("timeout: must be above 0 s");
            return false;
        }
        device_.reset();
        // A live tracker of whichever vendor claims the URI's scheme (devices/live_tracker.h).
        if (const devices::TrackerVendor* vendor = devices::trackerVendorFor(source_)) {
            QString why;
            std::shared_ptr<devices::LiveTracker> device = vendor->open(source_, &why);
            if (!device) {
                *error = QStringLiteral("source: %1").arg(why);
                return false;
            }
            caps_ = device->capabilities();
            if (!parseStations(error))
                return false;
            mount_.position = transmitterPosition_;
            mount_.rotation = Quat(Eigen::AngleAxisd(transmitterYawDeg_ * 3.14159265358979323846 / 180.0, Vec3::UnitY()));
            device_ = std::move(device);
            return true;
        }
        // Else a recording: take:FILE.csv, mocap:FILE (a plain path is a take).
        devices::DeviceUri uri;
        if (!devices::parseDeviceUri(source_, &uri, error)) {
            *error = QStringLiteral("source: %1").arg(*error);
            return false;
        }
        QString why;
        std::shared_ptr<const take::Take> take;
        if (uri.kind == devices::DeviceUri::Kind::Take)
            take = ResourceCache::global().load<take::Take>(uri.path, take::loadTake, &why);
        else
            take = ResourceCache::global().load<take::Take>(uri.path, capture::loadMocapTake, &why);
        if (!take) {
            *error = QStringLiteral("source: %1").arg(why);
            return false;
        }
        if (take->frameCount() == 0) {
            *error = QStringLiteral("source: %1: the take has no frames").arg(uri.path);
            return false;
        }
        warning_ = take->warning.toUtf8();   // a file cut short: played, and said (the problem)
        recordingPath_ = uri.path;
        playback_.bind(std::move(take));
        return true;
    }

    bool parseStations(QString* error)
    {
        station_.fill(0);
        const int maxStation = caps_.maxStations;
        for (const QString& item : stations_.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            const QString role = item.section(QLatin1Char('='), 0, 0).trimmed();
            bool ok = false;
            const int st = item.section(QLatin1Char('='), 1).trimmed().toInt(&ok);
            int port = -1;
            for (int i = 0; i < kTrackerPortCount; ++i)
                if (role == QLatin1String(kTrackerPorts[i]))
                    port = i;
            if (port < 0 || !ok || st < 1 || st > maxStation) {
                *error = QStringLiteral("stations: '%1' is not ROLE=STATION (a tracker port name and a station 1..%2)")
                             .arg(io::quoteInput(item, 40))
                             .arg(maxStation);
                return false;
            }
            if (caps_.activeStations != 0 && !(caps_.activeStations & (1u << (st - 1)))) {
                *error = QStringLiteral("stations: %1 is on station %2, which the source does not activate (add it to ?stations=)")
                             .arg(role)
                             .arg(st);
                return false;
            }
            station_[size_t(port)] = st;
        }
        return true;
    }

    QString source_, stations_;
    Vec3 transmitterPosition_ = Vec3(0, 2, 0);
    double transmitterYawDeg_ = 0;
    double timeout_ = 0.25;
    bool loop_ = false;
    double start_ = 0;

    devices::TrackerCapabilities caps_;                 // of device_
    QString recordingPath_;                             // the take or mocap file (not live)
    std::shared_ptr<devices::LiveTracker> device_;     // the vendor's, shared between nodes naming one URI
    TakePlayback playback_;
    QByteArray warning_;   // a recording's reader warning (set in configure only)
    std::array<int, kTrackerPortCount> station_{};
    Transform mount_;
};

NodeSpec<TrackerSourceNode> TrackerSourceNode::spec()
{
    using N = TrackerSourceNode;
    NodeSpec<N> s("source.tracker", "Tracker Source", "Sources",
                  "Trackers from a live Polhemus device (fastrak:/dev/ttyUSB0, liberty:usb, patriot:usb) or a "
                  "recording (take:FILE.csv, mocap:FILE.bvh), with the device's status.");
    for (int i = 0; i < kTrackerPortCount; ++i)
        s.out<TrackerSample>(i, kTrackerPorts[i],
                             "World, metres. Live: the mapped station's newest pose (valid false while it drops out).");
    return s.out<Scalar>(kConnected, "connected", "1 while the device's link is open.")
        .out<Scalar>(kStreaming, "streaming", "1 while records arrive (a recording: until its end).")
        .out<Scalar>(kRate, "rate", "Records per second per station, measured over the last second (Hz).")
        .out<Scalar>(kDropped, "dropped", "Malformed records so far (each counted with its reason in the device status).")
        .out<Scalar>(kAge, "age", "Seconds since the shoulder's newest record (-1 before the first).")
        .deviceUri("source", &N::source_, QStringLiteral("fastrak:/dev/ttyUSB0"),
                   "fastrak:PORT[?baud=115200&format=binary&stations=1,2,3], liberty:usb, patriot:usb, take:FILE.csv, "
                   "mocap:FILE.bvh (files relative to the working directory).")
        .string("stations", &N::stations_, QStringLiteral("shoulder=1,waist=2,tool=3"),
                "Live: ROLE=STATION pairs (roles: the output port names).")
        .vec3("transmitter_position", &N::transmitterPosition_, Vec3(0, 2, 0), {-100.0, 100.0}, "m",
              "Live: the transmitter in the world (y up; default 2 m above the origin, level, +x facing the world's +z).")
        .scalar("transmitter_yaw", &N::transmitterYawDeg_, 0.0, {-180.0, 180.0}, "deg", "Live: the transmitter's yaw about +y.")
        .scalar("timeout", &N::timeout_, 0.25, {0.001, 10.0}, "s", "Live: a station whose newest record is older is invalid.")
        .boolean("loop", &N::loop_, false, "Recording: start again at the end.")
        .scalar("start", &N::start_, 0.0, {0.0, 1e6}, "s", "Recording: take time that frame 0 plays.");
}

} // namespace

NodeTypeInfo trackerSourceNodeType() { return TrackerSourceNode::spec().info(); }

} // namespace kg::nodes
