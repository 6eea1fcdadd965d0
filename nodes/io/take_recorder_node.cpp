// io.take_recorder: records the tracker samples it is given as a take CSV
// (take/take.h) while the run goes on, the take that source.take plays back.
//
// Inputs: the 15 tracker ports of source.take / source.tracker (take_playback.h
// kTrackerPorts), by the same names; a take's columns are the inputs linked when its
// first frame is recorded (unconnected inputs are not recorded). Each row's time is
// the frame time (seconds; on a live run the device clock, one frame per device
// cycle), so a take recorded at the graph's rate replays frame for frame.
//
// Threads: process() hands each frame's samples to a take::TakeRecorder (a copy into
// its preallocated queue: no allocation, lock, log or system call); the recorder's own
// thread formats the rows and appends them to the file, flushing every few frames.
// The recorder is made in prepare() (the compiling thread, graph/node.h) and opens the file only when
// frames come, so a recompile does not truncate a recording: adoptState() keeps the
// previous plan's recorder when the file and rate are the same. reset() (a new run
// from frame 0) writes the take again. The file is closed when the recorder is
// released (the node leaves the graph, the plan is freed) or at finishOutput().
//
// Full queue: a real-time run drops the frame (counted in `dropped`; problem "take
// recorder fell behind: frames dropped"); an offline run waits for the writer, so an
// offline recording is never short.
//
// Failure: an enabled recorder whose folder does not exist (or is not writable) fails
// configure, before a frame runs; a write that fails later is the node's problem and
// is reported by finishOutput() at the end of a batch run.
#include "recording_nodes.h"

#include "nodes/sources/take_playback.h"

#include "graph/node_spec.h"
#include "nodes/io/output_files.h"
#include "io/bounded_file.h"
#include "take/take_recorder.h"


#include <string>
#include <thread>

namespace kg::nodes {
namespace {

constexpr int kFrames = 0, kDropped = 1;

struct TakeRecorderState {
    std::int64_t frames = 0;    // handed to the recorder in this take
    std::int64_t dropped = 0;   // refused by a full queue in this take
};

class TakeRecorderNode final : public SpecNode<TakeRecorderNode, TakeRecorderState> {
public:
    static NodeSpec<TakeRecorderNode> spec();

    void prepare(const PrepareContext& c) override
    {
        if (!writing_)
            return;   // a disabled or not yet armed recorder has no recorder (no thread, no file)
        recorder_ = makeRecorder(c.rate > 0 ? c.rate : 60.0);
    }
    void reset() override
    {
        if (recorder_)
            recorder_->restart();
        SpecNode::reset();
    }
    void adoptState(Node& previous) override
    {
        auto& o = static_cast<TakeRecorderNode&>(previous);
        if (recorder_ && o.recorder_ && o.pathKey_ == pathKey_ && o.recorder_->rate() == recorder_->rate())
            std::swap(recorder_, o.recorder_);   // ours (never fed) is released with the old plan
        SpecNode::adoptState(previous);
    }
    void process(const FrameContext& f, const PortIO& io) override
    {
        const std::uint32_t columns = std::uint32_t(io.linked & ((1u << kTrackerPortCount) - 1));
        if (recorder_ && columns == 0) {
            reportProblem("no tracker input is connected: nothing is recorded");
        } else if (recorder_) {
            TrackerSample samples[kTrackerPortCount];
            for (int i = 0; i < kTrackerPortCount; ++i)
                samples[i] = io.input<TrackerSample>(i);
            bool queued = recorder_->push(f.time, samples, columns);
            while (!queued && !f.realTime && !recorder_->failed()) {
                std::this_thread::yield();
                queued = recorder_->push(f.time, samples, columns);
            }
            if (queued)
                ++state_.frames;
            else
                ++state_.dropped;
            if (recorder_->failed())
                reportProblem("take recorder cannot write its file (see the log)");
            else if (state_.dropped > 0)
                reportProblem("take recorder fell behind: frames dropped");
        } else if (enabled_) {
            reportProblem(kOutputsNotArmed);
        }
        io.output<Scalar>(kFrames) = double(state_.frames);
        io.output<Scalar>(kDropped) = double(state_.dropped);
    }

    // The run ended (graph/node.h): the take is completed, and a fresh recorder (which
    // opens nothing until frames come) waits for the next run of this instance.
    bool finishOutput(QString* error) override
    {
        if (!recorder_)
            return true;
        const bool ok = recorder_->finish(error);
        recorder_ = makeRecorder(recorder_->rate());
        return ok;
    }

private:
    std::shared_ptr<take::TakeRecorder> makeRecorder(double rate) const
    {
        QStringList names;
        for (const char* port : kTrackerPorts)
            names << QString::fromLatin1(port);
        return std::make_shared<take::TakeRecorder>(path_, names, rate, QStringLiteral("kinegraph io.take_recorder"));
    }

    bool configured(QString* error) override
    {
        if (path_.isEmpty()) {
            *error = QStringLiteral("file: no file to write the take to");
            return false;
        }
        writing_ = enabled_ && graphOutputsArmed();   // see body.bvh_writer
        if (writing_ && !checkOutputFile(path_, OutputFormat::Take, error))
            return false;
        pathKey_ = path_.toStdU16String();
        return true;
    }

    QString path_;
    std::u16string pathKey_;   // path_ as a std string: adoptState() compares it without Qt
    bool enabled_ = true;
    bool writing_ = false;     // enabled and armed when configured
    std::shared_ptr<take::TakeRecorder> recorder_;
};

NodeSpec<TakeRecorderNode> TakeRecorderNode::spec()
{
    using N = TakeRecorderNode;
    NodeSpec<N> s("io.take_recorder", "Take Recorder", "IO",
                  "Records the tracker samples as a take CSV (what source.take plays), written as the run goes: "
                  "after a crash the file holds every frame but the last few.");
    for (int i = 0; i < kTrackerPortCount; ++i)
        s.in<TrackerSample>(i, kTrackerPorts[i], "Tracker to record (world, metres); unconnected: not recorded.");
    return s.out<Scalar>(kFrames, "frames", "Frames handed to the writer in this take.")
        .out<Scalar>(kDropped, "dropped", "Frames dropped in this take (the writer fell behind in a real-time run).")
        .file("file", &N::path_,
              "Take CSV to write (relative paths: the graph file's folder). Written in place as the run goes; a "
              "new run from frame 0 writes it again.")
        .boolean("enabled", &N::enabled_, true, "Record; off passes frames by.");
}

} // namespace

NodeTypeInfo takeRecorderNodeType() { return TakeRecorderNode::spec().info(); }

} // namespace kg::nodes
