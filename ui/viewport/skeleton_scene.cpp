#include "skeleton_scene.h"

#include "orbit_camera.h"

#include "body/skeleton.h"

#include <algorithm>
#include <cmath>

namespace kg::ui {
namespace {

using body::Joint;

constexpr std::size_t kReserve = 4 * Pose::kMaxJoints + 64;

const QColor kTrunk(200, 203, 210);
const QColor kLeft(92, 150, 235);
const QColor kRight(240, 150, 80);
const QColor kTool(236, 206, 120);
const QColor kGhost(120, 235, 150, 95);
const QColor kPlanted(70, 200, 110);
const QColor kUnreached(235, 60, 60);

QVector3D toQt(const Vec3& v) { return QVector3D(float(v.x()), float(v.y()), float(v.z())); }

bool finite(const QVector3D& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

QColor boneColour(Joint j)
{
    switch (j) {
    case Joint::LeftShoulder: case Joint::LeftElbow: case Joint::LeftWrist:
    case Joint::LeftHip: case Joint::LeftKnee: case Joint::LeftAnkle:
        return kLeft;
    case Joint::RightShoulder: case Joint::RightElbow: case Joint::RightWrist:
    case Joint::RightHip: case Joint::RightKnee: case Joint::RightAnkle:
        return kRight;
    default:
        return kTrunk;
    }
}

void setColour(MeshInstance& m, const QColor& c)
{
    m.color = {float(c.redF()), float(c.greenF()), float(c.blueF()), float(c.alphaF())};
}

} // namespace

SkeletonScene::SkeletonScene()
{
    for (auto& layer : lists_)
        for (auto& list : layer)
            list.reserve(kReserve);
}

int SkeletonScene::instanceCount() const
{
    int n = 0;
    for (const auto& layer : lists_)
        for (const auto& list : layer)
            n += int(list.size());
    return n;
}

void SkeletonScene::addCylinder(Layer layer, const QVector3D& from, const QVector3D& to, float radius, const QColor& color)
{
    auto& list = lists_[layer][Cylinder];
    const QVector3D axis = to - from;
    const float length = axis.length();
    if (length < 1e-5f || !finite(from) || !finite(to) || list.size() >= kReserve)
        return;
    const QVector3D y = axis / length;
    const QVector3D helper = std::abs(y.y()) < 0.9f ? QVector3D(0, 1, 0) : QVector3D(1, 0, 0);
    const QVector3D x = QVector3D::crossProduct(helper, y).normalized();
    const QVector3D z = QVector3D::crossProduct(x, y);
    MeshInstance m;
    const QVector3D cols[4] = {x * radius, axis, z * radius, from};
    for (int c = 0; c < 4; ++c) {
        m.model[size_t(4 * c + 0)] = cols[c].x();
        m.model[size_t(4 * c + 1)] = cols[c].y();
        m.model[size_t(4 * c + 2)] = cols[c].z();
        m.model[size_t(4 * c + 3)] = c == 3 ? 1.0f : 0.0f;
    }
    setColour(m, color);
    list.push_back(m);
}

void SkeletonScene::addSphere(Layer layer, const QVector3D& at, float radius, const QColor& color)
{
    auto& list = lists_[layer][Sphere];
    if (!finite(at) || list.size() >= kReserve)
        return;
    MeshInstance m;
    m.model.fill(0.0f);
    m.model[0] = m.model[5] = m.model[10] = radius;
    m.model[12] = at.x();
    m.model[13] = at.y();
    m.model[14] = at.z();
    m.model[15] = 1.0f;
    setColour(m, color);
    list.push_back(m);
}

void SkeletonScene::addSkeleton(Layer layer, const Pose& pose, bool ghost)
{
    const int n = std::min<int>(pose.jointCount, body::kJointCount);
    auto at = [&](Joint j) { return toQt(pose.joints[size_t(body::idx(j))].position); };
    for (int i = 0; i < n; ++i) {
        const Joint j = Joint(i);
        if (j == Joint::Tool || j == Joint::ToolTip)
            continue;
        const QColor c = ghost ? kGhost : boneColour(j);
        const bool head = j == Joint::Head;
        addSphere(layer, at(j), head ? 0.085f : (j == Joint::Waist || j == Joint::Chest ? 0.05f : 0.04f), c);
        const Joint parent = body::parentOf(j);
        if (parent != Joint::Count && body::idx(parent) < n)
            addCylinder(layer, at(parent), at(j), head ? 0.035f : 0.03f, c);
    }
    if (n > body::idx(Joint::ToolTip)) {   // the tool, butt to tip
        const QColor c = ghost ? kGhost : kTool;
        addCylinder(layer, at(Joint::Tool), at(Joint::ToolTip), 0.014f, c);
        addSphere(layer, at(Joint::ToolTip), 0.02f, c);
    }
}

void SkeletonScene::build(const nodes::ViewFrame& frame, const SceneOptions& options)
{
    for (auto& layer : lists_)
        for (auto& list : layer)
            list.clear();
    poseJoints_ = std::clamp<int>(frame.pose.jointCount, 0, Pose::kMaxJoints);
    ghostJoints_ = options.ghost ? std::clamp<int>(frame.ghost.jointCount, 0, Pose::kMaxJoints) : 0;
    for (int i = 0; i < poseJoints_; ++i)
        pose_[size_t(i)] = toQt(frame.pose.joints[size_t(i)].position);
    for (int i = 0; i < ghostJoints_; ++i)
        ghost_[size_t(i)] = toQt(frame.ghost.joints[size_t(i)].position);

    addSkeleton(Opaque, frame.pose, false);
    if (ghostJoints_ > 0)
        addSkeleton(Ghost, frame.ghost, true);

    if (options.trackers) {
        const QColor axes[3] = {QColor(230, 70, 70), QColor(80, 210, 90), QColor(80, 130, 240)};
        for (int t = 0; t < nodes::ViewFrame::kTrackerCount; ++t) {
            if (!frame.trackerValid[size_t(t)])
                continue;
            const Transform& p = frame.trackers[size_t(t)];
            const QVector3D origin = toQt(p.position);
            for (int a = 0; a < 3; ++a)
                addCylinder(Opaque, origin, toQt(p.apply(Vec3::Unit(a) * 0.12)), 0.006f, axes[a]);
            addSphere(Opaque, origin, 0.015f, QColor(250, 225, 90));
        }
    }
    if (poseJoints_ > body::idx(Joint::RightAnkle)) {
        const Joint ankles[2] = {Joint::LeftAnkle, Joint::RightAnkle};
        for (int f = 0; f < nodes::ViewFrame::kFootCount; ++f) {
            if (!frame.planted[size_t(f)])
                continue;
            QVector3D a = joint(body::idx(ankles[f]));
            a.setY(options.floorY);
            addCylinder(Opaque, a, a + QVector3D(0, 0.006f, 0), 0.09f, kPlanted);
        }
        for (int l = 0; l < nodes::ViewFrame::kLimbCount; ++l) {
            if (frame.reached[size_t(l)])
                continue;
            const QVector3D target = toQt(frame.targets[size_t(l)]);
            const QVector3D end = joint(body::idx(body::limbJoints(body::Limb(l)).end));
            addSphere(Opaque, target, 0.035f, kUnreached);
            addCylinder(Opaque, end, target, 0.008f, kUnreached);
        }
    }
}

void SkeletonScene::bounds(QVector3D* centre, float* radius) const
{
    QVector3D lo(1e9f, 1e9f, 1e9f), hi(-1e9f, -1e9f, -1e9f);
    int n = 0;
    auto take = [&](const QVector3D& p) {
        if (!finite(p))
            return;
        lo = QVector3D(std::min(lo.x(), p.x()), std::min(lo.y(), p.y()), std::min(lo.z(), p.z()));
        hi = QVector3D(std::max(hi.x(), p.x()), std::max(hi.y(), p.y()), std::max(hi.z(), p.z()));
        ++n;
    };
    for (int i = 0; i < poseJoints_; ++i)
        take(pose_[size_t(i)]);
    for (int i = 0; i < ghostJoints_; ++i)
        take(ghost_[size_t(i)]);
    if (n == 0) {
        *centre = QVector3D(0, 1, 0);
        *radius = 1.2f;
        return;
    }
    *centre = (lo + hi) * 0.5f;
    *radius = std::max(0.3f, (hi - lo).length() * 0.5f);
}

int SkeletonScene::pick(const OrbitCamera& camera, const QSize& pixels, const QPointF& pixel, float maxPixels) const
{
    int best = -1;
    double bestDistance = maxPixels;
    for (int i = 0; i < poseJoints_; ++i) {
        bool inFront = false;
        const QPointF p = camera.project(pose_[size_t(i)], pixels, &inFront);
        const double d = std::hypot(p.x() - pixel.x(), p.y() - pixel.y());
        if (inFront && d <= bestDistance) {
            best = i;
            bestDistance = d;
        }
    }
    return best;
}

float SkeletonScene::jointError(int index) const
{
    if (index < 0 || index >= poseJoints_ || index >= ghostJoints_)
        return -1.0f;
    return (pose_[size_t(index)] - ghost_[size_t(index)]).length();
}

} // namespace kg::ui
