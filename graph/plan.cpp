#include "plan.h"

#include "cycle_clock.h"

#include <QTextStream>

#include <algorithm>
#include <new>

namespace kg {

Plan::~Plan()
{
    nodes_.clear();
    for (const SlotInfo& s : slots_)
        s.info->destroy(arena_ + s.offset);
    if (arena_)
        ::operator delete(arena_, std::align_val_t(64));
}

void Plan::run(const FrameContext& frame) noexcept
{
    for (const Op& op : ops_)
        op.node->process(frame, op.io);
    for (const Tap& t : taps_)
        t.ring->push(frame.frame, frame.time, t.value);
}

void Plan::runProfiled(const FrameContext& frame) noexcept
{
    static const double nsPerTick = 1.0 / CycleClock::ticksPerNs();
    std::uint64_t t0 = CycleClock::now();
    for (std::size_t i = 0; i < ops_.size(); ++i) {
        ops_[i].node->process(frame, ops_[i].io);
        const std::uint64_t t1 = CycleClock::now();
        const auto ns = static_cast<std::uint32_t>(std::min(double(t1 - t0) * nsPerTick, 4.0e9));
        OpStats& s = stats_[i];
        s.lastNs.store(ns, std::memory_order_relaxed);
        const std::uint32_t n = s.samples.load(std::memory_order_relaxed);
        const std::uint32_t mean = s.meanNs.load(std::memory_order_relaxed);
        s.meanNs.store(n == 0 ? ns : static_cast<std::uint32_t>(mean + (double(ns) - double(mean)) / 8.0),
                       std::memory_order_relaxed);
        s.samples.store(n + 1, std::memory_order_relaxed);
        t0 = t1;
    }
    for (const Tap& t : taps_)
        t.ring->push(frame.frame, frame.time, t.value);
}

void Plan::resetNodes() noexcept
{
    for (const Op& op : ops_)
        op.node->reset();
}

void Plan::adoptStateFrom(Plan& previous) noexcept
{
    auto a = byId_.begin();
    auto b = previous.byId_.begin();
    while (a != byId_.end() && b != previous.byId_.end()) {
        if (a->first < b->first) {
            ++a;
        } else if (b->first < a->first) {
            ++b;
        } else {
            const std::size_t mine = std::size_t(a->second);
            const std::size_t theirs = std::size_t(b->second);
            if (info_[mine].typeInfo == previous.info_[theirs].typeInfo) {
                if (nodes_[mine] != previous.nodes_[theirs])   // a shared instance already has its state
                    nodes_[mine]->adoptState(*previous.nodes_[theirs]);
                const OpStats& o = previous.stats_[theirs];
                stats_[mine].lastNs.store(o.lastNs.load(std::memory_order_relaxed), std::memory_order_relaxed);
                stats_[mine].meanNs.store(o.meanNs.load(std::memory_order_relaxed), std::memory_order_relaxed);
                stats_[mine].samples.store(o.samples.load(std::memory_order_relaxed), std::memory_order_relaxed);
            } else {
                // The same node replaced by one of another type: it may take over
                // what it understands (its cook stats are its own).
                nodes_[mine]->adoptForeignState(*previous.nodes_[theirs]);
            }
            ++a;
            ++b;
        }
    }
}

int Plan::opIndexOf(NodeId id) const
{
    auto it = std::lower_bound(byId_.begin(), byId_.end(), std::make_pair(id, -1));
    return (it != byId_.end() && it->first == id) ? it->second : -1;
}

QStringList Plan::mismatches() const
{
    QStringList out;
    for (const OpInfo& op : info_)
        for (const QString& m : op.mismatches)
            out << QStringLiteral("%1: %2").arg(op.name, m);
    return out;
}

QStringList Plan::finishOutputs() const
{
    QStringList errors;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        QString why;
        if (!nodes_[i]->finishOutput(&why))
            errors << QStringLiteral("%1: %2").arg(info_[i].name, why);
    }
    return errors;
}

QString Plan::dump() const
{
    QString out;
    QTextStream s(&out);
    s << "plan rate=" << rate_ << " ops=" << ops_.size() << " slots=" << slots_.size()
      << " taps=" << taps_.size() << "\n";
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        const TypeInfo* t = TypeTable::instance().find(slots_[i].type);
        s << "slot " << i << " " << (t ? t->name : QStringLiteral("?")) << " @" << slots_[i].offset << "\n";
    }
    for (std::size_t i = 0; i < info_.size(); ++i) {
        const OpInfo& op = info_[i];
        s << "op " << i << " #" << op.id << " " << op.name << " (" << op.type << ")";
        for (std::size_t p = 0; p < op.inputSlots.size(); ++p)
            s << " " << op.typeInfo->inputs[p].name << "<" << (op.inputLinked[p] ? "" : "const ")
              << "s" << op.inputSlots[p];
        for (std::size_t p = 0; p < op.outputSlots.size(); ++p)
            s << " " << op.typeInfo->outputs[p].name << ">s" << op.outputSlots[p];
        s << "\n";
    }
    for (const auto& [node, port] : tapNames_)
        s << "tap #" << node << "." << port << "\n";
    return out;
}

} // namespace kg
