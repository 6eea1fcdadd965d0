// body.bvh_writer: records the reconstructed animation as a BVH file (the layout of
// capture/pose_clip.h: the body's 17 joints, rest offsets from the body
// input, ZYX rotations in degrees, metres) that Blender's importer accepts.
//
// Threads: process() hands each frame's Pose to a capture::PoseBvhRecorder (lock-free,
// no allocation); the recorder's own thread formats and writes. The recorder is
// created in prepare() (the compiling thread, graph/node.h) and opens the file only when frames come,
// so a recompile does not truncate a recording: adoptState() keeps the previous
// plan's recorder when the file and rate are the same. The file is complete when
// the run ends (finishOutput: an offline run's end, the editor's Stop) or the
// recorder is released (the node leaves the graph): FILE.part is renamed to FILE
// then. reset() (a new run from frame 0) writes the take again.
//
// Full queue: a real-time run drops the frame (counted; problem "frames dropped");
// an offline run waits for the writer, so an offline export is never short.
//
// A file that cannot be written fails the run: an enabled writer whose folder does
// not exist (or is not a writable folder) fails configure, before a frame runs; a
// write that fails later is reported by finishOutput() at the end of an offline run.
#include "body_nodes.h"

#include "body/body_value.h"
#include "capture/pose_bvh_recorder.h"
#include "graph/node_spec.h"
#include "nodes/io/output_files.h"
#include "io/bounded_file.h"


#include <string>
#include <thread>

namespace kg::nodes {
namespace {

struct BvhWriterState {
    std::int64_t frames = 0;
};

class BvhWriterNode final : public SpecNode<BvhWriterNode, BvhWriterState> {
public:
    struct In { enum { pose, body }; };
    static NodeSpec<BvhWriterNode> spec();

    void prepare(const PrepareContext& c) override
    {
        // A disabled or not yet armed writer has no recorder (no thread, no file).
        if (writing_)
            recorder_ = std::make_shared<capture::PoseBvhRecorder>(path_, 1.0 / (c.rate > 0 ? c.rate : 60.0));
    }
    void reset() override
    {
        if (recorder_)
            recorder_->restart();
        SpecNode::reset();
    }
    void adoptState(Node& previous) override
    {
        auto& o = static_cast<BvhWriterNode&>(previous);
        if (recorder_ && o.recorder_ && o.pathKey_ == pathKey_ && o.recorder_->frameTime() == recorder_->frameTime())
            std::swap(recorder_, o.recorder_);   // ours (never fed) is released with the old plan
        SpecNode::adoptState(previous);
    }
    void process(const FrameContext& f, const PortIO& io) override
    {
        if (recorder_) {
            const Pose& pose = io.input<Pose>(In::pose);
            const auto& dims = io.input<body::BodyDimensions>(In::body);
            bool queued = recorder_->push(pose, dims);
            while (!queued && !f.realTime && !recorder_->failed()) {
                std::this_thread::yield();
                queued = recorder_->push(pose, dims);
            }
            if (queued)
                ++state_.frames;
            else if (!recorder_->failed())
                reportProblem("BVH writer fell behind: frames dropped");
            if (recorder_->failed())
                reportProblem("BVH writer cannot write its file (see the log)");
        } else if (enabled_) {
            reportProblem(kOutputsNotArmed);
        }
        io.output<Scalar>(0) = double(state_.frames);
    }

    // The run ended (graph/node.h): the file is completed, and a fresh recorder (which
    // opens nothing until frames come) waits for the next run of this instance.
    bool finishOutput(QString* error) override
    {
        if (!recorder_)
            return true;
        const bool ok = recorder_->finish(error);
        recorder_ = std::make_shared<capture::PoseBvhRecorder>(path_, recorder_->frameTime());
        return ok;
    }

private:
    bool configured(QString* error) override
    {
        if (path_.isEmpty()) {
            *error = QStringLiteral("file: no file to write the BVH to");
            return false;
        }
        // An enabled writer whose file cannot be made, or would replace a file that is not
        // its own, fails here, before a frame runs (nodes/io/output_files.h). Not armed:
        // it writes nothing, so nothing to check yet.
        writing_ = enabled_ && graphOutputsArmed();
        if (writing_ && !checkOutputFile(path_, OutputFormat::Bvh, error))
            return false;
        pathKey_ = path_.toStdU16String();
        return true;
    }

    QString path_;
    std::u16string pathKey_;   // path_ as a std string: adoptState() compares it without Qt
    bool enabled_ = true;
    bool writing_ = false;     // enabled and armed when configured
    std::shared_ptr<capture::PoseBvhRecorder> recorder_;
};

NodeSpec<BvhWriterNode> BvhWriterNode::spec()
{
    using N = BvhWriterNode;
    return NodeSpec<N>("body.bvh_writer", "BVH Writer", "Body",
                       "Records the pose as a BVH file (17 joints, rest offsets from the body, ZYX degrees, metres), "
                       "complete when the run ends.")
        .in<Pose>(In::pose, "pose", "The pose to record, world metres.")
        .in<body::BodyDimensions>(In::body, "body", "Body the pose was made with (the BVH's offsets).")
        .out<Scalar>(0, "frames", "Frames handed to the writer in this take.")
        .file("file", &N::path_,
              "BVH file to write (relative paths: the graph file's folder). Written as FILE.part, renamed "
              "when the run ends.")
        .boolean("enabled", &N::enabled_, true, "Record; off passes frames by.");
}

} // namespace

NodeTypeInfo bvhWriterNodeType() { return BvhWriterNode::spec().info(); }

} // namespace kg::nodes
