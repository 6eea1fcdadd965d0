#include "swivel_features.h"

#include "euler.h"
#include "swivel.h"

#include <cmath>
#include <numbers>

namespace kg::body {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kStepSpeed = 0.25, kFollowTime = 0.1, kArmOut = 0.3;

double yawOf(const Quat& q) { return eulerYXZFromQuat(q).ry; }

// Signed angle from a to b about +y (both horizontal), radians.
double turnAboutUp(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).y(), a.dot(b)); }

double asinClamped(double v) { return std::asin(std::clamp(v, -1.0, 1.0)); }

// A cue relative to its first defined value; holds the last value where undefined.
struct CueSlot {
    double& zero;
    double& last;
    bool& set;
    // radius: the limb's swivel radius this frame; absoluteZero: the body's
    // calibration swivel (degrees), the zero when the limb is too straight to
    // calibrate on (kMinCalibrationRadius).
    double update(bool defined, double phiRad, double radius, double absoluteZero)
    {
        if (!defined)
            return last;
        if (!set) {
            zero = radius >= kMinCalibrationRadius ? phiRad * kDeg : absoluteZero;
            set = true;
        }
        last = std::remainder(phiRad * kDeg - zero, 360.0);
        return last;
    }
};

} // namespace

Vec3 horizontalUnit(const Vec3& v, const Vec3& fallback)
{
    const Vec3 h(v.x(), 0.0, v.z());
    const double n = h.norm();
    return n > 1e-9 ? Vec3(h / n) : fallback;
}

Vec3 followFootHeading(const Vec3& heading, const Vec3& toward, double ankleStep, double dt, double stepSpeed,
                       double followTime)
{
    if (!(dt > 0) || ankleStep / dt <= stepSpeed)
        return heading;
    const double k = followTime > 0 ? 1.0 - std::exp(-dt / followTime) : 1.0;
    return horizontalUnit(heading + k * (toward - heading), toward);
}

const char* swivelFeatureName(bool arm, int k)
{
    static const char* const kArm[kSwivelFeatureCount] = {
        "cue_hanging", "cue_hanging_abs", "hand_x",    "hand_y",      "hand_z",     "tool_x",
        "tool_y",      "tool_z",          "chest_yaw", "chest_pitch", "chest_roll", "waist_height"};
    static const char* const kLeg[kSwivelFeatureCount] = {
        "cue_foot", "cue_pelvis",    "cue_foot_abs", "cue_pelvis_abs", "ankle_x",      "ankle_y",
        "ankle_z",  "pelvis_height", "foot_yaw",     "chest_yaw",      "pelvis_pitch", "pelvis_roll"};
    return k >= 0 && k < kSwivelFeatureCount ? (arm ? kArm : kLeg)[k] : "";
}

void SwivelFeatureExtractor::compute(const SwivelInputs& in, const BodyDimensions& body,
                                     std::array<SwivelFeatures, kLimbCount>* out)
{
    const bool first = !calibrated_;
    const Vec3 up = Vec3::UnitY();
    const Vec3 pelvisForward = horizontalUnit(in.waist.rotation * Vec3::UnitZ(), Vec3::UnitZ());
    const double waistYaw = yawOf(in.waist.rotation);
    const Quat headingFrame(Eigen::AngleAxisd(waistYaw, up));
    const double chestYawRel = std::remainder(yawOf(in.chest.rotation) - waistYaw, 2 * std::numbers::pi);
    if (first) {
        cueSet_.fill(false);
        pelvisSet_.fill(false);
        cueLast_.fill(0.0);
        pelvisLast_.fill(0.0);
        absLast_.fill(0.0);
        pelvisAbsLast_.fill(0.0);
    }
    if (first)
        heightZero_ = in.waist.position.y();

    // Feet's forward axes.
    std::array<Vec3, 2> footForward;
    for (int s = 0; s < 2; ++s) {
        const Vec3& ankle = in.end[size_t(2 + s)];
        heading_[size_t(s)] = first ? pelvisForward
                                    : followFootHeading(heading_[size_t(s)], pelvisForward, (ankle - lastAnkle_[size_t(s)]).norm(),
                                                        in.dt, kStepSpeed, kFollowTime);
        lastAnkle_[size_t(s)] = ankle;
        footForward[size_t(s)] = in.footFrames ? Vec3(in.foot[size_t(s)].rotation * Vec3::UnitZ()) : heading_[size_t(s)];
    }

    for (int l = 0; l < kLimbCount; ++l) {
        const Limb limb = Limb(l);
        const bool arm = isArm(limb);
        const int side = int(sideOf(limb));
        const double outward = side == 0 ? 1.0 : -1.0;
        const Transform& seg = arm ? in.chest : in.waist;
        const Vec3& root = in.root[size_t(l)];
        const Vec3& end = in.end[size_t(l)];
        const double length = std::max(1e-6, body.upperLength(limb) + body.lowerLength(limb));
        const double radius = limbRadius(body.upperLength(limb), body.lowerLength(limb), (end - root).norm());
        const double absZero = body.calibrationSwivel[size_t(l)];
        SwivelFeatures& f = (*out)[size_t(l)];
        double phi = 0.0;
        // Absolute: phi minus the body's calibration swivel (held where undefined).
        auto absolute = [&](bool defined, double& last) {
            if (defined)
                last = std::remainder(phi * kDeg - body.calibrationSwivel[size_t(l)], 360.0);
            return last;
        };
        if (arm) {
            const Vec3 out_ws = seg.rotation * Vec3(outward, 0, 0);
            const Vec3 pole = -up + kArmOut * out_ws;
            const bool defined = poleSwivelAngle(limb, root, end, pole, seg.rotation, &phi);
            f[0] = CueSlot{cueZero_[size_t(l)], cueLast_[size_t(l)], cueSet_[size_t(l)]}.update(defined, phi, radius, absZero);
            f[1] = absolute(defined, absLast_[size_t(l)]);
            const Vec3 hand = seg.rotation.conjugate() * (end - root) / length;
            const Vec3 shaft = seg.rotation.conjugate() * (in.tool.rotation * Vec3::UnitY());
            f[2] = outward * hand.x();
            f[3] = hand.y();
            f[4] = hand.z();
            f[5] = outward * shaft.x();
            f[6] = shaft.y();
            f[7] = shaft.z();
            f[8] = outward * chestYawRel * kDeg;
            f[9] = asinClamped((seg.rotation * Vec3::UnitZ()).dot(up)) * kDeg;
            f[10] = asinClamped(out_ws.dot(up)) * kDeg;
            f[11] = in.waist.position.y() - heightZero_;
        } else {
            bool defined = poleSwivelAngle(limb, root, end, footForward[size_t(side)], seg.rotation, &phi);
            f[0] = CueSlot{cueZero_[size_t(l)], cueLast_[size_t(l)], cueSet_[size_t(l)]}.update(defined, phi, radius, absZero);
            f[2] = absolute(defined, absLast_[size_t(l)]);
            defined = poleSwivelAngle(limb, root, end, pelvisForward, seg.rotation, &phi);
            f[1] = CueSlot{pelvisZero_[size_t(side)], pelvisLast_[size_t(side)], pelvisSet_[size_t(side)]}.update(defined, phi, radius, absZero);
            f[3] = absolute(defined, pelvisAbsLast_[size_t(side)]);
            const Vec3 ankle = headingFrame.conjugate() * (end - root) / length;
            f[4] = outward * ankle.x();
            f[5] = ankle.y();
            f[6] = ankle.z();
            f[7] = in.waist.position.y() - heightZero_;
            f[8] = outward * turnAboutUp(pelvisForward, horizontalUnit(footForward[size_t(side)], pelvisForward)) * kDeg;
            f[9] = outward * chestYawRel * kDeg;
            f[10] = asinClamped((seg.rotation * Vec3::UnitZ()).dot(up)) * kDeg;
            f[11] = asinClamped((seg.rotation * Vec3(outward, 0, 0)).dot(up)) * kDeg;
        }
    }
    calibrated_ = true;
}

} // namespace kg::body
