#include "capture_check.h"

#include <cmath>

namespace kg::capture {

namespace {

using mocap::BodyJoint;

struct Measured {
    const char* what;        // for the message: "the left upper arm"
    double metres;
    BodyJoint from, to;      // the mocap joints it is the distance of
};

bool finite(const Vec3& v) { return v.allFinite(); }

} // namespace

QString virtualCaptureProblem(const VirtualCapture& c, const mocap::MotionClip& clip, const mocap::RigBinding& binding)
{
    const body::BodyDimensions& d = c.dims;
    auto jointName = [&](BodyJoint j) {
        const int i = binding.index(j);
        return i >= 0 && i < int(clip.joints.size()) ? clip.joints[size_t(i)].name : QStringLiteral("?");
    };
    const Measured measured[] = {
        {"the left upper arm", d.upperArm[0], BodyJoint::LeftShoulder, BodyJoint::LeftElbow},
        {"the right upper arm", d.upperArm[1], BodyJoint::RightShoulder, BodyJoint::RightElbow},
        {"the left forearm", d.forearm[0], BodyJoint::LeftElbow, BodyJoint::LeftWrist},
        {"the right forearm", d.forearm[1], BodyJoint::RightElbow, BodyJoint::RightWrist},
        {"the left thigh", d.thigh[0], BodyJoint::LeftHip, BodyJoint::LeftKnee},
        {"the right thigh", d.thigh[1], BodyJoint::RightHip, BodyJoint::RightKnee},
        {"the left shank", d.shank[0], BodyJoint::LeftKnee, BodyJoint::LeftAnkle},
        {"the right shank", d.shank[1], BodyJoint::RightKnee, BodyJoint::RightAnkle},
        {"half the shoulder width", d.leftShoulder_cs.x(), BodyJoint::LeftShoulder, BodyJoint::RightShoulder},
        {"half the hip width", d.leftHip_ps.x(), BodyJoint::LeftHip, BodyJoint::RightHip},
    };
    for (const Measured& m : measured)
        if (!(m.metres >= kMinSegmentM) || !std::isfinite(m.metres))
            return QStringLiteral("%1: %2 is %3 m in the take (median distance of mocap joints '%4' and '%5'; rig %6): "
                                  "not a body (at least %7 m)")
                .arg(clip.sourceFile, QLatin1String(m.what), QString::number(m.metres, 'g', 4), jointName(m.from),
                     jointName(m.to), c.rig, QString::number(kMinSegmentM));
    if (!finite(d.chest_ps) || !finite(d.head_cs) || !std::isfinite(d.grip[1]) || !std::isfinite(d.ankleHeight)
        || !finite(d.stanceOffset[0]) || !finite(d.stanceOffset[1]))
        return QStringLiteral("%1: the body dimensions from the mocap are not finite (chest, head, grip, ankle or "
                              "stance; rig %2)").arg(clip.sourceFile, c.rig);
    for (double swivel : d.calibrationSwivel)
        if (!std::isfinite(swivel))
            return QStringLiteral("%1: the calibration swivel at mocap frame %2 is not finite (rig %3)")
                .arg(clip.sourceFile).arg(c.firstFrame + c.calibrationFrame).arg(c.rig);
    if (const QString problem = take::takeProblem(c.take); !problem.isEmpty())
        return QStringLiteral("%1: the virtual take from it: %2 (mocap frame numbers start at %3)")
            .arg(clip.sourceFile, problem).arg(c.firstFrame);
    return {};
}

} // namespace kg::capture
