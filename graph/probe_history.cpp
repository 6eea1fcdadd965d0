#include "probe_history.h"

#include <algorithm>

namespace kg {

ProbeHistory::ProbeHistory(TypeId type, std::size_t capacity) : type_(type), capacity_(std::max<std::size_t>(capacity, 1))
{
    if (const TypeInfo* t = TypeTable::instance().find(type)) {
        columns_ = int(t->columns.size());
        toColumns_ = t->toColumns;
    }
    stride_ = 2 + std::size_t(columns_);
    data_.assign(capacity_ * stride_, 0.0);
}

std::size_t ProbeHistory::drainFrom(ProbeRing& ring)
{
    return ring.drain([this](std::int64_t frame, double time, const void* value) {
        if (size_ == capacity_) {
            start_ = (start_ + 1) % capacity_;
            --size_;
            ++discarded_;
        }
        double* r = slot(size_);
        r[0] = double(frame);
        r[1] = time;
        if (toColumns_)
            toColumns_(value, r + 2);
        ++size_;
    });
}

void ProbeHistory::clear()
{
    start_ = 0;
    size_ = 0;
    discarded_ = 0;
}

} // namespace kg
