#include "scope_model.h"

#include "port_unit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kg::ui {

// ---- probes --------------------------------------------------------------------------

bool ScopeModel::addProbe(const ProbeRef& ref, const QString& label, TypeId type, QString* error)
{
    return addProbe(ref, label, type, QString(), error);
}

bool ScopeModel::addProbe(const ProbeRef& ref, const QString& label, TypeId type, const QString& portUnit,
                          QString* error)
{
    if (indexOf(ref) >= 0) {
        if (error)
            *error = QStringLiteral("%1 is in this scope already").arg(label);
        return false;
    }
    ScopeProbe p;
    QString why;
    if (!channelsFor(type, &p.channels, &why)) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(label, why);
        return false;
    }
    applyPortUnit(p.channels, portUnit);
    p.ref = ref;
    p.label = label;
    p.type = type;
    probes_.push_back(std::move(p));
    rebuildTraces();
    return true;
}

bool ScopeModel::removeProbe(const ProbeRef& ref)
{
    const int i = indexOf(ref);
    if (i < 0)
        return false;
    probes_.erase(probes_.begin() + i);
    rebuildTraces();
    return true;
}

int ScopeModel::indexOf(const ProbeRef& ref) const
{
    for (std::size_t i = 0; i < probes_.size(); ++i)
        if (probes_[i].ref == ref)
            return int(i);
    return -1;
}

void ScopeModel::setLabel(const ProbeRef& ref, const QString& label)
{
    const int i = indexOf(ref);
    if (i >= 0 && probes_[size_t(i)].label != label) {
        probes_[size_t(i)].label = label;
        rebuildTraces();
    }
}

void ScopeModel::setSource(const ProbeRef& ref, const ProbeHistory* history, std::uint64_t ringDropped)
{
    const int i = indexOf(ref);
    if (i < 0)
        return;
    ScopeProbe& p = probes_[size_t(i)];
    // A history of another type (the port changed type under a replaced node) is not
    // this probe's: show nothing rather than misread its columns.
    p.history = history && history->type() == p.type ? history : nullptr;
    p.ringDropped = ringDropped;
}

void ScopeModel::clearSources()
{
    for (ScopeProbe& p : probes_) {
        p.history = nullptr;
        p.ringDropped = 0;
    }
}

void ScopeModel::rebuildTraces()
{
    traces_.clear();
    std::size_t widest = 0;
    for (std::size_t i = 0; i < probes_.size(); ++i) {
        const ScopeProbe& p = probes_[i];
        widest = std::max(widest, p.channels.channels.size());
        for (std::size_t c = 0; c < p.channels.channels.size(); ++c) {
            const ScopeChannel& ch = p.channels.channels[c];
            traces_.push_back({int(i), int(c), ch.name.isEmpty() ? p.label : p.label + ' ' + ch.name, ch.unit});
        }
    }
    scratch_.assign(widest, 0.0);
}

// ---- data ----------------------------------------------------------------------------

QStringList ScopeModel::units() const
{
    QStringList out;
    for (const ScopeTrace& t : traces_)
        if (!out.contains(t.unit))
            out << t.unit;
    return out;
}

std::vector<int> ScopeModel::stateProbes() const
{
    std::vector<int> out;
    for (std::size_t i = 0; i < probes_.size(); ++i)
        if (probes_[i].channels.isState)
            out.push_back(int(i));
    return out;
}

std::optional<FrameRange> ScopeModel::extent() const
{
    std::optional<FrameRange> r;
    for (const ScopeProbe& p : probes_) {
        if (!p.history || p.history->size() == 0)
            continue;
        const FrameRange h{p.history->frame(0), p.history->frame(p.history->size() - 1) + 1};
        r = r ? FrameRange{std::min(r->begin, h.begin), std::max(r->end, h.end)} : h;
    }
    return r;
}

std::size_t ScopeModel::lowerBound(const ProbeHistory& h, std::int64_t frame)
{
    std::size_t lo = 0, hi = h.size();
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (h.frame(mid) < frame)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

void ScopeModel::sampleValues(int probeIndex, std::size_t i, double* out) const
{
    const ScopeProbe& p = probes_[size_t(probeIndex)];
    channelValues(p.channels, p.history->values(i), out);
}

std::optional<double> ScopeModel::valueAt(int trace, std::int64_t frame) const
{
    if (trace < 0 || trace >= int(traces_.size()))
        return std::nullopt;
    const ScopeTrace& t = traces_[size_t(trace)];
    const ScopeProbe& p = probes_[size_t(t.probe)];
    if (!p.history)
        return std::nullopt;
    const std::size_t i = lowerBound(*p.history, frame);
    if (i >= p.history->size() || p.history->frame(i) != frame)
        return std::nullopt;
    sampleValues(t.probe, i, scratch_.data());
    return scratch_[size_t(t.channel)];
}

QString ScopeModel::stateLabel(int probeIndex, int value) const
{
    const ScopeProbe* p = probe(probeIndex);
    const QString label = p && p->history ? p->history->stateLabel(value) : QString();
    return label.isEmpty() ? QString::number(value) : label;
}

std::vector<StateSegment> ScopeModel::stateSegments(int probeIndex, std::int64_t from, std::int64_t to) const
{
    std::vector<StateSegment> out;
    const ScopeProbe* p = probe(probeIndex);
    if (!p || !p->channels.isState || !p->history || from >= to)
        return out;
    const ProbeHistory& h = *p->history;
    std::size_t i = lowerBound(h, from);
    // The run that covers `from` may have started before it.
    if (i > 0 && i <= h.size())
        --i;
    for (; i < h.size(); ++i) {
        const std::int64_t f = h.frame(i);
        if (f >= to)
            break;
        const int v = int(h.values(i)[0]);
        if (!out.empty() && out.back().value == v && out.back().endFrame == f) {
            out.back().endFrame = f + 1;
            continue;
        }
        out.push_back({f, f + 1, v, QString()});
    }
    std::erase_if(out, [from](const StateSegment& s) { return s.endFrame <= from; });
    for (StateSegment& s : out) {
        s.startFrame = std::max(s.startFrame, from);
        s.endFrame = std::min(s.endFrame, to);
        s.label = stateLabel(probeIndex, s.value);
    }
    return out;
}

std::optional<StateSegment> ScopeModel::stateAt(int probeIndex, std::int64_t frame) const
{
    const std::vector<StateSegment> s = stateSegments(probeIndex, frame, frame + 1);
    if (s.empty())
        return std::nullopt;
    return s.front();
}

QString ScopeModel::cursorText(std::int64_t frame) const
{
    QStringList parts;
    std::optional<double> time;
    for (std::size_t t = 0; t < traces_.size(); ++t) {
        const std::optional<double> v = valueAt(int(t), frame);
        if (!v)
            continue;
        parts << QStringLiteral("%1 %2%3").arg(traces_[t].name, QString::number(*v, 'g', 5),
                                               traces_[t].unit.isEmpty() ? QString() : ' ' + traces_[t].unit);
    }
    for (int p : stateProbes())
        if (const std::optional<StateSegment> s = stateAt(p, frame))
            parts << QStringLiteral("%1 %2").arg(probes_[size_t(p)].label, s->label);
    if (parts.isEmpty())
        return {};
    for (const ScopeProbe& p : probes_) {
        if (!p.history)
            continue;
        const std::size_t i = lowerBound(*p.history, frame);
        if (i < p.history->size() && p.history->frame(i) == frame) {
            time = p.history->time(i);
            break;
        }
    }
    const QString head = time ? QStringLiteral("frame %1 (%2 s)").arg(frame).arg(*time, 0, 'f', 3)
                              : QStringLiteral("frame %1").arg(frame);
    return head + QStringLiteral("   ") + parts.join(QStringLiteral("   "));
}

QStringList ScopeModel::overruns() const
{
    QStringList out;
    for (const ScopeProbe& p : probes_) {
        const std::uint64_t discarded = p.history ? p.history->discarded() : 0;
        if (discarded == 0 && p.ringDropped == 0)
            continue;
        QStringList what;
        if (discarded > 0)
            what << QStringLiteral("%1 oldest samples discarded (history cap %2)").arg(discarded).arg(p.history->capacity());
        if (p.ringDropped > 0)
            what << QStringLiteral("ring dropped %1").arg(p.ringDropped);
        out << QStringLiteral("%1: %2").arg(p.label, what.join(QStringLiteral("; ")));
    }
    return out;
}

// ---- time window -----------------------------------------------------------------------

void ScopeModel::setFollowing(bool on)
{
    if (following_ && !on)
        frozenBegin_ = window().begin;
    following_ = on;
}

void ScopeModel::setWindowFrames(std::int64_t frames)
{
    const FrameRange before = window();
    windowFrames_ = std::clamp(frames, kMinWindow, kMaxWindow);
    if (!following_)
        frozenBegin_ = before.begin;
}

FrameRange ScopeModel::window() const
{
    if (!following_)
        return {frozenBegin_, frozenBegin_ + windowFrames_};
    const std::optional<FrameRange> e = extent();
    if (!e)
        return {0, windowFrames_};
    // Less data than the window: it starts at the first sample and fills towards the
    // right (no empty stretch of frames before the take); then it scrolls with the newest.
    if (e->end - e->begin < windowFrames_)
        return {e->begin, e->begin + windowFrames_};
    return {e->end - windowFrames_, e->end};
}

void ScopeModel::scrollBy(std::int64_t frames)
{
    const FrameRange w = window();
    following_ = false;
    frozenBegin_ = w.begin + frames;
}

void ScopeModel::zoomBy(double factor, std::int64_t anchor)
{
    if (!(factor > 0) || !std::isfinite(factor))
        return;
    const FrameRange w = window();
    const std::int64_t length =
        std::clamp(std::int64_t(std::llround(double(w.length()) * factor)), kMinWindow, kMaxWindow);
    const double at = w.length() > 0 ? double(anchor - w.begin) / double(w.length()) : 0.5;
    following_ = false;
    windowFrames_ = length;
    frozenBegin_ = anchor - std::int64_t(std::llround(at * double(length)));
}

// ---- Y range ---------------------------------------------------------------------------

void ScopeModel::setFixedRange(double lo, double hi)
{
    if (lo > hi)
        std::swap(lo, hi);
    if (!(hi - lo > 0)) {
        lo -= 1.0;
        hi += 1.0;
    }
    fixedLo_ = lo;
    fixedHi_ = hi;
    autoRange_ = false;
}

std::pair<double, double> ScopeModel::yRange() const
{
    if (!autoRange_)
        return {fixedLo_, fixedHi_};
    return dataRange(nullptr);
}

std::pair<double, double> ScopeModel::yRange(const QString& unit) const
{
    if (unit == kOnOff)
        return {-0.2, 1.2};
    if (!autoRange_)
        return {fixedLo_, fixedHi_};
    return dataRange(&unit);
}

std::pair<double, double> ScopeModel::dataRange(const QString* unit) const
{
    const FrameRange w = window();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t p = 0; p < probes_.size(); ++p) {
        const ScopeProbe& probe = probes_[p];
        if (!probe.history || probe.channels.channels.empty())
            continue;
        const std::vector<ScopeChannel>& channels = probe.channels.channels;
        const std::size_t n = channels.size();
        if (unit && std::none_of(channels.begin(), channels.end(), [unit](const ScopeChannel& c) { return c.unit == *unit; }))
            continue;
        for (std::size_t i = lowerBound(*probe.history, w.begin); i < probe.history->size(); ++i) {
            if (probe.history->frame(i) >= w.end)
                break;
            sampleValues(int(p), i, scratch_.data());
            for (std::size_t c = 0; c < n; ++c)
                if ((!unit || channels[c].unit == *unit) && std::isfinite(scratch_[c])) {
                    lo = std::min(lo, scratch_[c]);
                    hi = std::max(hi, scratch_[c]);
                }
        }
    }
    if (!(lo <= hi))
        return {-1.0, 1.0};
    if (hi - lo < 1e-12)
        return {lo - 1.0, hi + 1.0};
    const double pad = 0.05 * (hi - lo);
    return {lo - pad, hi + pad};
}

} // namespace kg::ui
