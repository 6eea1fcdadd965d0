// What a runner needs from a node that reads a live device: its clock. A run of a
// graph with a live source (the editor's Playback, kinegraph-cli run, calibrate)
// goes in real time, one frame per device cycle, instead of on a clock of its own.
// Implemented by nodes (source.tracker on a device, source.vmc_in); the engine only
// finds them in a plan (findLiveSource) and ticks their clock.
// Thread: control thread (before the run starts and after it ends); attachClock is
// also called while the plan runs (the implementations hand the clock over through
// an atomic).
#pragma once

#include <QString>

namespace kg {

class ExternalClock;
class Plan;

class LiveSource {
public:
    virtual ~LiveSource() = default;
    // True when this node reads a live device now (source.tracker on fastrak:,
    // liberty:, patriot:; source.vmc_in); false when it plays a recording.
    virtual bool isLive() const = 0;
    // Ticks `clock` once per device cycle; nullptr detaches.
    virtual void attachClock(ExternalClock* clock) = 0;
    // Device cycles per second (FASTRAK: 120 / active stations; Liberty 240).
    virtual double liveRate() const = 0;
    // "fastrak:/dev/ttyUSB0: connected, streaming at 40.0 Hz", for run summaries.
    virtual QString liveStatus() const = 0;
};

// The plan's first node that reads a live device now, or nullptr. The plan must be
// alive for as long as the result is used.
LiveSource* findLiveSource(const Plan& plan);

} // namespace kg
