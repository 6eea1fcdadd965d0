// The node API: what a node type declares and what an instance does each frame.
//
// Threads. Three threads touch a node, and the entry points below say which:
//  - The compiling thread: whichever thread runs the compile (Compiler::compile). In
//    the editor that is the runtime's compile worker (graph/compile_worker.h), never
//    the GUI thread, so a node may read files or open devices there without freezing
//    the window, and must not touch GUI objects (widgets, QPixmap, the document). In
//    batch runs (kinegraph-cli) and GraphRuntime::sync() it is the caller's thread.
//    One compile runs at a time per runtime, so a node's compile-time entry points
//    never run concurrently with each other. Instances are created, configured and
//    prepared here; a compile result may still be dropped (a newer edit came), and
//    then its new instances are destroyed without ever running.
//  - The control thread: the thread that owns the GraphDocument and the runtime (the
//    editor's GUI thread; main() in the CLI). After a plan is published it reads what
//    configure() set (servesOutput, sourceDuration, problem), calls finishOutput()
//    after an offline run, and destroys retired plans (Scheduler::collectRetired).
//    The compile that configured the node happened before (the result is handed over
//    through the runtime's queued event), so reads of configure-time members are safe.
//  - The scheduler thread: reset(), adoptState(), adoptForeignState() and process()
//    only, and there a node must not allocate, free, lock, log or touch Qt containers.
// A node is never destroyed on the scheduler thread. problem() may be read from any
// thread. tst_node_threads checks the editor's side of this (configure off the GUI
// thread, process on the scheduler's, destruction off the scheduler's).
//
// Ownership: the plan owns its instances (std::unique_ptr); a node owns what it
// makes, and shares process-wide resources (devices, listeners, pose channels) by
// shared_ptr so an instance of the next plan can take them over.
#pragma once

#include "params.h"
#include "value_types.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace kg {

using NodeId = std::int32_t;
inline constexpr NodeId kInvalidNode = -1;

// Timing of the frame being cooked. frame counts from 0 at the start of a run and
// keeps counting across plan swaps; time = frame / rate in offline runs, the clock's
// time (seconds since start) in real-time runs.
struct FrameContext {
    std::int64_t frame = 0;
    double time = 0.0;
    double dt = 0.0;       // seconds since the previous frame (1/rate offline)
    double rate = 0.0;     // nominal frames per second
    // True when a clock paces the run (Scheduler::start); false in offline runs,
    // where a recording sink may wait for its consumer instead of dropping frames.
    bool realTime = false;
};

// Typed access to a node's value slots, in declaration order. Slot pointers are
// fixed for the life of a plan.
struct PortIO {
    const void* const* in = nullptr;
    void* const* out = nullptr;
    // Bit i set: input i (i < 64) is driven by a link in this plan; clear, it reads
    // its constant (the parameter or the type's default). Fixed for the plan's life.
    std::uint64_t linked = 0;
    bool inputLinked(int i) const { return i >= 0 && i < 64 && (linked >> i) & 1u; }

    template <typename T>
    const T& input(int i) const { return *static_cast<const T*>(in[i]); }
    template <typename T>
    T& output(int i) const { return *static_cast<T*>(out[i]); }
};

struct PortSpec {
    QString name;
    TypeId type = kInvalidType;
    QString description;   // what it carries, its frame and unit
};

// What prepare() gets: the nominal frame rate of the run the plan is built for.
struct PrepareContext {
    double rate = 60.0;
};

class Node {
public:
    virtual ~Node() = default;

    // Compiling thread. Reads parameter values into plain members; may allocate, read
    // files and block. Returns false with a reason (e.g. a file parameter that cannot
    // be read); the compile then fails naming the node.
    virtual bool configure(const ParamValues& params, QString* error)
    {
        (void)params;
        (void)error;
        return true;
    }
    // Compiling thread, after configure, before the plan is published. May allocate.
    virtual void prepare(const PrepareContext& context) { (void)context; }
    // Scheduler thread: back to the state of a fresh run (start of a take).
    virtual void reset() {}
    // Scheduler thread, at the frame boundary where a new plan replaces the old one:
    // take over `previous`'s run-time state (same node id, same node type). May copy
    // or move plain members; must not allocate or free.
    virtual void adoptState(Node& previous) { (void)previous; }
    // Scheduler thread, at the same boundary, when the node with this id had another
    // type in the plan this one replaces (GraphDocument::replaceNode): take over what
    // makes sense from `previous` (a node of a type this one knows, e.g. through an
    // interface found with dynamic_cast; anything else is left alone). Same rules as
    // adoptState: no allocation, freeing, locks, logging or Qt containers. Default:
    // nothing (the node starts as a fresh one would).
    virtual void adoptForeignState(Node& previous) { (void)previous; }
    // Scheduler thread, once per frame, inputs already written by upstream nodes.
    virtual void process(const FrameContext& frame, const PortIO& io) = 0;

    // Compiling thread, on every compile after configure (a reused instance too, since a
    // wire edit configures nothing), for each output that feeds at least one link:
    // empty when the node can serve it, else why it cannot, naming what is missing
    // (a take source whose take has no tracker for a connected port). The compile
    // then fails with "NODE.PORT: reason": a connected output that could only carry
    // invalid values is a wiring error, not a default. Unconnected outputs are not
    // asked. Default: every output can be served.
    virtual QString unservedOutput(int output) const
    {
        (void)output;
        return {};
    }

    // Compiling or control thread, after configure: whether output `output` carries anything in
    // this configuration (a take source: the take has that tracker; a live source: a
    // station is mapped to it). Runners that record "every tracker the source gives"
    // (kinegraph-cli run --record-take, the editor's Record) ask it; it reads only what
    // configure set. Default: every output does.
    virtual bool servesOutput(int output) const
    {
        (void)output;
        return true;
    }

    // Compiling or control thread, after configure: the natural length in seconds of a source that
    // plays something finite (a take, a mocap file); negative for everything else.
    // Runners use it as the default run length.
    virtual double sourceDuration() const { return -1.0; }

    // Control thread, after a run has ended (no frame runs any more): an offline run's
    // last frame, or the editor's Stop (graph/playback.h). A node that writes a file
    // completes it here and returns false with *error (one line naming the file and
    // the reason) when it could not be written, so the run fails (the editor logs it).
    // The same instance may run again afterwards (Play after Stop: reset(), then
    // frames), so a writer readies itself here for a new output, allocating what it
    // needs (process() must not). Default: nothing written, true.
    virtual bool finishOutput(QString* error)
    {
        (void)error;
        return true;
    }

    // A run-time problem (NaN input, lost device...), as a static string, or nullptr.
    const char* problem() const noexcept { return problem_.load(std::memory_order_relaxed); }

protected:
    void reportProblem(const char* staticReason) noexcept { problem_.store(staticReason, std::memory_order_relaxed); }
    void clearProblem() noexcept { problem_.store(nullptr, std::memory_order_relaxed); }

private:
    std::atomic<const char*> problem_{nullptr};
};

struct NodeTypeInfo {
    QString typeName;        // stable id used in files, e.g. "math.muladd"
    QString displayName;     // for the palette
    QString category;        // palette group, e.g. "Math"
    QString description;
    std::vector<PortSpec> inputs;
    std::vector<PortSpec> outputs;
    // A parameter named like an input port gives that input's value while the port
    // is not connected (a Scalar or Vec3 parameter for a port of the same type).
    std::vector<ParamSpec> params;
    std::function<std::unique_ptr<Node>()> create;
    // Version of the type's parameter layout. Graph files record it per node; bump it
    // when a parameter is renamed, removed or changes meaning, and set `upgrade`.
    int version = 1;
    // Control thread, at load time (no instance exists): rewrites the parameters of a node saved with
    // `fromVersion` (< version) into this version's form, in place. Returns false with
    // *error (naming the parameter) when it cannot. Unset: old parameters load as they are.
    std::function<bool(int fromVersion, QVariantMap& params, QString* error)> upgrade;

    int inputIndex(const QString& name) const;
    int outputIndex(const QString& name) const;
    const ParamSpec* param(const QString& name) const;
};

} // namespace kg
