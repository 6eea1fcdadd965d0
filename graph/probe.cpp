#include "probe.h"

#include <bit>

#include <algorithm>
#include <new>

namespace kg {

namespace {
constexpr std::size_t kRecordAlign = 16;
std::size_t roundUp(std::size_t n, std::size_t a) { return (n + a - 1) / a * a; }
} // namespace

ProbeRing::ProbeRing(TypeId type, std::size_t capacity)
    : type_(type), info_(TypeTable::instance().find(type)), capacity_(std::bit_ceil(std::max<std::size_t>(capacity, 2))),
      mask_(capacity_ - 1)
{
    Q_ASSERT(info_);
    stride_ = kValueOffset + roundUp(info_->size, std::max(kRecordAlign, info_->align));
    storage_ = static_cast<std::byte*>(::operator new(stride_ * capacity_, std::align_val_t(64)));
    for (std::size_t i = 0; i < capacity_; ++i)
        info_->construct(record(i) + kValueOffset);
}

ProbeRing::~ProbeRing()
{
    for (std::size_t i = 0; i < capacity_; ++i)
        info_->destroy(record(i) + kValueOffset);
    ::operator delete(storage_, std::align_val_t(64));
}

bool ProbeRing::push(std::int64_t frame, double time, const void* value) noexcept
{
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= capacity_) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    std::byte* r = record(head);
    *reinterpret_cast<Header*>(r) = Header{frame, time};
    info_->copy(r + kValueOffset, value);
    head_.store(head + 1, std::memory_order_release);
    return true;
}

std::size_t ProbeRing::available() const noexcept
{
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_relaxed);
}

std::shared_ptr<ProbeRing> ProbeSet::add(NodeId node, const QString& port, TypeId type, std::size_t capacity)
{
    if (!TypeTable::instance().find(type))
        return nullptr;
    auto ring = std::make_shared<ProbeRing>(type, capacity);
    entries_.push_back({node, port, ring});
    return ring;
}

void ProbeSet::adopt(NodeId node, const QString& port, std::shared_ptr<ProbeRing> ring)
{
    if (ring)
        entries_.push_back({node, port, std::move(ring)});
}

bool ProbeSet::remove(const std::shared_ptr<ProbeRing>& ring)
{
    auto it = std::find_if(entries_.begin(), entries_.end(), [&](const ProbeEntry& e) { return e.ring == ring; });
    if (it == entries_.end())
        return false;
    entries_.erase(it);
    return true;
}

} // namespace kg
