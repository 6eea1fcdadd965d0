#include "virtual_capture.h"

#include "body/body_bounds.h"

#include "body/euler.h"

#include "capture_check.h"
#include "segment_frames.h"

#include "body/swivel.h"
#include "body/two_bone_ik.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kg::capture {

namespace {

using body::Joint;
using body::idx;
using mocap::BodyJoint;

constexpr double kDeg = 180.0 / std::numbers::pi;

struct JointTracker {
    const char* name;
    BodyJoint joint;
};
constexpr JointTracker kJointTrackers[] = {
    {"left_elbow", BodyJoint::LeftElbow},       {"right_elbow", BodyJoint::RightElbow},
    {"left_knee", BodyJoint::LeftKnee},         {"right_knee", BodyJoint::RightKnee},
    {"left_wrist", BodyJoint::LeftWrist},       {"right_wrist", BodyJoint::RightWrist},
    {"left_ankle", BodyJoint::LeftAnkle},       {"right_ankle", BodyJoint::RightAnkle},
    {"left_shoulder", BodyJoint::LeftShoulder}, {"right_shoulder", BodyJoint::RightShoulder},
    {"left_hip", BodyJoint::LeftHip},           {"right_hip", BodyJoint::RightHip},
};

// A sensor on the shoe of side s (0 left): virtual_capture.h.
Transform shoeSensorPose(const mocap::BodyPose& b, int s, const Vec3& mountLeft)
{
    const Vec3 ankle = b.position(s == 0 ? BodyJoint::LeftAnkle : BodyJoint::RightAnkle);
    const Vec3 toe = b.position(s == 0 ? BodyJoint::LeftToe : BodyJoint::RightToe);
    Vec3 z = toe - ankle;
    z = z.norm() > 1e-6 ? z.normalized() : Vec3::UnitZ();
    Vec3 y = Vec3::UnitY() - Vec3::UnitY().dot(z) * z;
    y = y.norm() > 1e-6 ? y.normalized() : Vec3::UnitX().cross(z).normalized();
    Eigen::Matrix3d m;
    m.col(0) = y.cross(z);
    m.col(1) = y;
    m.col(2) = z;
    const Quat q(m);
    const Vec3 mount = s == 0 ? mountLeft : Vec3(-mountLeft.x(), mountLeft.y(), mountLeft.z());
    return Transform{ankle + q * mount, q.normalized()};
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(mid), v.end());
    const double hi = v[mid];
    if (v.size() % 2 == 1)
        return hi;
    const double lo = *std::max_element(v.begin(), v.begin() + std::ptrdiff_t(mid));
    return 0.5 * (lo + hi);
}

Vec3 medianVec(const std::vector<Vec3>& v)
{
    Vec3 m;
    for (int a = 0; a < 3; ++a) {
        std::vector<double> c;
        c.reserve(v.size());
        for (const Vec3& p : v)
            c.push_back(p[a]);
        m[a] = median(std::move(c));
    }
    return m;
}

Transform waistFrame(const mocap::BodyPose& b)
{
    const Vec3 lh = b.position(BodyJoint::LeftHip), rh = b.position(BodyJoint::RightHip);
    const Vec3 pelvis = b.position(BodyJoint::Pelvis);
    Vec3 up0 = b.position(BodyJoint::SpineLow) - pelvis;
    if (up0.norm() < 0.05)
        up0 = b.position(BodyJoint::Chest) - pelvis;
    return segmentFrame(0.5 * (lh + rh), lh - rh, up0);
}

Transform chestFrame(const mocap::BodyPose& b)
{
    const Vec3 ls = b.position(BodyJoint::LeftShoulder), rs = b.position(BodyJoint::RightShoulder);
    const Vec3 origin = 0.5 * (ls + rs);
    return segmentFrame(origin, ls - rs, b.position(BodyJoint::Head) - origin);
}


struct LimbMap {
    body::Limb limb;
    BodyJoint root, mid, end;
};
constexpr LimbMap kLimbs[] = {
    {body::Limb::LeftArm, BodyJoint::LeftShoulder, BodyJoint::LeftElbow, BodyJoint::LeftWrist},
    {body::Limb::RightArm, BodyJoint::RightShoulder, BodyJoint::RightElbow, BodyJoint::RightWrist},
    {body::Limb::LeftLeg, BodyJoint::LeftHip, BodyJoint::LeftKnee, BodyJoint::LeftAnkle},
    {body::Limb::RightLeg, BodyJoint::RightHip, BodyJoint::RightKnee, BodyJoint::RightAnkle},
};

Pose truthPose(const mocap::BodyPose& b, const Transform& waist, const Transform& chest, const Transform& tool,
               double toolLength)
{
    Pose pose;
    body::setTrunkPose(pose, waist, chest, b.position(BodyJoint::Head), tool, toolLength);
    for (const LimbMap& l : kLimbs)
        body::setLimbPose(pose, l.limb, body::isArm(l.limb) ? chest : waist, b.position(l.root), b.position(l.mid),
                          b.position(l.end));
    return pose;
}

} // namespace

const QStringList& virtualTrackerNames()
{
    static const QStringList names = [] {
        QStringList n{"shoulder", "waist", "tool"};
        for (const JointTracker& t : kJointTrackers)
            n << QLatin1String(t.name);
        return n;
    }();
    return names;
}

namespace {

// Why `options` cannot be used on `clip` (frames [first, last]), or empty.
QString optionsProblem(const mocap::MotionClip& clip, const VirtualOptions& options, int first, int last)
{
    const int clipFrames = clip.frameCount();
    if (first < 0 || first >= clipFrames || last < first || last >= clipFrames)
        return QStringLiteral("frames %1..%2 are not inside the clip's frames 0..%3")
            .arg(first).arg(options.lastFrame).arg(clipFrames - 1);
    if (!(options.twoHandedThreshold > 0))
        return QStringLiteral("two-handed threshold %1 m is not positive").arg(options.twoHandedThreshold);
    if (!(options.gripLeft > 0) || !(options.toolLength > 0))
        return QStringLiteral("grip and tool length must be positive");
    if (options.calibrationFrame >= 0 && (options.calibrationFrame < first || options.calibrationFrame > last))
        return QStringLiteral("calibration frame %1 is outside the frames %2..%3")
            .arg(options.calibrationFrame).arg(first).arg(last);
    if (!(clip.frameTime > 0))
        return QStringLiteral("frame time %1 s is not positive").arg(clip.frameTime);
    return {};
}

// The body's segments per frame: the waist and chest frames of every pose.
struct Segments {
    std::vector<Transform> waist, chest;
};

// The body dimensions as medians over the frames (c.dims, the two-handed frames,
// the lowest toe); fills `seg`.
void measureDimensions(const std::vector<mocap::BodyPose>& body, const VirtualOptions& options, VirtualCapture& c,
                       Segments& seg)
{
    const int n = int(body.size());
    body::BodyDimensions& d = c.dims;
    std::vector<double> upper[2], lower[2], thigh[2], shank[2], shoulderHalf, hipHalf, wristDist, ankleY;
    std::vector<Vec3> head_cs, chest_ps;
    seg.waist.resize(size_t(n));
    seg.chest.resize(size_t(n));
    c.twoHanded.assign(size_t(n), false);
    double lowestToe = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
        const mocap::BodyPose& b = body[size_t(i)];
        auto dist = [&](BodyJoint a, BodyJoint z) { return (b.position(a) - b.position(z)).norm(); };
        for (int s = 0; s < 2; ++s) {
            const LimbMap& arm = kLimbs[s];
            const LimbMap& leg = kLimbs[2 + s];
            upper[s].push_back(dist(arm.root, arm.mid));
            lower[s].push_back(dist(arm.mid, arm.end));
            thigh[s].push_back(dist(leg.root, leg.mid));
            shank[s].push_back(dist(leg.mid, leg.end));
        }
        shoulderHalf.push_back(0.5 * dist(BodyJoint::LeftShoulder, BodyJoint::RightShoulder));
        hipHalf.push_back(0.5 * dist(BodyJoint::LeftHip, BodyJoint::RightHip));
        seg.waist[size_t(i)] = waistFrame(b);
        seg.chest[size_t(i)] = chestFrame(b);
        head_cs.push_back(seg.chest[size_t(i)].inverse().apply(b.position(BodyJoint::Head)));
        chest_ps.push_back(seg.waist[size_t(i)].inverse().apply(seg.chest[size_t(i)].position));
        const double wd = dist(BodyJoint::LeftWrist, BodyJoint::RightWrist);
        wristDist.push_back(wd);
        if (wd < options.twoHandedThreshold) {
            c.twoHanded[size_t(i)] = true;
            ++c.twoHandedCount;
        }
        lowestToe = std::min({lowestToe, b.position(BodyJoint::LeftToe).y(), b.position(BodyJoint::RightToe).y()});
        ankleY.push_back(std::min(b.position(BodyJoint::LeftAnkle).y(), b.position(BodyJoint::RightAnkle).y()));
    }
    for (int s = 0; s < 2; ++s) {
        d.upperArm[size_t(s)] = median(upper[s]);
        d.forearm[size_t(s)] = median(lower[s]);
        d.thigh[size_t(s)] = median(thigh[s]);
        d.shank[size_t(s)] = median(shank[s]);
    }
    d.leftShoulder_cs = Vec3(median(shoulderHalf), 0, 0);
    d.leftHip_ps = Vec3(median(hipHalf), 0, 0);
    d.head_cs = medianVec(head_cs);
    d.chest_ps = medianVec(chest_ps);
    std::vector<double> held;
    for (int i = 0; i < n; ++i)
        if (c.twoHanded[size_t(i)])
            held.push_back(wristDist[size_t(i)]);
    d.grip = {options.gripLeft, options.gripLeft + median(held.empty() ? wristDist : held)};
    d.toolLength = options.toolLength;
    c.lowestToeY = lowestToe;
    d.ankleHeight = std::max(median(ankleY), 1e-3);   // BodyDimensions needs a positive height
}

// The take of virtual trackers and the true pose of every frame, from the measured
// dimensions (c.dims) and segments.
void recordTrackers(const std::vector<mocap::BodyPose>& body, const mocap::MotionClip& clip, const VirtualOptions& options,
                    const Segments& seg, int first, int last, VirtualCapture& c)
{
    const int n = int(body.size());
    const body::BodyDimensions& d = c.dims;
    take::Take& t = c.take;
    t.rate = 1.0 / clip.frameTime;
    t.source = QStringLiteral("virtual trackers from %1 (rig %2, clip frames %3..%4)")
                   .arg(clip.sourceFile, c.rig).arg(first).arg(last);
    for (const QString& name : virtualTrackerNames())
        t.addTracker(name);
    if (options.shoeSensor)
        for (const char* name : {"left_shoe", "right_shoe"})
            t.addTracker(QLatin1String(name));
    c.truth.resize(size_t(n));
    const Transform shoulderOffsetInv = d.shoulderTrackerToChest.inverse();
    const Transform waistOffsetInv = d.waistTrackerToWaist.inverse();
    for (int i = 0; i < n; ++i) {
        const mocap::BodyPose& b = body[size_t(i)];
        const double time = i * clip.frameTime;
        const Transform& chest = seg.chest[size_t(i)];
        const Transform& waist = seg.waist[size_t(i)];
        const Transform tool = toolFrame(b.position(BodyJoint::LeftWrist), b.position(BodyJoint::RightWrist), d.grip[0],
                                         chest.rotation * Vec3::UnitZ(), chest.rotation * -Vec3::UnitY());
        t.addFrame(time);
        t.samples[0].back() = take::validSample(chest * shoulderOffsetInv, time);
        t.samples[1].back() = take::validSample(waist * waistOffsetInv, time);
        t.samples[2].back() = take::validSample(tool, time);
        int col = 3;
        for (const JointTracker& jt : kJointTrackers) {
            const Transform& w = b[jt.joint];
            t.samples[size_t(col++)].back() = take::validSample(Transform{w.position, w.rotation.normalized()}, time);
        }
        if (options.shoeSensor)
            for (int s = 0; s < 2; ++s)
                t.samples[size_t(col++)].back() = take::validSample(shoeSensorPose(b, s, *options.shoeSensor), time);
        c.truth[size_t(i)] = truthPose(b, waist, chest, tool, d.toolLength);
    }
}

// The calibration frame (the option's, else the first two-handed frame), its swivels
// and the stance, as body.foot_lock reconstructs it: the offset of each true ankle
// from the point below the model's hip, in the waist's heading frame.
void measureCalibration(const std::vector<mocap::BodyPose>& body, const VirtualOptions& options, const Segments& seg,
                        int first, VirtualCapture& c)
{
    body::BodyDimensions& d = c.dims;
    if (options.calibrationFrame >= 0) {
        c.calibrationFrame = options.calibrationFrame - first;
    } else {
        const auto it = std::find(c.twoHanded.begin(), c.twoHanded.end(), true);
        c.calibrationFrame = it == c.twoHanded.end() ? 0 : int(it - c.twoHanded.begin());
    }
    for (int l = 0; l < body::kLimbCount; ++l)
        d.calibrationSwivel[size_t(l)] = body::swivelAngle(c.truth[size_t(c.calibrationFrame)], body::Limb(l)) * kDeg;
    const mocap::BodyPose& b = body[size_t(c.calibrationFrame)];
    const Transform& waist = seg.waist[size_t(c.calibrationFrame)];
    const Quat heading(Eigen::AngleAxisd(body::eulerYXZFromQuat(waist.rotation).ry, Vec3::UnitY()));
    for (int s = 0; s < 2; ++s) {
        const Vec3 hip = waist.apply(d.limbRoot_ls(s == 0 ? body::Limb::LeftLeg : body::Limb::RightLeg));
        const Vec3 below(hip.x(), d.ankleHeight, hip.z());
        const Vec3 ankle = b.position(s == 0 ? BodyJoint::LeftAnkle : BodyJoint::RightAnkle);
        d.stanceOffset[size_t(s)] = heading.conjugate() * (ankle - below);
    }
}

} // namespace

bool makeVirtualCapture(const mocap::MotionClip& clip, const mocap::RigBinding& binding,
                        const VirtualOptions& options, VirtualCapture* out, QString* error)
{
    auto fail = [&](const QString& why) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(clip.sourceFile, why);
        return false;
    };
    const int clipFrames = clip.frameCount();
    if (clipFrames == 0)
        return fail(QStringLiteral("the clip has no frames"));
    const int first = options.firstFrame;
    const int last = options.lastFrame < 0 ? clipFrames - 1 : options.lastFrame;
    if (const QString problem = optionsProblem(clip, options, first, last); !problem.isEmpty())
        return fail(problem);

    const int n = last - first + 1;
    std::vector<mocap::BodyPose> body(static_cast<size_t>(n));
    std::vector<Transform> world;
    for (int i = 0; i < n; ++i) {
        clip.worldTransforms(clip.frame(first + i), world);
        body[size_t(i)] = mocap::bodyPoseFrom(world, binding);
    }

    VirtualCapture c;
    c.rig = binding.mapping.rig;
    c.firstFrame = first;
    c.frameTime = clip.frameTime;
    Segments seg;
    measureDimensions(body, options, c, seg);   // first: the tool and the trackers depend on them
    recordTrackers(body, clip, options, seg, first, last, c);
    measureCalibration(body, options, seg, first, c);

    // Blame the cause: a limb shorter than 1 cm names its mocap joints
    // (capture_check.h); then every dimension within body/body_bounds.h.
    if (const QString problem = virtualCaptureProblem(c, clip, binding); !problem.isEmpty()) {
        if (error)
            *error = problem;
        return false;
    }
    if (QString bounds; !body::checkBodyBounds(c.dims, &bounds))
        return fail(QStringLiteral("body dimensions measured from the skeleton: %1").arg(bounds));
    *out = std::move(c);
    return true;
}

} // namespace kg::capture
