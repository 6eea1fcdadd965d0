#include "keyframe_motions.h"

#include "curves.h"

#include <algorithm>
#include <cmath>

namespace kg::synthetic {

namespace {

constexpr double kDeg = M_PI / 180.0;

Quat ry(double deg) { return Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitY())); }
Quat rx(double deg) { return Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitX())); }

double mix(double a, double b, double s) { return a + (b - a) * s; }

// Knee swivel while the pelvis turns over planted feet: the knees follow the feet
// more than the pelvis (60 % of the turn shows as swivel, inward on the side turned
// towards). Left turn (+yaw): the left knee inward (negative), the right outward.
constexpr double kKneeFollow = 0.6;

} // namespace

KeyPose lerp(const KeyPose& a, const KeyPose& b, double s)
{
    KeyPose k;
    k.waistDrop = mix(a.waistDrop, b.waistDrop, s);
    k.waistShiftZ = mix(a.waistShiftZ, b.waistShiftZ, s);
    k.waistYaw = mix(a.waistYaw, b.waistYaw, s);
    k.waistPitch = mix(a.waistPitch, b.waistPitch, s);
    k.chestYaw = mix(a.chestYaw, b.chestYaw, s);
    k.chestPitch = mix(a.chestPitch, b.chestPitch, s);
    k.grip_cs = a.grip_cs + (b.grip_cs - a.grip_cs) * s;
    k.toolYaw = mix(a.toolYaw, b.toolYaw, s);
    k.toolElevation = mix(a.toolElevation, b.toolElevation, s);
    for (size_t i = 0; i < k.swivel.size(); ++i)
        k.swivel[i] = mix(a.swivel[i], b.swivel[i], s);
    return k;
}

KeyPose chudanKey()
{
    // Grip in front of the abdomen, the blade rising 35 deg towards the opponent's
    // throat, elbows relaxed slightly outward, knees over the feet.
    KeyPose k;
    k.chestPitch = 5.0;
    k.grip_cs = Vec3(0.0, -0.26, 0.30);
    k.toolElevation = 35.0;
    k.swivel = {20.0, 20.0, 5.0, 5.0};
    return k;
}

KeyPose jodanKey()
{
    // Grip in front of and above the forehead, the blade pointing up and back at
    // 45 deg, elbows opened.
    KeyPose k = chudanKey();
    k.chestPitch = 0.0;
    k.grip_cs = Vec3(0.0, 0.40, 0.22);
    k.toolElevation = 135.0;
    k.swivel[0] = k.swivel[1] = 55.0;
    return k;
}

KeyPose wakiKey(bool left)
{
    // The grip drawn to the flank, the blade pointing back and down past the hip,
    // pelvis and shoulders turned the same way (the shoulders 65 deg in all). The
    // right hand sits forward on the grip, so the left-side guard keeps the hands
    // nearer the midline for the right arm to reach.
    KeyPose k = chudanKey();
    const double s = left ? 1.0 : -1.0;
    k.waistDrop = 0.02;
    k.waistYaw = 20.0 * s;
    k.chestYaw = 45.0 * s;
    k.chestPitch = 8.0;
    k.grip_cs = left ? Vec3(0.06, -0.30, 0.20) : Vec3(-0.10, -0.30, 0.22);
    k.toolYaw = 160.0 * s;
    k.toolElevation = -20.0;
    const double trailing = 35.0, leading = 15.0;   // the arm on the far side opens more
    k.swivel[0] = left ? leading : trailing;
    k.swivel[1] = left ? trailing : leading;
    k.swivel[2] = 5.0 - kKneeFollow * k.waistYaw;
    k.swivel[3] = 5.0 + kKneeFollow * k.waistYaw;
    return k;
}

KeyPose squatKey()
{
    // Hips 0.30 m down and back, pelvis leaning forward, chest kept more upright,
    // the sword held in chudan, knees opening outward.
    KeyPose k = chudanKey();
    k.waistDrop = 0.30;
    k.waistShiftZ = -0.06;
    k.waistPitch = 20.0;
    k.chestPitch = -5.0;
    k.swivel[2] = k.swivel[3] = 15.0;
    return k;
}

KeyPose waistTurnKey(bool left)
{
    // Pelvis turned 60 deg over the planted feet, the upper body turning with it.
    KeyPose k = chudanKey();
    const double yaw = left ? 60.0 : -60.0;
    k.waistDrop = 0.03;
    k.waistYaw = yaw;
    k.swivel[2] = 5.0 - kKneeFollow * yaw;
    k.swivel[3] = 5.0 + kKneeFollow * yaw;
    return k;
}

Stance swordStance(const body::BodyDimensions& dims)
{
    Stance s;
    s.ankle_ws[0] = Vec3(0.10, dims.ankleHeight, -0.12);
    s.ankle_ws[1] = Vec3(-0.10, dims.ankleHeight, 0.12);
    return s;
}

double standingWaistHeight(const body::BodyDimensions& dims, const Stance& stance, double ratio)
{
    double height = 0.0;
    for (body::Limb limb : {body::Limb::LeftLeg, body::Limb::RightLeg}) {
        const Vec3 hip = dims.limbRoot_ls(limb);   // pelvis level: the waist frame is the world's
        const Vec3& ankle = stance.ankle_ws[size_t(int(body::sideOf(limb)))];
        const double reach = ratio * (dims.upperLength(limb) + dims.lowerLength(limb));
        const double horizontal = std::hypot(ankle.x() - hip.x(), ankle.z() - hip.z());
        const double vertical = std::sqrt(std::max(0.0, reach * reach - horizontal * horizontal));
        const double h = ankle.y() + vertical - hip.y();
        height = height == 0.0 ? h : std::min(height, h);
    }
    return height;
}

BodyDrive driveOf(const KeyPose& k, const body::BodyDimensions& dims, const Vec3& waistBase)
{
    BodyDrive d;
    d.waist.position = waistBase + Vec3(0.0, -k.waistDrop, k.waistShiftZ);
    d.waist.rotation = (ry(k.waistYaw) * rx(k.waistPitch)).normalized();
    d.chest = d.waist * Transform{dims.chest_ps, (ry(k.chestYaw) * rx(k.chestPitch)).normalized()};
    // Tool +y at `toolElevation` above the chest's horizontal, headed by toolYaw:
    // Rx(90 - e) takes +y to (0, sin e, cos e).
    const Quat toolRot = (d.chest.rotation * ry(k.toolYaw) * rx(90.0 - k.toolElevation)).normalized();
    const double gripMiddle = 0.5 * (dims.grip[0] + dims.grip[1]);
    d.tool.rotation = toolRot;
    d.tool.position = d.chest.apply(k.grip_cs) - toolRot * Vec3(0.0, gripMiddle, 0.0);
    d.swivelDeg = k.swivel;
    return d;
}

void KeyframeTimeline::moveTo(const QString& motion, const QString& phase, double seconds, const KeyPose& to)
{
    Step s;
    s.motion = motion;
    s.phase = phase;
    s.begin = duration();
    s.end = s.begin + seconds;
    s.from = current_;
    s.to = to;
    steps_.push_back(s);
    current_ = to;
}

void KeyframeTimeline::hold(const QString& motion, const QString& phase, double seconds)
{
    moveTo(motion, phase, seconds, current_);
}

KeyPose KeyframeTimeline::at(double t, QString* motion, QString* phase) const
{
    if (steps_.empty())
        return current_;
    // The step holding t: [begin, end), the last one also at its end.
    auto it = std::upper_bound(steps_.begin(), steps_.end(), t, [](double x, const Step& s) { return x < s.end; });
    if (it == steps_.end())
        it = steps_.end() - 1;
    if (motion)
        *motion = it->motion;
    if (phase)
        *phase = it->phase;
    const double u = (t - it->begin) / (it->end - it->begin);
    return lerp(it->from, it->to, minimumJerk(u));
}

void appendChudanJodan(KeyframeTimeline& tl, int repetitions)
{
    const QString m = QStringLiteral("chudan-jodan");
    for (int i = 0; i < repetitions; ++i) {
        tl.hold(m, "chudan", 0.5);
        tl.moveTo(m, "to_jodan", 1.0, jodanKey());
        tl.hold(m, "jodan", 0.5);
        tl.moveTo(m, "to_chudan", 1.0, chudanKey());
    }
    tl.hold(m, "chudan", 0.5);
}

void appendWaki(KeyframeTimeline& tl, bool left, int repetitions)
{
    const QString m = left ? QStringLiteral("waki-left") : QStringLiteral("waki-right");
    const QString side = left ? QStringLiteral("waki_left") : QStringLiteral("waki_right");
    for (int i = 0; i < repetitions; ++i) {
        tl.hold(m, "chudan", 0.5);
        tl.moveTo(m, "to_" + side, 1.2, wakiKey(left));
        tl.hold(m, side, 0.6);
        tl.moveTo(m, "from_" + side, 1.2, chudanKey());
    }
    tl.hold(m, "chudan", 0.5);
}

void appendSquats(KeyframeTimeline& tl, int repetitions)
{
    const QString m = QStringLiteral("squat");
    for (int i = 0; i < repetitions; ++i) {
        tl.hold(m, "standing", 0.5);
        tl.moveTo(m, "down", 1.2, squatKey());
        tl.hold(m, "squat", 0.4);
        tl.moveTo(m, "up", 1.2, chudanKey());
    }
    tl.hold(m, "standing", 0.5);
}

void appendWaistTurns(KeyframeTimeline& tl, int repetitions)
{
    const QString m = QStringLiteral("waist-turn");
    for (int i = 0; i < repetitions; ++i) {
        tl.hold(m, "front", 0.5);
        tl.moveTo(m, "to_left", 1.2, waistTurnKey(true));
        tl.hold(m, "left", 0.5);
        tl.moveTo(m, "from_left", 1.2, chudanKey());
        tl.hold(m, "front", 0.5);
        tl.moveTo(m, "to_right", 1.2, waistTurnKey(false));
        tl.hold(m, "right", 0.5);
        tl.moveTo(m, "from_right", 1.2, chudanKey());
    }
    tl.hold(m, "front", 0.5);
}

} // namespace kg::synthetic
