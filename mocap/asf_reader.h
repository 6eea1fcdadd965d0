// Acclaim ASF skeleton reader (the CMU mocap skeletons) and its MotionClip form.
//
// Sections: :version, :name, :units (mass, length, angle deg|rad), :documentation
// (skipped), :root (order, axis, position, orientation), :bonedata (begin/end blocks:
// id, name, direction, length, axis with its order, dof, limits, bodymass/cofmass
// ignored), :hierarchy (begin, "parent child child ...", end). '#' starts a
// comment; '(' ')' ',' are whitespace. Keywords are not case-sensitive; bone names
// are kept as written. Other ':' sections are skipped with a note.
//
// Geometry and units. `direction` is a unit vector in the world frame of the rest
// pose and `length` is in file units: the bone vector is direction * length. A bone
// starts where its parent ends (the root's children start at the root). The
// Acclaim spec's :units length is the number of file units per inch ("2.54 - data in
// cm, local units in inches"), so metres per unit = 0.0254 / length; CMU writes
// `length 0.45`: 1 unit = 1/0.45 inch = 0.05644 m. Angles are stored in DEGREES here
// (radian files are converted). y is up.
//
// Rotations. A bone's `axis a b c ORDER` defines its local frame C, composed about
// the fixed axes in the order given ("XYZ": C = Rz(c) Ry(b) Rx(a)); the motion
// rotation M composes the AMC values about the fixed axes in the bone's dof order
// (dof rx ry rz: M = Rz Ry Rx). The bone's rotation relative to its parent is
// C * M * C^-1. The root's `order` gives both the AMC value order and the fixed-axis
// order of its rotation; its `orientation` (in its `axis` order) is a constant
// rotation applied before the motion, its `position` a constant offset.
//
// Bounds (io/input_bounds.h), each refused with FILE:LINE, the bone and the value as
// written: a bone's length > 0 and <= 1e5 file units, its direction of length > 0
// (not 0 0 0) with coordinates |x| <= 1e5; root position |x| <= 1e5 file units;
// axis and root orientation |a| <= 1e5 (degrees, or radians as :units says);
// :units length 1e-4 .. 1e4; inf and nan are not numbers (limits may say inf).
//
// Failure: nullopt and *error "FILE:LINE: what was expected, what was found"
// (tokens and names quoted at most 80 characters long).
// Thread: no shared state; any thread.
#pragma once

#include "motion_clip.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <utility>
#include <vector>

namespace kg::mocap {

struct AsfBone {
    int id = 0;
    QString name;
    Vec3 direction = Vec3::Zero();      // world frame, rest pose (unit vector)
    double length = 0.0;                // file units
    Vec3 axisDegrees = Vec3::Zero();    // the `axis` angles about x, y, z
    std::array<int, 3> axisOrder{0, 1, 2};   // order of composition, e.g. XYZ = {0,1,2}
    std::vector<Channel> dof;           // in the order the AMC lists the values
    std::vector<std::pair<double, double>> limits;   // one (min, max) per dof; degrees for rotations; may be +-inf
    int parent = -1;                    // index into AsfSkeleton::bones; -1 = the root
    std::vector<int> children;          // in :hierarchy order
    int line = 0;                       // line of its `begin`, for messages

    Vec3 vector() const { return direction * length; }
    Quat axisRotation() const;          // C
};

struct AsfSkeleton {
    QString sourceFile;
    QString name;                       // :name
    double massUnit = 1.0;
    double lengthUnit = 1.0;            // file units per inch (:units length)
    bool anglesInDegrees = true;        // :units angle; the values below are degrees either way
    std::vector<Channel> rootOrder;     // AMC root value order, e.g. TX TY TZ RX RY RZ
    std::array<int, 3> rootAxisOrder{0, 1, 2};
    Vec3 rootPosition = Vec3::Zero();   // file units
    Vec3 rootOrientationDegrees = Vec3::Zero();
    std::vector<AsfBone> bones;         // in file order
    std::vector<int> rootChildren;      // in :hierarchy order
    QStringList notes;

    double metresPerUnit() const { return 0.0254 / lengthUnit; }
    int boneIndex(const QString& name) const;   // -1 if absent
};

std::optional<AsfSkeleton> readAsfFile(const QString& path, QString* error);
std::optional<AsfSkeleton> readAsfText(const QByteArray& text, const QString& fileName, QString* error);

// The skeleton as a MotionClip without frames (add them with the AMC reader).
// Joints: "root" first, then the bones depth-first in :hierarchy order, each joint
// at its bone's START (so the elbow is the joint of the radius bone), with the
// bone's dof as channels and C as its axis; each leaf bone gets an end site
// "<bone>_end" at its tip. Offsets are the parent bone's vector; the root's offset is
// the root position. Convention ExtrinsicAsListed; metresPerUnit from :units;
// frameTime 1/120 s (CMU's capture rate; the AMC does not store one).
MotionClip clipFromAsf(const AsfSkeleton& skeleton);

} // namespace kg::mocap
