// A live tracker as the graph sees it, whatever the vendor: what it can do (its
// capabilities) and, per station, the newest pose in the tracker system's reference
// frame, already in Kinegraph's axes and units (right-handed, +y up, metres; a
// rotation from the sensor to that frame). Where that reference sits in the world is
// the user's (source.tracker's transmitter_position / transmitter_yaw): the node
// composes it, knowing no vendor. A vendor (devices/polhemus_tracker.h for FASTRAK,
// Liberty and Patriot) registers the URI schemes it opens; a second vendor plugs in
// with registerTrackerVendor and nothing under nodes/ changes.
//
// Threads: open() from a node's configure (the compiling thread, graph/node.h);
// readStation, connected, streaming, rateHz, dropped from any thread, lock-free and
// without allocation (the scheduler thread reads them every frame); statusLine and
// capabilities from any thread but the scheduler's. The registry takes a mutex
// (registration and lookup at configure time only).
#pragma once

#include "graph/value_types.h"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <functional>
#include <memory>

namespace kg {
class ExternalClock;
}

namespace kg::devices {

// The devices' time base: a monotonic clock in seconds (std::chrono::steady_clock).
double steadySeconds() noexcept;

struct TrackerCapabilities {
    QString model;                  // "Polhemus FASTRAK", "Polhemus Liberty", ...
    QString label;                  // the device in messages: "fastrak:/dev/ttyUSB0"
    int maxStations = 0;            // stations are 1..maxStations
    std::uint32_t activeStations = 0;   // bit s-1: station s reports; 0: whichever is plugged
    double cycleRateHz = 0;         // records per second per station, as configured
    QString units;                  // what the device reports in ("cm", "in"); poses come in metres
};

struct TrackerWorldSample {
    Transform pose;                 // in the tracker's reference frame (see above); set only when converted
    float quality = 1.0f;           // 1 a good fix, 0.5 a weak or noisy one
    double arrival = 0;             // steady clock, seconds (steadySeconds())
    std::uint64_t sequence = 0;     // 0: never reported; counts this station's records
    bool converted = false;         // pose holds this record (a record without pose or orientation: false)
};

class LiveTracker {
public:
    virtual ~LiveTracker() = default;
    virtual TrackerCapabilities capabilities() const = 0;
    // The newest record of `station` (1..maxStations). Its pose is converted unless its
    // sequence is `known` (the caller holds that one already). False: no such station.
    virtual bool readStation(int station, TrackerWorldSample* out, std::uint64_t known) const noexcept = 0;
    virtual bool connected() const noexcept = 0;
    virtual bool streaming() const noexcept = 0;
    virtual double rateHz() const noexcept = 0;          // measured, per station
    virtual std::uint64_t dropped() const noexcept = 0;  // malformed records so far
    // "connected, streaming, 1200 records, 0 dropped, 40.0 Hz (problem)", for run summaries.
    virtual QString statusLine() const = 0;
    // Ticks `clock` once per device cycle; nullptr detaches.
    virtual void attachClock(ExternalClock* clock) noexcept = 0;
};

struct TrackerVendor {
    QString name;            // "polhemus"
    QStringList schemes;     // the URI schemes it opens: "fastrak", "liberty", "patriot"
    // The tracker for `uri` (started; shared with other nodes naming it), or nullptr
    // with *error naming what is wrong with the URI.
    std::function<std::shared_ptr<LiveTracker>(const QString& uri, QString* error)> open;
};

// Adds a vendor; false when one of its schemes is taken. The built-in vendors are
// registered before the first lookup.
bool registerTrackerVendor(TrackerVendor vendor);
// The vendor whose scheme starts `uri` ("fastrak:/dev/ttyUSB0"), or nullptr.
const TrackerVendor* trackerVendorFor(const QString& uri);

} // namespace kg::devices
