// The Polhemus trackers (FASTRAK on a serial port, Liberty and Patriot over USB) as
// LiveTrackers (live_tracker.h): the vendor "polhemus" opens fastrak:, liberty: and
// patriot: URIs (device_uri.h), shares one TrackerDevice per URI through the
// DeviceHub, and converts each record from the transmitter's frame and the device's
// units to Kinegraph's axes in metres (polhemus/polhemus_frame.h), so nothing above
// devices/ knows a Polhemus record. Threads: as LiveTracker.
#pragma once

#include "device_uri.h"
#include "live_tracker.h"
#include "tracker_device.h"

namespace kg::devices {

class PolhemusTracker final : public LiveTracker {
public:
    PolhemusTracker(std::shared_ptr<TrackerDevice> device, DeviceUri uri);

    TrackerCapabilities capabilities() const override { return caps_; }
    bool readStation(int station, TrackerWorldSample* out, std::uint64_t known) const noexcept override;
    bool connected() const noexcept override { return device_->connected(); }
    bool streaming() const noexcept override { return device_->feed().streaming(); }
    double rateHz() const noexcept override { return device_->rateHz(); }
    std::uint64_t dropped() const noexcept override { return device_->dropped(); }
    QString statusLine() const override;
    void attachClock(ExternalClock* clock) noexcept override { device_->attachClock(clock); }

    const TrackerDevice& device() const { return *device_; }

private:
    std::shared_ptr<TrackerDevice> device_;   // shared through the DeviceHub
    DeviceUri uri_;
    TrackerCapabilities caps_;
};

// What a URI of this kind can do, from the URI alone (model, stations, cycle rate).
TrackerCapabilities polhemusCapabilities(const DeviceUri& uri);

TrackerVendor polhemusVendor();

} // namespace kg::devices
