// What the viewport draws for one ViewFrame, as instances of two unit meshes
// (cylinder: radius 1, y from 0 to 1; sphere: radius 1), grouped into the draws the
// renderer makes: opaque solids, then the translucent ghost. Pure CPU and
// backend-free, so tests and benches can check it without a GPU.
//
// Drawn: bones as cylinders between each joint and its parent with a sphere on
// every joint (capsule chains; left limbs blue, right limbs orange, trunk grey);
// the tool from its butt to its tip; a triad per valid tracker (x red, y green,
// z blue, 12 cm); a green disc on the floor under each planted ankle; for each limb
// whose IK did not reach its target, a red sphere on the target and a red rod from
// the effector to it; the ghost (truth) in translucent green.
//
// Memory: build() reuses storage reserved in the constructor (a pose has at most
// Pose::kMaxJoints joints), so drawing allocates nothing per frame.
// Thread: any; one instance per viewer.
#pragma once

#include "nodes/body/view_frame.h"

#include <QColor>
#include <QVector3D>

#include <array>
#include <vector>

namespace kg::ui {

class OrbitCamera;

// One instance: a column-major model matrix and a premultiplied-alpha-ready colour
// (straight RGB, alpha: the shader premultiplies).
struct MeshInstance {
    std::array<float, 16> model;
    std::array<float, 4> color;
};
static_assert(sizeof(MeshInstance) == 80);

struct SceneOptions {
    bool ghost = true;         // draw the truth when the frame has one
    bool trackers = true;
    float floorY = 0.0f;       // metres: where planted-foot discs lie
};

class SkeletonScene {
public:
    enum Mesh { Cylinder = 0, Sphere, kMeshCount };
    enum Layer { Opaque = 0, Ghost, kLayerCount };

    SkeletonScene();
    void build(const nodes::ViewFrame& frame, const SceneOptions& options);

    const std::vector<MeshInstance>& instances(Layer layer, Mesh mesh) const { return lists_[layer][mesh]; }
    int instanceCount() const;

    // Joints of the last frame, for framing, hover and tests (world metres).
    bool hasPose() const { return poseJoints_ > 0; }
    bool hasGhost() const { return ghostJoints_ > 0; }
    QVector3D joint(int index) const { return pose_[size_t(index)]; }
    QVector3D ghostJoint(int index) const { return ghost_[size_t(index)]; }
    int jointCount() const { return poseJoints_; }
    // Centre and radius of a sphere around the pose (and ghost): what "frame" looks at.
    void bounds(QVector3D* centre, float* radius) const;
    // The joint drawn nearest to `pixel` (within `maxPixels`), or -1.
    int pick(const OrbitCamera& camera, const QSize& pixels, const QPointF& pixel, float maxPixels = 14.0f) const;
    // |pose - ghost| of a joint, metres; negative without a ghost.
    float jointError(int index) const;

private:
    void addCylinder(Layer layer, const QVector3D& from, const QVector3D& to, float radius, const QColor& color);
    void addSphere(Layer layer, const QVector3D& at, float radius, const QColor& color);
    void addSkeleton(Layer layer, const Pose& pose, bool ghost);

    std::array<std::array<std::vector<MeshInstance>, kMeshCount>, kLayerCount> lists_;
    std::array<QVector3D, Pose::kMaxJoints> pose_{};
    std::array<QVector3D, Pose::kMaxJoints> ghost_{};
    int poseJoints_ = 0;
    int ghostJoints_ = 0;
};

} // namespace kg::ui
