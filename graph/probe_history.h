// What a probe has recorded, on the control thread: the samples drained from its
// ProbeRing, as numbers (the value type's CSV columns), for scopes, CSV export and
// the node status. Bounded: past `capacity` samples the oldest are discarded and
// counted (a scope shows the latest; a take of up to `capacity` frames is kept
// whole). Storage is allocated once, in the constructor.
// A State probe also keeps the label each state value carried (the numbers alone
// lose it), for up to kMaxStateLabels distinct values.
// Thread: control thread only (the ring's one consumer).
#pragma once

#include "probe.h"

#include <cstdint>
#include <vector>

namespace kg {

class ProbeHistory {
public:
    ProbeHistory(TypeId type, std::size_t capacity);

    // Moves everything the ring holds into the history; returns how many samples.
    std::size_t drainFrom(ProbeRing& ring);
    void clear();

    TypeId type() const { return type_; }
    int columns() const { return columns_; }
    std::size_t capacity() const { return capacity_; }
    std::size_t size() const { return size_; }
    // Sample i, 0 = the oldest kept.
    std::int64_t frame(std::size_t i) const { return std::int64_t(record(i)[0]); }
    double time(std::size_t i) const { return record(i)[1]; }
    const double* values(std::size_t i) const { return record(i) + 2; }
    std::uint64_t discarded() const { return discarded_; }   // oldest samples pushed out by newer ones

    // State probes: the label value `value` carried last; empty when the history never
    // saw it (or holds another type, or past kMaxStateLabels distinct values).
    static constexpr std::size_t kMaxStateLabels = 16;
    QString stateLabel(int value) const;

private:
    void noteStateLabel(const State& s);
    // i < capacity_: one compare instead of a division per access.
    std::size_t wrap(std::size_t i) const { return start_ + i >= capacity_ ? start_ + i - capacity_ : start_ + i; }
    const double* record(std::size_t i) const { return data_.data() + wrap(i) * stride_; }
    double* slot(std::size_t i) { return data_.data() + wrap(i) * stride_; }

    TypeId type_;
    int columns_ = 0;
    std::size_t capacity_;
    std::size_t stride_;
    std::vector<double> data_;
    std::size_t start_ = 0;
    std::size_t size_ = 0;
    std::uint64_t discarded_ = 0;
    void (*toColumns_)(const void*, double*) = nullptr;
    bool isState_ = false;
    std::vector<State> stateLabels_;   // reserved to kMaxStateLabels when isState_
};

} // namespace kg
