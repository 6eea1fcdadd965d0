#include "probe_history.h"

#include <algorithm>
#include <cstring>

namespace kg {

ProbeHistory::ProbeHistory(TypeId type, std::size_t capacity) : type_(type), capacity_(std::max<std::size_t>(capacity, 1))
{
    if (const TypeInfo* t = TypeTable::instance().find(type)) {
        columns_ = int(t->columns.size());
        toColumns_ = t->toColumns;
    }
    stride_ = 2 + std::size_t(columns_);
    data_.assign(capacity_ * stride_, 0.0);
    isState_ = type == typeId<State>();
    if (isState_)
        stateLabels_.reserve(kMaxStateLabels);
}

void ProbeHistory::noteStateLabel(const State& s)
{
    for (State& known : stateLabels_)
        if (known.value == s.value) {
            known.label = s.label;
            return;
        }
    if (stateLabels_.size() < kMaxStateLabels)
        stateLabels_.push_back(s);
}

QString ProbeHistory::stateLabel(int value) const
{
    for (const State& known : stateLabels_)
        if (known.value == value)
            return QString::fromUtf8(known.label.data(), qsizetype(strnlen(known.label.data(), known.label.size())));
    return {};
}

std::size_t ProbeHistory::drainFrom(ProbeRing& ring)
{
    return ring.drain([this](std::int64_t frame, double time, const void* value) {
        if (size_ == capacity_) {
            start_ = start_ + 1 == capacity_ ? 0 : start_ + 1;
            --size_;
            ++discarded_;
        }
        double* r = slot(size_);
        r[0] = double(frame);
        r[1] = time;
        if (toColumns_)
            toColumns_(value, r + 2);
        if (isState_)
            noteStateLabel(*static_cast<const State*>(value));
        ++size_;
    });
}

void ProbeHistory::clear()
{
    start_ = 0;
    size_ = 0;
    discarded_ = 0;
    stateLabels_.clear();
}

} // namespace kg
