// One live tracker: its own thread runs the link (ByteTransport) and the protocol
// session (polhemus_session.h), publishes each record to the feed (lock-free, for the
// graph) and keeps status for the UI. It reopens the link after an unplug, a power
// cycle or a failed configuration (every reopenSeconds) without anyone restarting it,
// and configures the device again.
//
// Threads and ownership: made and started from a node's configure (the compiling
// thread, graph/node.h: the editor's compile worker), destroyed where its last holder
// lets go, never on the scheduler thread (the destructor stops and joins the device
// thread, a QThread without an event loop). The device thread owns the
// transport and the session. feed(), status(), attachClock() may be called from any
// thread. The device thread allocates only while (re)opening; per record it parses,
// publishes and ticks an attached clock, nothing else.
// Time: steadySeconds(), a monotonic clock in seconds (std::chrono::steady_clock).
#pragma once

#include "live_tracker.h"   // steadySeconds

#include "byte_transport.h"
#include "tracker_feed.h"

#include "devices/polhemus/polhemus_session.h"

#include <QString>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>

class QThread;

namespace kg {
class ExternalClock;
}

namespace kg::devices {

// A copy of the device's state, for status lines, node outputs and the UI.
struct DeviceStatus {
    bool connected = false;        // the link is open
    bool streaming = false;        // records are arriving
    QString state;                 // the session's state name
    QString link;                  // the transport's description
    QString problem;               // why it is not streaming, one line; empty when fine
    double rateHz = 0;             // records per second per active station, measured over the last second
    unsigned activeStations = 0;   // bit s-1 for station s
    std::uint64_t delivered = 0;   // records published
    std::uint64_t dropped = 0;     // malformed records (the sum of faults)
    std::uint64_t garbageBytes = 0;
    std::array<std::uint64_t, polhemus::kParseFaultCount> faults{};
    std::uint64_t stalls = 0;
    std::uint64_t reconnects = 0;  // times the link was opened again after the first
    std::uint64_t linkErrors = 0;  // opens that failed, reads/writes that lost the link
    std::array<char, 16> stationStatus{};   // the last status character per station (' ' fine)
};

class TrackerDevice {
public:
    using TransportFactory = std::function<std::unique_ptr<ByteTransport>()>;

    TrackerDevice(const polhemus::SessionConfig& config, TransportFactory makeTransport, const QString& name);
    ~TrackerDevice();
    TrackerDevice(const TrackerDevice&) = delete;
    TrackerDevice& operator=(const TrackerDevice&) = delete;

    void start();
    void stop();

    const QString& name() const { return name_; }
    const polhemus::SessionConfig& config() const { return config_; }
    const TrackerFeed& feed() const { return feed_; }
    DeviceStatus status() const;   // copies strings under a mutex: not for the scheduler thread
    // Lock-free parts of the status, for any thread (the scheduler's included).
    bool connected() const noexcept { return connected_.load(std::memory_order_relaxed); }
    double rateHz() const noexcept { return rate_.load(std::memory_order_relaxed); }
    std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
    unsigned activeStations() const noexcept { return active_.load(std::memory_order_relaxed); }
    // Ticks `clock` once per station cycle (at the record of the highest active
    // station), at its arrival time; nullptr detaches, and returns only once no tick
    // is in flight (the clock may be destroyed then). The clock must outlive the
    // attachment.
    void attachClock(ExternalClock* clock) noexcept;

    double reopenSeconds = 0.5;   // set before start()

private:
    class Listener;
    void run();
    void setProblem(const QString& why);
    void publishCounters(const polhemus::PolhemusSession& session);

    polhemus::SessionConfig config_;
    TransportFactory makeTransport_;
    QString name_;
    TrackerFeed feed_;
    std::atomic<ExternalClock*> clock_{nullptr};
    std::atomic<int> ticking_{0};   // device thread inside a tick
    std::unique_ptr<QThread> thread_;   // a QThread: Qt SerialPort's notifiers need one
    std::atomic<bool> stop_{false};

    // Status. Counters as atomics (device thread writes); strings under the mutex.
    std::atomic<bool> connected_{false};
    std::atomic<int> state_{0};
    std::atomic<double> rate_{0};
    std::atomic<unsigned> active_{0};
    std::atomic<std::uint64_t> delivered_{0}, dropped_{0}, garbage_{0}, stalls_{0}, reconnects_{0}, linkErrors_{0};
    std::array<std::atomic<std::uint64_t>, polhemus::kParseFaultCount> faults_{};
    std::array<std::atomic<char>, 16> stationStatus_{};
    mutable std::mutex textMutex_;
    QString link_, problem_;
};

} // namespace kg::devices
