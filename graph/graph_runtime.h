// Keeps a running Scheduler in step with a GraphDocument: every change (and every
// probe added or removed) is compiled and submitted; the stream never stops.
//
// Thread: control thread (the document's), except where noted. A burst of document
// changes is coalesced into one compile request, queued to the event loop; the
// compile runs on the runtime's worker thread (CompileWorker) and never blocks the
// GUI. Every request bumps a generation number; a result that comes back after a
// newer request is dropped, so what runs is always the latest edit's plan. sync()
// compiles on the calling thread instead (tests, batch runners). Only changes count:
// the snapshot of a request is compared field by field with the one last submitted,
// and an equal one (a rename, an undo back to what runs) compiles nothing.
//
// While the document does not compile the last good plan keeps running and
// lastErrors() says why the new one was refused.
//
// The rate (graph_rate.h): the runtime is the one owner of the rate a graph runs at.
// It is the document's (saved with the graph) unless the runtime was made with an
// override (a command line's --rate); setRate() changes the document's and drops the
// override. A change recompiles (queued) like any edit: the probes, their rings and
// histories and the running stream are kept, and rateChanged() tells the clock that
// paces the run (playback.h), which takes the new rate at its next frame.
//
// Opening another graph (the document cleared or reloaded, documentReset()): the
// status snapshot is emptied at once and statusChanged() fires, so no view shows the
// previous graph's node problems, duration or frame while the new plan compiles; and
// the next compile configures every node afresh (no instance of the previous graph is
// taken over, though ids repeat).
//
// Node status for the UI: refreshStatus() (or a timer, setStatusInterval, which also
// drains the probes) reads the running plan (node status, source duration), the
// scheduler's statistics (frames, frame times, late frames) and the probe histories
// into a NodeStatusSnapshot that readers hold by shared_ptr for as long as they
// like; no reader ever touches a plan pointer.
#pragma once

#include "compile_worker.h"
#include "node_status.h"
#include "probe.h"
#include "probe_history.h"
#include "scheduler.h"

#include <QObject>
#include <QTimer>

#include <memory>

namespace kg {

class GraphDocument;
class Playback;

class GraphRuntime : public QObject {
    Q_OBJECT
public:
    // rateOverride: a graph rate (isGraphRate) runs at it whatever the document says;
    // 0 follows the document's rate. Callers parse it with parseGraphRate; anything
    // else is not a rate and is ignored (asserted in debug builds).
    explicit GraphRuntime(GraphDocument& doc, double rateOverride = 0, QObject* parent = nullptr);
    ~GraphRuntime() override;

    // Play / pause / stop / step / seek of this runtime's run (playback.h): the one
    // thing that starts and stops the scheduler below; a view only asks it.
    Playback& playback() { return *playback_; }
    const Playback& playback() const { return *playback_; }
    // For readers of the run's statistics and plan. Runs are started by playback();
    // only a test that never uses playback() starts this scheduler itself.
    Scheduler& scheduler() { return scheduler_; }
    const GraphDocument& document() const { return doc_; }
    double rate() const;                                  // Hz: the override, else the document's
    double rateOverride() const { return rateOverride_; }  // 0: none
    // The document's rate (one undo step), the override dropped. False with *error for
    // a value that is not a graph rate (nothing changes).
    bool setRate(double hz, QString* error = nullptr);

    // ---- probes: the document's probe list is the one model -------------------------
    // Every probe the document lists on an output its type has gets a ring (made when
    // the probe appears, kept while it is listed, so a reader's ring outlives plan
    // swaps) and a ProbeHistory. A ring has one consumer: either drain rings yourself
    // (ring()) or let drainProbes() move them into the histories, not both.

    // Adds the probe to the document (one undo step) and returns its ring, or nullptr
    // and *error ("name.port ...") when the node's type has no such output. A node of
    // an unregistered type keeps the probe in the document (saved with the graph) but
    // has no ring: nullptr, with *error saying so. `capacity` sizes a ring made now.
    // Takes effect with the next compile (queued, or sync()).
    std::shared_ptr<ProbeRing> addProbe(NodeId node, const QString& port, std::size_t capacity = 4096,
                                        QString* error = nullptr);
    bool removeProbe(const std::shared_ptr<ProbeRing>& ring);   // removes it from the document
    std::shared_ptr<ProbeRing> ring(NodeId node, const QString& port) const;
    void drainProbes();
    const ProbeHistory* history(NodeId node, const QString& port) const;
    // Samples each history keeps (for probes added after the call); default 1 << 16,
    // and never more than 32 MiB of numbers.
    void setHistoryCapacity(std::size_t samples) { historyCapacity_ = samples; }

    // Taps that are not the document's probes (a recording's, ui/shell/recording.h):
    // listed with the probes in every compile from now on, never saved, no history;
    // the caller owns and drains the rings. Replaces the previous extra taps. Takes
    // effect with the next compile (queued, or sync()).
    void setExtraTaps(std::vector<ProbeEntry> taps);
    // Bit i set: output i of `node` carries something in the last submitted plan
    // (Node::servesOutput, read when it was submitted; outputs 0..63); 0 when the
    // node is not in it.
    std::uint64_t servedOutputs(NodeId node) const;

    // Asks for a compile of the document as it is now and returns at once.
    void requestCompile();
    // Compiles on this thread, waiting for a worker compile in progress, and submits.
    // Returns false when the document does not compile (the previous plan keeps
    // running).
    bool sync();
    // The next compile configures every node afresh (files changed on disk).
    void reloadAll();

    const QList<CompileError>& lastErrors() const { return errors_; }
    int compiles() const { return compiles_; }                 // plans submitted
    std::uint64_t generation() const { return generation_; }   // of the latest request
    std::uint64_t droppedResults() const { return dropped_; }  // stale worker results
    // Of the last submitted compile: instances configured / taken over unchanged.
    std::size_t lastConfigured() const { return lastConfigured_; }
    std::size_t lastReused() const { return lastReused_; }

    // ---- node status ---------------------------------------------------------------
    void refreshStatus();
    std::shared_ptr<const NodeStatusSnapshot> status() const { return status_; }
    void setStatusInterval(int ms);   // 0 (default): only refreshStatus()

signals:
    void compiled();
    void compileFailed(const QList<kg::CompileError>& errors);
    // The document is back to the graph that runs (an edit that failed was undone):
    // nothing was compiled, and lastErrors() is now empty.
    void upToDate();
    void statusChanged();
    void rateChanged(double hz);   // rate() changed; the plan at the new rate follows

private:
    void rateMayHaveChanged();
    void documentReset();
    // The plan whose node status refreshStatus() reads: the running one; but while the
    // scheduler is stopped, and after documentReset() until the new graph's plan runs,
    // the one submitted last (what the next frame runs; nullptr before any), so no view
    // shows the status of a plan that is not the graph's.
    const Plan* statusPlan();
    void scheduleCompile();
    void takeResult(std::uint64_t generation, CompileResult result);
    void syncProbes();   // rings and histories for exactly the document's probes
    void flushProbeSync();   // a queued sync after a probe removal, now
    struct Tap {
        NodeId node = kInvalidNode;
        QString port;
        std::shared_ptr<ProbeRing> ring;
        std::unique_ptr<ProbeHistory> history;
    };
    const Tap* findTap(NodeId node, const QString& port) const;

    GraphDocument& doc_;
    double rateOverride_ = 0;
    double lastRate_ = 0;              // rate() when rateChanged() last fired (or at start)
    std::vector<Tap> taps_;            // in the document's probe order
    std::vector<ProbeEntry> extraTaps_;   // setExtraTaps: after the document's
    std::vector<std::pair<NodeId, std::uint64_t>> served_;   // of the last submitted plan, per op
    ProbeSet probes_;                  // the same rings, as the compiler reads them
    std::size_t historyCapacity_ = 1 << 16;
    std::size_t nextRingCapacity_ = 0; // addProbe's capacity for the ring it makes
    bool probeSyncQueued_ = false;     // a probe was removed; taps not yet synced
    Scheduler scheduler_;
    std::unique_ptr<CompileWorker> worker_;
    GraphSnapshot submitted_;          // what the last submitted plan was built from
    bool haveSubmitted_ = false;
    GraphSnapshot requested_;          // the latest request's snapshot
    bool inFlight_ = false;            // requested_ is being compiled by the worker
    const Plan* latestSubmitted_ = nullptr;   // owned by the scheduler (see statusPlan)
    bool awaitingPlan_ = false;        // documentReset() until the new graph's plan runs
    std::uint64_t generation_ = 0;
    std::uint64_t dropped_ = 0;
    QList<CompileError> errors_;
    bool compileQueued_ = false;
    int compiles_ = 0;
    std::size_t lastConfigured_ = 0;
    std::size_t lastReused_ = 0;
    std::shared_ptr<const NodeStatusSnapshot> status_;
    QTimer statusTimer_;
    std::unique_ptr<Playback> playback_;   // last: destroyed (the run stopped) first
};

} // namespace kg
