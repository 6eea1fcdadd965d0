// A bounded single-producer single-consumer lock-free queue of copyable items
// (pointers, indices, or large values filled in place). Capacity is fixed at
// compile time; nothing allocates. push(), producerSlot() and commit() only from
// the producer thread; pop(), consumerPeek() and release() only from the consumer.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <optional>

namespace kg {

template <typename T, std::size_t Capacity>
class SpscQueue {
    static_assert((Capacity & (Capacity - 1)) == 0, "Capacity must be a power of two");

public:
    bool push(const T& item) noexcept
    {
        const std::size_t head = head_.load(std::memory_order_relaxed);
        if (head - tail_.load(std::memory_order_acquire) >= Capacity)
            return false;
        items_[head & (Capacity - 1)] = item;
        head_.store(head + 1, std::memory_order_release);
        return true;
    }
    std::optional<T> pop() noexcept
    {
        const std::size_t tail = tail_.load(std::memory_order_relaxed);
        if (tail == head_.load(std::memory_order_acquire))
            return std::nullopt;
        T item = items_[tail & (Capacity - 1)];
        tail_.store(tail + 1, std::memory_order_release);
        return item;
    }
    // In-place use for large items. producerSlot() is valid only while !full(); the
    // item becomes visible to the consumer at commit().
    T& producerSlot() noexcept { return items_[head_.load(std::memory_order_relaxed) & (Capacity - 1)]; }
    void commit() noexcept { head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }
    // The oldest item, or nullptr when empty; it stays valid until release().
    const T* consumerPeek() const noexcept
    {
        const std::size_t tail = tail_.load(std::memory_order_relaxed);
        return tail == head_.load(std::memory_order_acquire) ? nullptr : &items_[tail & (Capacity - 1)];
    }
    void release() noexcept { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

    bool full() const noexcept
    {
        return head_.load(std::memory_order_relaxed) - tail_.load(std::memory_order_acquire) >= Capacity;
    }

private:
    std::array<T, Capacity> items_{};
    alignas(64) std::atomic<std::size_t> head_{0};
    alignas(64) std::atomic<std::size_t> tail_{0};
};

} // namespace kg
