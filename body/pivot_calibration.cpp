#include "pivot_calibration.h"

#include "foot_sensor.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace kg::body {

PivotFit fitPivot(std::span<const TrackerSample> samples, const PivotLimits& limits)
{
    constexpr double kDeg = 180.0 / std::numbers::pi;
    PivotFit fit;
    fit.total = int(samples.size());
    std::vector<Transform> poses;
    for (const TrackerSample& s : samples)
        if (footSensorUsable(s))
            poses.push_back(Transform{s.pose.position, s.pose.rotation.normalized()});
    fit.used = int(poses.size());
    if (fit.used < limits.minSamples) {
        fit.error = QStringLiteral("%1 usable samples of %2, at least %3 are needed").arg(fit.used).arg(fit.total).arg(limits.minSamples);
        return fit;
    }
    // How the sensor turned: the spread of its rotation vectors about the first pose.
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    Vec3 meanVec = Vec3::Zero();
    std::vector<Vec3> vecs;
    for (const Transform& p : poses) {
        const Eigen::AngleAxisd aa(p.rotation * poses.front().rotation.conjugate());
        vecs.push_back(aa.axis() * aa.angle() * kDeg);
        meanVec += vecs.back() / double(poses.size());
    }
    for (const Vec3& v : vecs)
        cov += (v - meanVec) * (v - meanVec).transpose() / double(poses.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spread(cov);
    fit.mainAxisDeg = std::sqrt(std::max(0.0, spread.eigenvalues()[2]));
    fit.secondAxisDeg = std::sqrt(std::max(0.0, spread.eigenvalues()[1]));
    if (fit.mainAxisDeg < limits.minMainAxisDeg) {
        fit.error = QStringLiteral("the foot turned %1 deg RMS, at least %2 are needed: circle the foot with the shank still")
                        .arg(fit.mainAxisDeg, 0, 'f', 1).arg(limits.minMainAxisDeg, 0, 'g', 3);
        return fit;
    }
    if (fit.secondAxisDeg < limits.minSecondAxisDeg) {
        fit.error = QStringLiteral("the foot turned about one axis only (%1 deg RMS about it, %2 about any other; at least "
                                   "%3): circle it, up, down, in and out, for the point along that axis")
                        .arg(fit.mainAxisDeg, 0, 'f', 1).arg(fit.secondAxisDeg, 0, 'f', 1).arg(limits.minSecondAxisDeg, 0, 'g', 3);
        return fit;
    }
    const Eigen::Index n = Eigen::Index(poses.size());
    Eigen::MatrixXd A(3 * n, 6);
    Eigen::VectorXd b(3 * n);
    for (Eigen::Index i = 0; i < n; ++i) {
        A.block<3, 3>(3 * i, 0) = poses[size_t(i)].rotation.toRotationMatrix();
        A.block<3, 3>(3 * i, 3) = -Eigen::Matrix3d::Identity();
        b.segment<3>(3 * i) = -poses[size_t(i)].position;
    }
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
    if (!x.allFinite()) {
        fit.error = QStringLiteral("the pivot solve failed");
        return fit;
    }
    fit.offset = x.head<3>();
    fit.pivot = x.tail<3>();
    double sum = 0.0;
    for (const Transform& p : poses) {
        const double d = (p.rotation * fit.offset + p.position - fit.pivot).norm();
        sum += d * d;
        fit.maxM = std::max(fit.maxM, d);
    }
    fit.rmsM = std::sqrt(sum / double(n));
    if (fit.rmsM > limits.maxRmsM) {
        fit.error = QStringLiteral("the pivot wanders %1 cm RMS (limit %2 cm): hold the shank still, and check the sensor "
                                   "is tight on the shoe")
                        .arg(fit.rmsM * 100.0, 0, 'f', 2).arg(limits.maxRmsM * 100.0, 0, 'g', 3);
        return fit;
    }
    fit.ok = true;
    return fit;
}

} // namespace kg::body
