#include "golf_swing.h"

#include <algorithm>
#include <cmath>

namespace kg::synthetic {

namespace {

constexpr double kDeg = M_PI / 180.0;

Quat ry(double deg) { return Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitY())); }
Quat rx(double deg) { return Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitX())); }
Quat rz(double deg) { return Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitZ())); }

// Timing (seconds). Tempo 0.80 / 0.27 = 2.96 (header).
constexpr double kAddressHold = 0.6;
// Backswing 0.793 s (the club knot; the measured top comes ~7 ms later: trunk
// stagger) and downswing 0.277 s: GolfSwingShape's defaults.
constexpr double kDownswing = 0.277;    // the downswing the rates below are for
constexpr double kCreep = 0.02;         // a pause: the part of a channel's range left for it
constexpr double kCreepRate = 1.5;      // its speed entering the pause, times creep / pause
constexpr double kFollowThrough = 0.40;
constexpr double kFinishHold = 0.6;
constexpr double kReturn = 1.1;
constexpr double kEndHold = 0.4;

// Posture.
constexpr double kStanceHalfWidth = 0.22;     // ankles 0.44 m apart, about shoulder width
constexpr double kPelvisBack = -0.06;         // the pelvis sits back behind the ankles
constexpr double kLegReach = 0.95;            // address: hip-ankle distance / leg reach
constexpr double kPelvisPitch = 20.0;         // deg, hip hinge
constexpr double kChestPitch = 22.0;          // deg, chest bend over the pelvis (spine about 42 deg from vertical)
const Vec3 kHubOffset(0.02, -0.04, -0.08);     // hub from the shoulder centre at address (world)
constexpr double kHubFollow = 0.5;            // the hub moves half the pelvis's lateral shift
constexpr double kTrailReach = 0.95;          // trail shoulder -> trail hand at most, of the arm's reach
constexpr double kSoftMin = 0.02;             // m, smoothing of the binding arm's change
constexpr double kClubAtBallHeight = 0.03;    // tool tip (clubhead) above the floor at the ball

// A channel's key values and the derivatives that shape the swing.
struct Keys {
    double address, top, impact, finish;
    double topLead = 0.0;       // s: this channel's top comes this much before the club's
    double topAcc = 0.0;        // units/s^2 at its top (toward the downswing)
    double impactVel = NAN;     // units/s at impact; NAN: a monotone Catmull-Rom estimate
    double impactAcc = 0.0;
};

// Trunk (degrees; metres for the shift and drop).
constexpr Keys kPelvisYaw{0.0, -45.0, 40.0, 75.0, 0.08, 1500.0, 250.0, 0.0};
constexpr Keys kPelvisShift{0.0, -0.02, 0.06, 0.08, 0.08};
constexpr Keys kPelvisDrop{0.0, 0.01, 0.0, 0.02, 0.08};
constexpr Keys kChestTwist{3.0, -44.0, -15.0, 35.0, 0.04, 1500.0, 350.0, 0.0};
constexpr Keys kChestSideBend{15.0, 0.0, 20.0, 5.0, 0.04};
// Hands and club in the swing plane (degrees; rates in deg/s). Impact's club angle
// is solved so the clubhead meets the ball (the value here is unused).
constexpr Keys kAlpha{0.0, 140.0, -12.0, -150.0, 0.015, -2500.0, -800.0, 0.0};
constexpr Keys kGamma{0.0, 245.0, 0.0, -300.0, 0.0, -3500.0, -1800.0, 0.0};
// Lead shoulder -> lead hand as a fraction of the arm's reach (the elbow folds at
// the finish).
constexpr Keys kLeadReach{0.94, 0.94, 0.95, 0.75, 0.015};
// Absolute swivels (deg): lead arm, trail arm, lead knee, trail knee.
constexpr Keys kSwivel[body::kLimbCount] = {
    {10.0, 25.0, 10.0, 40.0, 0.015},    // left (lead) arm: the elbow opens at the top and finish
    {20.0, 10.0, 20.0, 15.0, 0.015},    // right (trail) arm: its elbow points down at the top
    {5.0, -5.0, 15.0, 20.0, 0.08},      // left (lead) knee: kicks in at the top, braces outward after
    {5.0, -20.0, 10.0, -25.0, 0.08},    // right (trail) knee: in at the top and at the finish
};

// The velocity at an inner knot: the mean of the neighbouring slopes, zero at a
// turning point, limited so neither neighbouring quintic overshoots (a quintic
// from rest to rest stays monotone while its end speed is below 2.5 times the mean).
double limitedVelocity(double wish, double p0, double t0, double p1, double t1, double p2, double t2)
{
    const double s1 = (p1 - p0) / (t1 - t0), s2 = (p2 - p1) / (t2 - t1);
    if (s1 * s2 <= 0.0)
        return 0.0;
    const double v = std::isnan(wish) ? 0.5 * (s1 + s2) : wish;
    const double bound = 2.4 * std::min(std::abs(s1), std::abs(s2));
    return std::copysign(std::min(std::abs(v), bound), s1);
}

struct SwingTimes {
    double address, takeaway, top, impact, finish, back, end;
    double pause = 0.0;     // s at the top
    double rate = 1.0;      // the downswing's rates, relative to kDownswing's
};

void addSwing(QuinticSpline& c, const Keys& k, const SwingTimes& s, double impactValue)
{
    const double tTop = s.top - k.topLead;
    c.add(s.takeaway, k.address);
    if (s.pause > 0.0) {
        const double creep = kCreep * (k.top - k.address);
        c.add(tTop - s.pause, k.top - creep, kCreepRate * creep / s.pause, 0.0);
    }
    c.add(tTop, k.top, 0.0, k.topAcc * s.rate * s.rate);
    const double v = limitedVelocity(k.impactVel * s.rate, k.top, tTop, impactValue, s.impact, k.finish, s.finish);
    c.add(s.impact, impactValue, v, k.impactAcc * s.rate * s.rate);
    c.add(s.finish, k.finish);
    c.add(s.back, k.finish);
    c.add(s.end, k.address);
}

} // namespace

Vec3 GolfSwing::inPlane(double angleDeg) const
{
    return std::cos(angleDeg * kDeg) * down_ - std::sin(angleDeg * kDeg) * target_;
}

Vec3 GolfSwing::hub(double t) const { return hub0_ + kHubFollow * pelvisShift_(t) * target_; }

Transform GolfSwing::chestAt(double t, Transform* waist) const
{
    Transform w;
    w.rotation = (ry(pelvisYaw_(t)) * rx(kPelvisPitch)).normalized();
    w.position = waistBase_ + Vec3(pelvisShift_(t), -pelvisDrop_(t), 0.0);
    if (waist)
        *waist = w;
    return w * Transform{dims_.chest_ps, (ry(chestTwist_(t)) * rx(kChestPitch) * rz(chestSideBend_(t))).normalized()};
}

namespace {

// The distance r along the ray from `origin` in unit direction u at which the
// point lies `reach` from `centre` (origin inside the sphere: one solution > 0).
double rayToSphere(const Vec3& origin, const Vec3& u, const Vec3& centre, double reach)
{
    const Vec3 rel = origin - centre;
    const double b = u.dot(rel), c = rel.squaredNorm() - reach * reach;
    return -b + std::sqrt(std::max(0.0, b * b - c));
}

// Pelvis height at address: the longer leg spans kLegReach of its reach (bisection).
double pelvisHeightAtAddress(const body::BodyDimensions& dims, const Stance& stance)
{
    const Quat pelvis = rx(kPelvisPitch);
    double lo = 0.3, hi = 1.5;
    for (int i = 0; i < 60; ++i) {
        const double y = 0.5 * (lo + hi);
        double worst = 0.0;
        for (body::Limb limb : {body::Limb::LeftLeg, body::Limb::RightLeg}) {
            const Vec3 hip = Vec3(0.0, y, kPelvisBack) + pelvis * dims.limbRoot_ls(limb);
            const double reach = dims.upperLength(limb) + dims.lowerLength(limb);
            worst = std::max(worst, (stance.ankle_ws[size_t(int(body::sideOf(limb)))] - hip).norm() / reach);
        }
        (worst > kLegReach ? hi : lo) = y;
    }
    return lo;
}

// The swings' times one after another; *duration: the whole take's length.
std::vector<SwingTimes> swingTimeline(int swings, const GolfSwingShape& shape, double* duration)
{
    std::vector<SwingTimes> times;
    double t = 0.0;
    for (int i = 0; i < swings; ++i) {
        SwingTimes s;
        s.address = t;
        s.takeaway = t + kAddressHold;
        s.top = s.takeaway + shape.backswing + shape.pauseAtTop;
        s.impact = s.top + shape.downswing;
        s.pause = shape.pauseAtTop;
        s.rate = kDownswing / shape.downswing;
        s.finish = s.impact + kFollowThrough;
        s.back = s.finish + kFinishHold;
        s.end = s.back + kReturn;
        times.push_back(s);
        t = s.end;
    }
    *duration = t + kEndHold;
    return times;
}

// The time of the slowest clubhead between mid-backswing and impact: a 1 ms scan,
// then golden-section refinement.
template <typename Speed>
double slowestClubhead(const SwingTimes& s, const GolfSwingShape& shape, Speed speed)
{
    double best = s.top, bestSpeed = speed(s.top);
    for (double x = s.takeaway + 0.5 * shape.backswing; x < s.impact - 0.05; x += 1e-3) {
        const double v = speed(x);
        if (v < bestSpeed) {
            bestSpeed = v;
            best = x;
        }
    }
    double a = best - 1e-3, b = best + 1e-3;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < 40; ++i) {
        const double c = b - g * (b - a), d = a + g * (b - a);
        if (speed(c) < speed(d))
            b = d;
        else
            a = c;
    }
    return 0.5 * (a + b);
}

} // namespace

Vec3 GolfSwing::leadHand(double t, const Transform& chest, double gammaDeg) const
{
    // Along the ray from the hub at alpha, as far as the shorter of the two arms
    // allows: the lead arm at its reach channel, or the trail arm (its hand further
    // down the shaft) at kTrailReach. A soft minimum keeps the hand path smooth where
    // the binding arm changes (before the backswing's first half, around impact,
    // in the return): below both by at most kSoftMin * ln 2.
    const Vec3 u = inPlane(alpha_(t));
    const Vec3 h = hub(t);
    const Vec3 shaft = inPlane(gammaDeg);
    const Vec3 leadShoulder = chest.apply(dims_.limbRoot_ls(body::Limb::LeftArm));
    const Vec3 trailShoulder = chest.apply(dims_.limbRoot_ls(body::Limb::RightArm));
    const double lead = rayToSphere(h, u, leadShoulder, leadReach_(t) * (dims_.upperArm[0] + dims_.forearm[0]));
    const double trail = rayToSphere(h + (dims_.grip[1] - dims_.grip[0]) * shaft, u, trailShoulder,
                                     kTrailReach * (dims_.upperArm[1] + dims_.forearm[1]));
    const double m = std::min(lead, trail);
    const double r = m - kSoftMin * std::log(std::exp(-(lead - m) / kSoftMin) + std::exp(-(trail - m) / kSoftMin));
    return h + r * u;
}

BodyDrive GolfSwing::drive(double t) const
{
    BodyDrive d;
    d.chest = chestAt(t, &d.waist);
    const Vec3 hand = leadHand(t, d.chest, gamma_(t));
    const double g = gamma_(t) * kDeg;
    const Vec3 y = std::cos(g) * down_ - std::sin(g) * target_;   // shaft, butt -> clubhead
    const Vec3 z = std::sin(g) * down_ + std::cos(g) * target_;   // downswing travel
    Eigen::Matrix3d m;
    m.col(0) = normal_;
    m.col(1) = y;
    m.col(2) = z;
    d.tool.rotation = Quat(m).normalized();
    d.tool.position = hand - dims_.grip[0] * y;
    for (int l = 0; l < body::kLimbCount; ++l)
        d.swivelDeg[size_t(l)] = swivel_[size_t(l)](t);
    return d;
}

double GolfSwing::clubheadSpeed(double t) const
{
    const double h = 1e-4;
    const Vec3 tip(0.0, dims_.toolLength, 0.0);
    return (drive(t + h).tool.apply(tip) - drive(t - h).tool.apply(tip)).norm() / (2.0 * h);
}

QString GolfSwing::phase(double t) const
{
    for (const SwingEvents& s : swings_) {
        if (t < s.address || t >= s.end)
            continue;
        if (t < s.takeaway)
            return QStringLiteral("address");
        if (t < s.top)
            return QStringLiteral("backswing");
        if (t < s.impact)
            return QStringLiteral("downswing");
        if (t < s.finish)
            return QStringLiteral("follow_through");
        if (t < s.back)
            return QStringLiteral("finish");
        return QStringLiteral("return");
    }
    return QStringLiteral("address");
}

bool GolfSwingShape::valid() const
{
    return std::isfinite(backswing) && backswing >= 0.3 && backswing <= 3.0 && std::isfinite(downswing)
        && downswing >= 0.1 && downswing <= 1.0 && std::isfinite(pauseAtTop) && pauseAtTop >= 0.0 && pauseAtTop <= 0.5
        && (std::isnan(planeTiltDeg) || (planeTiltDeg >= 30.0 && planeTiltDeg <= 80.0));
}

GolfSwing::GolfSwing(const body::BodyDimensions& dims, int swings, const GolfSwingShape& shape)
    : dims_(dims), shape_(shape.valid() ? shape : GolfSwingShape{})
{
    swings = std::max(1, swings);
    stance_.ankle_ws[0] = Vec3(kStanceHalfWidth, dims.ankleHeight, 0.0);
    stance_.ankle_ws[1] = Vec3(-kStanceHalfWidth, dims.ankleHeight, 0.0);

    waistBase_ = Vec3(0.0, pelvisHeightAtAddress(dims, stance_), kPelvisBack);

    const std::vector<SwingTimes> times = swingTimeline(swings, shape_, &duration_);

    auto build = [&](QuinticSpline& c, const Keys& k) {
        c.add(0.0, k.address);
        for (const SwingTimes& s : times)
            addSwing(c, k, s, k.impact);
        c.hold(duration_);
    };
    build(pelvisYaw_, kPelvisYaw);
    build(pelvisShift_, kPelvisShift);
    build(pelvisDrop_, kPelvisDrop);
    build(chestTwist_, kChestTwist);
    build(chestSideBend_, kChestSideBend);
    build(leadReach_, kLeadReach);
    for (int l = 0; l < body::kLimbCount; ++l)
        build(swivel_[size_t(l)], kSwivel[l]);

    // The swing plane: through the target line (T = +x), inclined so that at address
    // the hub, the hands and the clubhead lie on one line down the plane with the
    // clubhead at the ball. Alpha (the hands) is 0 at address, so only the trunk and
    // the plane decide where the hands are.
    target_ = Vec3::UnitX();
    alpha_ = QuinticSpline();
    alpha_.add(0.0, 0.0);
    {
        Transform w;
        const Transform chest0 = chestAt(0.0, &w);
        hub0_ = chest0.apply(Vec3(0.0, dims.leftShoulder_cs.y(), 0.0)) + kHubOffset;
        const double shaft = dims.toolLength - dims.grip[0];
        double lo = 20.0, hi = 80.0;
        for (int i = 0; i < 60; ++i) {
            const double incl = 0.5 * (lo + hi);
            down_ = Vec3(0.0, -std::sin(incl * kDeg), std::cos(incl * kDeg));
            const Vec3 tip = leadHand(0.0, chest0, 0.0) + shaft * down_;
            (tip.y() < kClubAtBallHeight ? hi : lo) = incl;
        }
        if (!std::isnan(shape_.planeTiltDeg))
            lo = shape_.planeTiltDeg;
        down_ = Vec3(0.0, -std::sin(lo * kDeg), std::cos(lo * kDeg));
        normal_ = down_.cross(target_);
        ball_ = leadHand(0.0, chest0, 0.0) + shaft * down_;
    }

    // Hands, then the club: at impact the club angle that puts the clubhead on the
    // ball's target-line coordinate (sin gamma = T . (hands - ball) / shaft).
    alpha_ = QuinticSpline();
    build(alpha_, kAlpha);
    gamma_.add(0.0, kGamma.address);
    for (const SwingTimes& s : times) {
        Transform w;
        const Transform chest = chestAt(s.impact, &w);
        const double shaft = dims.toolLength - dims.grip[0];
        double g = 0.0;   // the hands depend on the club angle through the trail arm: iterate
        for (int i = 0; i < 20; ++i) {
            const Vec3 hand = leadHand(s.impact, chest, g);
            g = std::asin(std::clamp(target_.dot(hand - ball_) / shaft, -0.5, 0.5)) / kDeg;
        }
        addSwing(gamma_, kGamma, s, g);
    }
    gamma_.hold(duration_);

    // The measured top: minimum clubhead speed between mid-backswing and impact.
    for (const SwingTimes& s : times) {
        SwingEvents e{s.address, s.takeaway, s.top, s.impact, s.finish, s.back, s.end};
        e.top = slowestClubhead(s, shape_, [this](double t) { return clubheadSpeed(t); });
        swings_.push_back(e);
    }
}

} // namespace kg::synthetic
