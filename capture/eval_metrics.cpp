#include "eval_metrics.h"

#include "body/swivel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace kg::capture {

namespace {

using body::Joint;
using body::Limb;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double rmsSecondDifference(const std::vector<Pose>& poses, int joint, const std::vector<bool>& used, std::size_t n)
{
    double sum = 0;
    int count = 0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        if (!used[i - 1] || !used[i] || !used[i + 1])
            continue;
        const Vec3 a = poses[i + 1].joints[size_t(joint)].position - 2.0 * poses[i].joints[size_t(joint)].position
                     + poses[i - 1].joints[size_t(joint)].position;
        sum += a.squaredNorm();
        ++count;
    }
    return count > 0 ? std::sqrt(sum / count) * 1000.0 : kNaN;
}

} // namespace

const std::array<EvalJoint, kEvalJointCount>& evaluatedJoints()
{
    static const std::array<EvalJoint, kEvalJointCount> joints{{
        {Joint::LeftElbow, Limb::LeftArm, true},
        {Joint::RightElbow, Limb::RightArm, true},
        {Joint::LeftWrist, Limb::LeftArm, false},
        {Joint::RightWrist, Limb::RightArm, false},
        {Joint::LeftKnee, Limb::LeftLeg, true},
        {Joint::RightKnee, Limb::RightLeg, true},
        {Joint::LeftAnkle, Limb::LeftLeg, false},
        {Joint::RightAnkle, Limb::RightLeg, false},
    }};
    return joints;
}

EvalMetrics evaluatePoses(const std::vector<Pose>& poses, const std::vector<Pose>& truth,
                          const std::array<std::vector<double>, body::kLimbCount>& ikSwivelDeg,
                          const std::vector<bool>& used)
{
    EvalMetrics m;
    const std::size_t n = std::min({poses.size(), truth.size(), used.size()});
    for (std::size_t i = 0; i < n; ++i)
        m.frames += used[i] ? 1 : 0;
    for (int k = 0; k < kEvalJointCount; ++k) {
        const EvalJoint& ej = evaluatedJoints()[size_t(k)];
        const int j = body::idx(ej.joint);
        JointMetrics& out = m.joints[size_t(k)];
        std::vector<double> err;
        double swivelSum = 0;
        const std::vector<double>& sw = ikSwivelDeg[size_t(ej.limb)];
        const bool haveSwivel = ej.swivel && sw.size() >= n;
        for (std::size_t i = 0; i < n; ++i) {
            if (!used[i])
                continue;
            err.push_back((poses[i].joints[size_t(j)].position - truth[i].joints[size_t(j)].position).norm() * 100.0);
            if (haveSwivel) {
                const double t = body::swivelAngle(truth[i], ej.limb) * 180.0 / std::numbers::pi;
                swivelSum += std::abs(std::remainder(sw[i] - t, 360.0));
            }
        }
        if (err.empty()) {
            out = JointMetrics{kNaN, kNaN, kNaN, kNaN, kNaN};
            continue;
        }
        double sum = 0;
        for (double e : err)
            sum += e;
        out.meanCm = sum / double(err.size());
        std::sort(err.begin(), err.end());
        const std::size_t rank = std::size_t(std::ceil(0.95 * double(err.size())));
        out.p95Cm = err[std::max<std::size_t>(rank, 1) - 1];
        out.maxCm = err.back();
        out.swivelDeg = haveSwivel ? swivelSum / double(err.size()) : kNaN;
        out.jitterMm = rmsSecondDifference(poses, j, used, n) - rmsSecondDifference(truth, j, used, n);
    }
    return m;
}

} // namespace kg::capture
