// body.bvh_writer: records the reconstructed animation as a BVH file (the layout of
// devices/virtual/pose_clip.h: the body's 17 joints, rest offsets from the body
// input, ZYX rotations in degrees, metres) that Blender's importer accepts.
//
// Threads: process() hands each frame's Pose to a virt::PoseBvhRecorder (lock-free,
// no allocation); the recorder's own thread formats and writes. The recorder is
// created in prepare() (control thread) and opens the file only when frames come,
// so a recompile does not truncate a recording: adoptState() keeps the previous
// plan's recorder when the file and rate are the same. The file is complete when
// the recorder is released (the run ends, or the node leaves the graph): FILE.part
// is renamed to FILE then. reset() (a new run from frame 0) writes the take again.
//
// Full queue: a real-time run drops the frame (counted; problem "frames dropped");
// an offline run waits for the writer, so an offline export is never short.
#include "body_nodes.h"

#include "body/body_value.h"
#include "devices/virtual/pose_bvh_recorder.h"
#include "nodes/node_helpers.h"

#include <thread>

namespace kg::nodes {
namespace {

class BvhWriterNode final : public Node {
public:
    bool configure(const ParamValues& p, QString* error) override
    {
        path_ = p.string("file");
        enabled_ = p.boolean("enabled");
        if (path_.isEmpty()) {
            *error = QStringLiteral("file: no file to write the BVH to");
            return false;
        }
        return true;
    }
    void prepare(const PrepareContext& c) override
    {
        // A disabled writer has no recorder (no thread, no file).
        if (enabled_)
            recorder_ = std::make_shared<virt::PoseBvhRecorder>(path_, 1.0 / (c.rate > 0 ? c.rate : 60.0));
    }
    void reset() override
    {
        if (recorder_)
            recorder_->restart();
        frames_ = 0;
    }
    void adoptState(Node& previous) override
    {
        auto& o = static_cast<BvhWriterNode&>(previous);
        if (recorder_ && o.recorder_ && o.recorder_->path() == recorder_->path()
            && o.recorder_->frameTime() == recorder_->frameTime())
            std::swap(recorder_, o.recorder_);   // ours (never fed) is released with the old plan
        frames_ = o.frames_;
    }
    void process(const FrameContext& f, const PortIO& io) override
    {
        if (recorder_) {
            const Pose& pose = io.input<Pose>(0);
            const auto& dims = io.input<body::BodyDimensions>(1);
            bool queued = recorder_->push(pose, dims);
            while (!queued && !f.realTime && !recorder_->failed()) {
                std::this_thread::yield();
                queued = recorder_->push(pose, dims);
            }
            if (queued)
                ++frames_;
            else if (!recorder_->failed())
                reportProblem("BVH writer fell behind: frames dropped");
            if (recorder_->failed())
                reportProblem("BVH writer cannot write its file (see the log)");
        }
        io.output<Scalar>(0) = double(frames_);
    }

private:
    QString path_;
    bool enabled_ = true;
    std::shared_ptr<virt::PoseBvhRecorder> recorder_;
    std::int64_t frames_ = 0;
};

} // namespace

NodeTypeInfo bvhWriterNodeType()
{
    NodeTypeInfo t;
    t.typeName = "body.bvh_writer";
    t.displayName = "BVH Writer";
    t.category = "Body";
    t.description = "Records the pose as a BVH file (17 joints, rest offsets from the body, ZYX degrees, metres), "
                    "complete when the run ends.";
    t.inputs = {port("pose", typeId<Pose>(), "The pose to record, world metres."),
                port("body", typeId<body::BodyDimensions>(), "Body the pose was made with (the BVH's offsets).")};
    t.outputs = {port("frames", typeId<Scalar>(), "Frames handed to the writer in this take.")};
    ParamSpec file;
    file.name = "file";
    file.type = ParamType::String;
    file.isFilePath = true;
    file.defaultValue = QString();
    file.description = "BVH file to write (relative paths: the graph file's folder). Written as FILE.part, renamed "
                       "when the run ends.";
    ParamSpec enabled;
    enabled.name = "enabled";
    enabled.type = ParamType::Bool;
    enabled.defaultValue = true;
    enabled.description = "Record; off passes frames by.";
    t.params = {file, enabled};
    t.create = factory<BvhWriterNode>();
    return t;
}

} // namespace kg::nodes
