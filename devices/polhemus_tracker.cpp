#include "polhemus_tracker.h"

#include "device_hub.h"
#include "polhemus/fastrak_protocol.h"
#include "polhemus/liberty_protocol.h"
#include "polhemus/polhemus_frame.h"

namespace kg::devices {

TrackerCapabilities polhemusCapabilities(const DeviceUri& uri)
{
    TrackerCapabilities c;
    c.units = uri.session.units == polhemus::Units::Inches ? QStringLiteral("in") : QStringLiteral("cm");
    switch (uri.kind) {
    case DeviceUri::Kind::Fastrak:
        c.model = QStringLiteral("Polhemus FASTRAK");
        c.label = QStringLiteral("fastrak:") + uri.path;
        c.maxStations = polhemus::fastrak::kMaxStations;
        c.activeStations = uri.session.stations;
        c.cycleRateHz = polhemus::fastrak::stationRate(__builtin_popcount(uri.session.stations));
        break;
    case DeviceUri::Kind::Patriot:
        c.model = QStringLiteral("Polhemus Patriot");
        c.label = QStringLiteral("usb");
        c.maxStations = polhemus::liberty::kMaxStationsPatriot;
        c.cycleRateHz = polhemus::liberty::modelRateHz(polhemus::liberty::Model::Patriot);
        break;
    default:
        c.model = QStringLiteral("Polhemus Liberty");
        c.label = QStringLiteral("usb");
        c.maxStations = polhemus::liberty::kMaxStationsLiberty;
        c.cycleRateHz = polhemus::liberty::modelRateHz(polhemus::liberty::Model::Liberty);
        break;
    }
    return c;
}

PolhemusTracker::PolhemusTracker(std::shared_ptr<TrackerDevice> device, DeviceUri uri)
    : device_(std::move(device)), uri_(std::move(uri)), caps_(polhemusCapabilities(uri_))
{
}

bool PolhemusTracker::readStation(int station, TrackerWorldSample* out, std::uint64_t known) const noexcept
{
    StationSample s;
    if (!device_->feed().read(station, &s))
        return false;
    out->sequence = s.sequence;
    out->arrival = s.arrival;
    out->quality = s.record.status == ' ' ? 1.0f : 0.5f;   // a status letter: a weak or noisy fix
    out->converted = s.sequence != 0 && s.sequence != known
                     && polhemus::recordToWorld(s.record, uri_.session.units, Transform{}, &out->pose);
    return true;
}

QString PolhemusTracker::statusLine() const
{
    const DeviceStatus s = device_->status();
    return QStringLiteral("%1, %2, %3 records, %4 dropped, %5 Hz%6")
        .arg(s.connected ? QStringLiteral("connected") : QStringLiteral("not connected"), s.state)
        .arg(s.delivered)
        .arg(s.dropped)
        .arg(s.rateHz, 0, 'f', 1)
        .arg(s.problem.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(s.problem));
}

TrackerVendor polhemusVendor()
{
    TrackerVendor v;
    v.name = QStringLiteral("polhemus");
    v.schemes = {QStringLiteral("fastrak"), QStringLiteral("liberty"), QStringLiteral("patriot")};
    v.open = [](const QString& text, QString* error) -> std::shared_ptr<LiveTracker> {
        DeviceUri uri;
        if (!parseDeviceUri(text, &uri, error))
            return nullptr;
        if (!uri.live()) {
            *error = QStringLiteral("'%1' is not a live device").arg(text);
            return nullptr;
        }
        return std::make_shared<PolhemusTracker>(DeviceHub::global().acquire(uri), uri);
    };
    return v;
}

} // namespace kg::devices
