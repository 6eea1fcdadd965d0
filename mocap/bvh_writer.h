// BVH writer, in the layout Blender's importer (and most others) accept:
//
//   HIERARCHY
//   ROOT Hips
//   {
//   <TAB>OFFSET x y z
//   <TAB>CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
//   <TAB>JOINT ...            (children indented one more tab)
//   <TAB>End Site
//   <TAB>{
//   <TAB><TAB>OFFSET x y z
//   <TAB>}
//   }
//   MOTION
//   Frames: N
//   Frame Time: T
//   one line per frame, values separated by single spaces
//
// Every brace on its own line, OFFSET before CHANNELS, LF line ends. Position
// channels hold the joint's whole local translation, the convention Blender's
// importer reads (motion_clip.h): a root with positions is written with OFFSET 0 0 0
// and its full position in the channels; a non-root joint keeps its OFFSET (the rest
// pose) and its channels replace it. Channels: a
// root gets 6 (X/Y/Z position, then three rotations), every other joint three
// rotations, plus the three positions if it had any position channel (dropping
// them would lose motion). Rotation order: the joint's own when it had three
// distinct rotation channels under the BVH convention, otherwise Z Y X (the same
// matrix as Acclaim's "rx ry rz", cgspeed's choice). Values are copied when the
// joint already has exactly the written channels and no ASF axis; otherwise each
// frame's local transform is recomputed (motion_clip.h) and decomposed, choosing the
// Euler solution nearest the previous frame so curves do not jump. Numbers are
// written in the shortest fixed-point form that reads back to the same double.
// Angles in degrees.
//
// Units: offsets and positions are written in the clip's file units, or rescaled
// to options.metresPerUnit when that is > 0 (e.g. 0.01 writes centimetres). A
// reader must be told the unit again (BVH stores none).
//
// Joint names are written as they are; a name that would not read back (empty,
// holding a brace or a line break) is refused. End sites keep their position but
// not their generated name. Thread: no shared state; any thread.
#pragma once

#include "motion_clip.h"

#include <QByteArray>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace kg::mocap {

struct BvhWriteOptions {
    double metresPerUnit = 0.0;   // > 0: write in this unit; 0: the clip's file units
};

// The same text in pieces, for writers that stream frames (a recorder that does not
// hold the whole take): begin() checks and plans the clip's hierarchy (its values
// are not read), appendHierarchy() writes "HIERARCHY" to the hierarchy's last "}",
// appendFrames() one motion line per frame of a clip with the joints begin() saw,
// keeping each joint's Euler continuity from call to call. The caller writes
// "MOTION", "Frames:" and "Frame Time:" between the two. Not thread-safe: one
// encoder per stream.
class BvhEncoder {
public:
    bool begin(const MotionClip& clip, QString* error, const BvhWriteOptions& options = {});
    void appendHierarchy(QByteArray& out) const;
    // Frames [first, last) of `clip`; its joints must be those begin() saw.
    void appendFrames(const MotionClip& clip, int first, int last, QByteArray& out);

private:
    struct Written {
        bool positions = false;             // writes X/Y/Z position first
        std::array<int, 3> order{2, 1, 0};  // rotation axes as written
        bool copy = false;                  // source channels equal the written ones
    };
    std::vector<Joint> joints_;
    std::vector<Written> written_;
    std::vector<std::vector<int>> children_;
    std::vector<int> writeOrder_;           // joints with channels, in file order
    std::vector<std::array<double, 3>> previous_;
    double scale_ = 1.0;
};

// A number as the writer prints it: the shortest fixed-point text that reads back
// to the same double.
void appendBvhNumber(QByteArray& out, double value);

// The file's bytes; nullopt with *error if the clip cannot be written (inconsistent
// clip, unwritable name, no joints).
std::optional<QByteArray> bvhText(const MotionClip& clip, QString* error, const BvhWriteOptions& options = {});
// Writes atomically (QSaveFile); *error names the file on failure.
bool writeBvhFile(const MotionClip& clip, const QString& path, QString* error, const BvhWriteOptions& options = {});

} // namespace kg::mocap
