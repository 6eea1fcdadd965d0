// How often each tracker the graph uses was valid during a run: a tap on every
// TrackerSample output of a tracker source (source.take, source.tracker,
// source.vmc_in) that feeds a link, counted as the run drains. The required trackers
// are the trunk and tool ones (ports shoulder, waist, tool): every regression input
// and the hands' target rest on them, so one never valid means the body rested on
// nothing. `run` prints every fraction in its summary and fails on a required tracker
// never valid unless --keep-going; `fit` refuses it (issue 24). The optional ones
// (joint and foot trackers) may be absent from a whole take.
//
// Thread: control thread (the taps are drained where the run's probes are).
#pragma once

#include "graph/graph_document.h"
#include "graph/probe.h"

#include <memory>
#include <vector>

namespace kg::runs {

struct ValidityTap {
    QString label;   // "take.tool"
    bool required = false;   // a trunk or tool tracker
    std::shared_ptr<ProbeRing> ring;
    std::int64_t frames = 0, valid = 0;
    double fraction() const { return frames > 0 ? double(valid) / double(frames) : 0.0; }
};

class TrackerValidity {
public:
    // Adds the taps to `probes` (before the plan is compiled with them).
    TrackerValidity(const GraphDocument& doc, ProbeSet& probes, std::size_t capacity);

    void drain();   // counts what the taps hold
    const std::vector<ValidityTap>& taps() const { return taps_; }
    // "take.shoulder 100%, take.waist 100%, take.tool 0%"; empty without taps.
    QString summary() const;
    // The first required tap (port shoulder, waist or tool) that ran frames and was
    // never valid; nullptr when none.
    const ValidityTap* requiredNeverValid() const;

private:
    std::vector<ValidityTap> taps_;
};

} // namespace kg::runs
