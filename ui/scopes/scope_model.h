// What one scope shows, without widgets: its probes (in the order they were added),
// the traces their channels make (scope_channels.h), the state timelines of State
// probes, the time window (following the latest frame, or frozen; scrolled and
// zoomed), the Y range (auto over the window, or fixed) and the values at a frame for
// the cursor.
//
// Data: each probe reads a ProbeHistory the caller owns (GraphRuntime's, one per
// document probe) and points the model at with setSource() before each read; the
// model copies nothing, so the scope holds what the history holds: the whole take up
// to the history's cap, older samples counted as discarded. A history must outlive
// its setSource() call until the next setSource()/clearSources(); histories go away
// with their probe or runtime, so the owner re-points the model at every refresh.
//
// Units: time in frames (ProbeHistory frame numbers; the widget labels its axis in
// seconds, frame / rate); values in the channel's unit (scope_channels.h: the type's,
// else the port's), one Y range per unit (units(), yRange(unit)).
// Thread: GUI thread (the histories' consumer).
#pragma once

#include "scope_channels.h"

#include "graph/editor_layout.h"
#include "graph/probe_history.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace kg::ui {

struct ScopeProbe {
    ProbeRef ref;
    QString label;                            // "node.port"
    TypeId type = kInvalidType;
    ScopeChannelSet channels;
    const ProbeHistory* history = nullptr;    // none yet (not compiled) or gone
    std::uint64_t ringDropped = 0;            // samples the ring had no room for
};

struct ScopeTrace {
    int probe = 0;       // index in probes()
    int channel = 0;     // index in that probe's channels
    QString name;        // "swivel.left_arm", "hand.pose Rx"
    QString unit;
};

// A run of one state: frames [startFrame, endFrame), endFrame one past the last sample.
struct StateSegment {
    std::int64_t startFrame = 0;
    std::int64_t endFrame = 0;
    int value = 0;
    QString label;       // the state's label ("front"), or its number when unknown
    bool operator==(const StateSegment&) const = default;
};

struct FrameRange {
    std::int64_t begin = 0;   // first frame shown
    std::int64_t end = 0;     // one past the last
    std::int64_t length() const { return end - begin; }
};

class ScopeModel {
public:
    // ---- probes ------------------------------------------------------------------
    // False with *error ("name.port: type 'X' has no columns to plot") when its type
    // cannot be drawn, or when the scope shows it already. `portUnit` (port_unit.h)
    // is the unit of the channels whose type has none.
    bool addProbe(const ProbeRef& ref, const QString& label, TypeId type, QString* error = nullptr);
    bool addProbe(const ProbeRef& ref, const QString& label, TypeId type, const QString& portUnit,
                  QString* error = nullptr);
    bool removeProbe(const ProbeRef& ref);
    int indexOf(const ProbeRef& ref) const;   // -1 when not shown
    const std::vector<ScopeProbe>& probes() const { return probes_; }
    void setLabel(const ProbeRef& ref, const QString& label);
    // Points a probe at its history (nullptr: none) and its ring's drop count.
    void setSource(const ProbeRef& ref, const ProbeHistory* history, std::uint64_t ringDropped = 0);
    void clearSources();

    // ---- data --------------------------------------------------------------------
    const std::vector<ScopeTrace>& traces() const { return traces_; }
    // The traces' units, each once, in the order of their first trace ("" included
    // when a trace has no unit): one value axis each.
    QStringList units() const;
    // Indices of the State probes, in probe order (one timeline lane each).
    std::vector<int> stateProbes() const;
    // The oldest and newest frame any probe holds; nullopt when none holds a sample.
    std::optional<FrameRange> extent() const;
    // Sample index of the first sample at or after `frame` (size() when none).
    static std::size_t lowerBound(const ProbeHistory& h, std::int64_t frame);
    // A trace's value at `frame`; nullopt when its history does not hold that frame.
    std::optional<double> valueAt(int trace, std::int64_t frame) const;
    // The channel values of probe `probe`'s sample i (out: one per channel).
    void sampleValues(int probe, std::size_t i, double* out) const;
    // The runs of a State probe that overlap [from, to), clipped to it; a gap in the
    // frames (a probe re-added, a rate change) ends a run.
    std::vector<StateSegment> stateSegments(int probe, std::int64_t from, std::int64_t to) const;
    std::optional<StateSegment> stateAt(int probe, std::int64_t frame) const;
    QString stateLabel(int probe, int value) const;
    // "frame 120 (0.5 s)  swivel.left_arm 12.3 deg  upper_state.state left"; empty
    // when no probe holds the frame.
    QString cursorText(std::int64_t frame) const;
    // "probe: N oldest samples discarded (history cap C); ring dropped M" per probe
    // that lost any; empty when none did.
    QStringList overruns() const;

    // ---- time window (frames) ------------------------------------------------------
    // Following: the window ends at the newest frame (while there is less data than
    // the window, it starts at the first sample). Frozen: it stays where it is
    // while data keeps arriving (pause). Scrolling or zooming freezes it.
    bool following() const { return following_; }
    void setFollowing(bool on);
    std::int64_t windowFrames() const { return windowFrames_; }
    void setWindowFrames(std::int64_t frames);         // clamped to [kMinWindow, kMaxWindow]
    FrameRange window() const;
    void scrollBy(std::int64_t frames);
    // Scales the window length by `factor` (< 1 zooms in) keeping `anchor` where it is.
    void zoomBy(double factor, std::int64_t anchor);
    static constexpr std::int64_t kMinWindow = 16;
    static constexpr std::int64_t kMaxWindow = std::int64_t(1) << 22;

    // ---- Y range -------------------------------------------------------------------
    bool autoRange() const { return autoRange_; }
    void setAutoRange(bool on) { autoRange_ = on; }
    void setFixedRange(double lo, double hi);   // also turns auto off; lo < hi (else swapped / widened)
    // Auto: the min and max of every trace over the window, padded by 5% (a flat or
    // empty window gets +-1 around its value); fixed: as set.
    std::pair<double, double> yRange() const;
    // The same over the traces of one unit; an on/off unit (kOnOff) is always
    // [-0.2, 1.2], auto or fixed (0 and 1 with room).
    std::pair<double, double> yRange(const QString& unit) const;

private:
    void rebuildTraces();
    std::pair<double, double> dataRange(const QString* unit) const;   // auto Y of one unit; nullptr: every trace
    const ScopeProbe* probe(int i) const { return i >= 0 && i < int(probes_.size()) ? &probes_[size_t(i)] : nullptr; }

    std::vector<ScopeProbe> probes_;
    std::vector<ScopeTrace> traces_;
    bool following_ = true;
    std::int64_t windowFrames_ = 2400;   // 10 s at 240 Hz
    std::int64_t frozenBegin_ = 0;
    bool autoRange_ = true;
    double fixedLo_ = -1.0, fixedHi_ = 1.0;
    mutable std::vector<double> scratch_;   // one sample's channel values
};

} // namespace kg::ui
