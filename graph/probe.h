// Probes: taps on output ports that stream (frame, time, value) to other threads.
//
// A ProbeRing is a single-producer single-consumer lock-free ring of fixed-size
// records. Producer: the scheduler thread (the plan writes each tapped value once per
// frame, after all nodes ran). Consumer: exactly one reader thread at a time (the UI
// at display rate, the CLI between frames). Storage is allocated once, in the
// constructor; a full ring drops the new sample and counts it (never blocks).
//
// A ProbeSet (control thread) names which ports are tapped. Adding or removing a
// probe recompiles the plan, which the scheduler picks up at the next frame
// boundary: the stream never stops. Rings are shared_ptr: the set and every plan
// that taps them keep them alive, so a reader's ring outlives plan swaps.
#pragma once

#include "node.h"

#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

namespace kg {

class ProbeRing {
public:
    // `capacity` is rounded up to a power of two (at least 2): the real-time push
    // then wraps with a mask, not a division.
    ProbeRing(TypeId type, std::size_t capacity);
    ~ProbeRing();
    ProbeRing(const ProbeRing&) = delete;
    ProbeRing& operator=(const ProbeRing&) = delete;

    TypeId type() const { return type_; }
    std::size_t capacity() const { return capacity_; }

    // Producer thread only. Returns false (and counts a drop) when full.
    bool push(std::int64_t frame, double time, const void* value) noexcept;

    // Consumer thread only. Calls f(frame, time, const void* value) for up to `max`
    // samples in order and returns how many it read. The value pointer is valid only
    // during the call.
    template <typename F>
    std::size_t drain(F&& f, std::size_t max = static_cast<std::size_t>(-1));

    std::size_t available() const noexcept;         // consumer's view
    std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
    std::uint64_t pushed() const noexcept { return head_.load(std::memory_order_relaxed); }

private:
    struct Header {
        std::int64_t frame;
        double time;
    };
    std::byte* record(std::size_t index) const noexcept { return storage_ + (index & mask_) * stride_; }
    static constexpr std::size_t kValueOffset = 16;

    TypeId type_;
    const TypeInfo* info_;
    std::size_t capacity_;   // a power of two
    std::size_t mask_;       // capacity_ - 1
    std::size_t stride_;
    std::byte* storage_;
    alignas(64) std::atomic<std::size_t> head_{0};   // next write, producer-owned
    alignas(64) std::atomic<std::size_t> tail_{0};   // next read, consumer-owned
    alignas(64) std::atomic<std::uint64_t> dropped_{0};
};

template <typename F>
std::size_t ProbeRing::drain(F&& f, std::size_t max)
{
    std::size_t tail = tail_.load(std::memory_order_relaxed);
    const std::size_t head = head_.load(std::memory_order_acquire);
    std::size_t n = 0;
    while (tail != head && n < max) {
        const std::byte* r = record(tail);
        const auto* h = reinterpret_cast<const Header*>(r);
        f(h->frame, h->time, static_cast<const void*>(r + kValueOffset));
        ++tail;
        ++n;
        tail_.store(tail, std::memory_order_release);
    }
    return n;
}

struct ProbeEntry {
    NodeId node = kInvalidNode;
    QString port;                       // an output port of node
    std::shared_ptr<ProbeRing> ring;
};

class ProbeSet {
public:
    // Control thread. Returns the ring to read, or nullptr for an unregistered type.
    // The compiler taps the port only while `type` matches the port's type.
    std::shared_ptr<ProbeRing> add(NodeId node, const QString& port, TypeId type, std::size_t capacity = 4096);
    bool remove(const std::shared_ptr<ProbeRing>& ring);
    // Lists a ring made elsewhere (GraphRuntime's, one per document probe).
    void adopt(NodeId node, const QString& port, std::shared_ptr<ProbeRing> ring);
    const std::vector<ProbeEntry>& entries() const { return entries_; }
    bool empty() const { return entries_.empty(); }

private:
    std::vector<ProbeEntry> entries_;
};

} // namespace kg
