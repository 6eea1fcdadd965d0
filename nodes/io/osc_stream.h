// The shared part of the live OSC output nodes (io.vmc_out, io.vrchat_trackers): a
// preallocated SPSC queue of the node's frames and the sender thread that encodes
// and sends them (net/osc_sender.h), plus the rate limit and the problem text.
//
// Threads: construction and start() on the compiling thread (the node's prepare(),
// graph/node.h), destruction on the control or compiling thread (the plan's release,
// or a compile result dropped), never the scheduler's; push() and the status reads on the
// scheduler thread: a copy into the queue's slot and atomic loads, nothing else.
// `encode` runs on the sender thread. Members are declared so that the sender (its
// thread) is destroyed before the queue it reads.
#pragma once

#include "graph/spsc_queue.h"
#include "net/osc_sender.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>

namespace kg::nodes {

template <typename Frame, std::size_t Capacity = 64>
class OscStream {
public:
    using EncodeFrame = std::function<void(const Frame&, net::OscFramePacker&)>;

    OscStream(const net::OscSenderOptions& options, EncodeFrame encode)
        : encode_(std::move(encode)),
          sender_(std::make_unique<net::OscSender>(options, [this](net::OscFramePacker& packer) {
              const Frame* f = queue_.consumerPeek();
              if (!f)
                  return false;
              encode_(*f, packer);
              queue_.release();
              return true;
          }))
    {
    }
    ~OscStream() { sender_.reset(); }   // joins the thread before the queue goes
    OscStream(const OscStream&) = delete;
    OscStream& operator=(const OscStream&) = delete;

    bool start(QString* error) { return sender_->start(error); }
    const net::OscSenderOptions& options() const { return sender_->options(); }

    // Scheduler thread. `fill` writes the frame in place; false when the queue is
    // full (the frame is dropped and counted). With wait (an offline run, which no
    // clock paces) it waits for the sender instead, so an offline run sends every frame.
    template <typename Fill>
    bool push(Fill&& fill, bool wait) noexcept
    {
        while (wait && queue_.full())
            std::this_thread::yield();
        if (queue_.full()) {
            dropped_.fetch_add(1, std::memory_order_relaxed);
            lastDrop_.store(net::steadyNow(), std::memory_order_relaxed);
            return false;
        }
        fill(queue_.producerSlot());
        queue_.commit();
        pushed_.fetch_add(1, std::memory_order_relaxed);
        return true;
    }

    // Control thread, after the run: waits (at most `seconds`) until the sender has
    // sent every frame pushed. False when it had not by then.
    bool waitSent(double seconds) const
    {
        const double until = net::steadyNow() + seconds;
        while (sender_->stats().frames < pushed_.load(std::memory_order_relaxed)) {
            if (net::steadyNow() > until)
                return false;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        return true;
    }

    std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
    net::OscSenderStats stats() const noexcept { return sender_->stats(); }

    // The node's problem for the last second, or nullptr: a receiver that refuses
    // (nothing listens on the port: ICMP port unreachable), no route, dropped frames.
    const char* problem(double now) const noexcept
    {
        const double p = sender_->lastReceiverProblem();
        if (p >= 0 && now - p < 1.0)
            return sender_->lastProblemWasRefused()
                       ? "the receiver refuses the datagrams (nothing listens on host:port?): sending on"
                       : "no route to the receiver's host: sending on";
        const double d = lastDrop_.load(std::memory_order_relaxed);
        if (d >= 0 && now - d < 1.0)
            return "the sender thread fell behind: frames dropped";
        return nullptr;
    }

private:
    SpscQueue<Frame, Capacity> queue_;
    EncodeFrame encode_;
    std::atomic<std::uint64_t> dropped_{0}, pushed_{0};
    std::atomic<double> lastDrop_{-1.0};
    std::unique_ptr<net::OscSender> sender_;
};

// Frames at `time` (seconds) pass when at least 1 / maxRate after the last that
// passed (the frame clock's time, not the wall's); a late frame does not bunch the
// next ones. Scheduler thread; plain state in the node's State struct.
struct RateGate {
    double next = -1e300;
    bool pass(double time, double maxRate) noexcept
    {
        if (!(maxRate > 0))
            return true;
        const double period = 1.0 / maxRate;
        if (time + 1e-9 < next)
            return false;
        next = (time - next > period) ? time + period : next + period;
        return true;
    }
};

// Parses "Name=Other,Name=-" (rename, or '-' to leave out) over `names` (the
// defaults, by index) with `lookup` mapping a default name to its index; an unknown
// name or a malformed item fails with *error naming it.
bool applyNameMap(const QString& map, const std::function<int(const QString&)>& lookup, std::vector<std::string>* names,
                  QString* error);

} // namespace kg::nodes
