// The receiving side of source.vmc_in: a UDP socket and a thread that reads VMC
// protocol tracker messages from other apps (SlimeVR, a SteamVR bridge, phone apps,
// Virtual Motion Capture) and publishes each registered serial's newest pose.
// Nodes naming the same address and port share one listener (acquire()), so a
// recompile's new node finds the socket its predecessor holds.
//
// Messages read (any other address is ignored): /VMC/Ext/Tra/Pos, /VMC/Ext/Hmd/Pos,
// /VMC/Ext/Con/Pos and their /Local forms, each "s" serial then seven floats p.x
// p.y p.z q.x q.y q.z q.w in Unity's frame (unity_frame.h converts to ours);
// /VMC/Ext/T (one float) for the sender clock. A message of those addresses with
// other type tags, a quaternion that is not finite or not within 1e-3 of unit
// length (normalised otherwise), a position that is not finite or beyond 1e4 m, or a
// datagram that is not OSC is counted as malformed and dropped (lastError() keeps
// the newest reason with its byte offset); the thread goes on.
//
// Clock: after each datagram that updated the clock's primary slot -- or any
// registered one while the primary has been silent for `staleAfter` -- the attached
// ExternalClock ticks: at the arrival time, or (senderClock) at the datagram's
// /VMC/Ext/T when it has one later than the last (a datagram without one then ticks
// nothing: counted as untimed).
// Threads: acquire and slotFor from a node's configure (the compiling thread,
// graph/node.h), attachClock on the control thread; the receive thread
// owns the socket; read() and the counters from any thread (lock-free: a seqlock
// per slot, the serial table published by an atomic count). No allocation on read().
#pragma once

#include "devices/tracker_feed.h"
#include "graph/value_types.h"
#include "net/udp_socket.h"

#include <QString>

#include <array>
#include <memory>
#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace kg {
class ExternalClock;
}

namespace kg::nodes {

struct VmcSample {
    double p_ws[3] = {0, 0, 0};        // our world frame, metres
    double q_ws[4] = {1, 0, 0, 0};     // w x y z, unit
    double arrival = 0;           // steady clock (net::steadyNow), seconds
    std::uint64_t sequence = 0;   // 0: never received
    Transform pose() const { return {Vec3(p_ws[0], p_ws[1], p_ws[2]), Quat(q_ws[0], q_ws[1], q_ws[2], q_ws[3])}; }
};

class VmcListener {
public:
    static constexpr int kMaxSlots = 16;

    static constexpr std::size_t kMaxSerial = 63;   // bytes

    VmcListener() = default;
    ~VmcListener();   // stop()
    VmcListener(const VmcListener&) = delete;
    VmcListener& operator=(const VmcListener&) = delete;

    // The listener on address:port, bound and running: the one already there, or a
    // new one ("udp 127.0.0.1:39539: cannot listen: Address already in use").
    static std::shared_ptr<VmcListener> acquire(const QString& address, int port, QString* error);

    bool bind(const QString& address, int port, QString* error);
    int port() const { return socket_.port(); }
    void start();
    void stop();

    // Compiling thread (configure): the slot of `serial`, registered on first call; -1 when the
    // table is full or the serial is empty or longer than kMaxSerial.
    int slotFor(const std::string& serial);
    void read(int slot, VmcSample* out) const noexcept { slots_[std::size_t(slot)].load(out); }
    // nullptr detaches, and returns only when no tick of the old clock is in progress
    // (so its owner may delete it). The other arguments are the clock's rules (above).
    void attachClock(ExternalClock* clock, int primarySlot, bool senderClock, double staleAfter) noexcept;
    // Updates of `slot` per second over the last whole second.
    double rate(int slot) const noexcept { return rates_[std::size_t(slot)].load(std::memory_order_relaxed); }
    double lastMalformed() const noexcept { return lastMalformed_.load(std::memory_order_relaxed); }

    std::uint64_t datagrams() const noexcept { return datagrams_.load(std::memory_order_relaxed); }
    std::uint64_t malformed() const noexcept { return malformed_.load(std::memory_order_relaxed); }
    std::uint64_t untimed() const noexcept { return untimed_.load(std::memory_order_relaxed); }
    std::uint64_t unknownSerials() const noexcept { return unknown_.load(std::memory_order_relaxed); }
    double lastDatagram() const noexcept { return lastDatagram_.load(std::memory_order_relaxed); }
    QString lastError() const;

    // One datagram as the thread handles it (the fuzz target and tests call this).
    void handleDatagram(const std::uint8_t* data, std::size_t size, double arrival);

private:
    void run();
    void malformed(const QString& why);

    std::array<std::array<char, kMaxSerial + 1>, kMaxSlots> serials_{};   // [0, serialCount_) published
    std::atomic<int> serialCount_{0};
    std::mutex registerMutex_;   // compiles registering serials
    net::UdpReceiver socket_;
    std::array<devices::SeqlockSlot<VmcSample>, kMaxSlots> slots_{};
    std::array<std::uint64_t, kMaxSlots> counts_{}, windowCounts_{};   // receive thread
    std::array<std::atomic<double>, kMaxSlots> rates_{};
    std::atomic<ExternalClock*> clock_{nullptr};
    std::atomic<int> ticking_{0};   // the receive thread is inside a tick: attachClock(nullptr) waits it out
    std::atomic<int> primary_{0};
    std::atomic<bool> senderClock_{false};
    std::atomic<double> staleAfter_{0.25};
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> datagrams_{0}, malformed_{0}, untimed_{0}, unknown_{0};
    std::atomic<double> lastDatagram_{-1.0}, lastMalformed_{-1.0};
    double lastTick_ = -1e300, primaryAt_ = -1e300, rateWindow_ = 0;   // receive thread
    mutable std::mutex errorMutex_;   // receive thread and readers of lastError(); never the scheduler
    QString lastError_;
    std::thread thread_;
};

} // namespace kg::nodes
