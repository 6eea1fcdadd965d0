// The 3D viewport: what the scene builds from a ViewFrame (no GPU), the camera, and
// real OpenGL images rendered offscreen and read back (under Xvfb: the suite needs an
// X display for GL and skips those functions without one), the live window on a
// channel shared by two panels, the panel without GL, and kinegraph-cli render.
#include "body/skeleton.h"
#include "graph/graph_document.h"
#include "graph/node_registry.h"
#include "nodes/body/pose_channel.h"
#include "nodes/builtin_library.h"
#include "support/cli_process.h"
#include "ui/viewport/channel_reader.h"
#include "ui/viewport/offscreen_viewport.h"
#include "ui/viewport/viewport_hud.h"
#include "ui/viewport/viewport_panel.h"
#include "ui/viewport/viewport_window.h"

#include <QApplication>
#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdio>

using namespace kg;
using body::Joint;
using nodes::ViewFrame;

namespace {

// Standing rest pose, waist at 1 m, facing +z; the tool held out to the right.
ViewFrame restFrame()
{
    ViewFrame v;
    v.pose = body::restPose(body::BodyDimensions{}, Transform{Vec3(0, 1.0, 0), Quat::Identity()});
    // The tool horizontal in front of the chest, butt at the right of the body.
    const Quat toolRot(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitZ()));   // +y (shaft) to +x
    v.pose.joints[size_t(body::idx(Joint::Tool))] = Transform{Vec3(-0.3, 1.25, 0.35), toolRot};
    v.pose.joints[size_t(body::idx(Joint::ToolTip))] = Transform{Vec3(-0.3 + 0.9, 1.25, 0.35), toolRot};
    return v;
}

QVector3D at(const Pose& p, Joint j)
{
    const Vec3& v = p.joints[size_t(body::idx(j))].position;
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}

bool isBackground(QRgb c)
{
    const QColor bg = ui::SkeletonRenderer::background();
    return std::abs(qRed(c) - bg.red()) <= 2 && std::abs(qGreen(c) - bg.green()) <= 2 && std::abs(qBlue(c) - bg.blue()) <= 2;
}

// Any pixel within `r` of p that is not the background.
bool drawnNear(const QImage& img, QPointF p, int r = 2)
{
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const int x = int(p.x()) + dx, y = int(p.y()) + dy;
            if (img.rect().contains(x, y) && !isBackground(img.pixel(x, y)))
                return true;
        }
    return false;
}

int differingPixels(const QImage& a, const QImage& b, QRect* where = nullptr)
{
    int n = 0;
    QRect box;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (a.pixel(x, y) != b.pixel(x, y)) {
                ++n;
                box |= QRect(x, y, 1, 1);
            }
    if (where)
        *where = box;
    return n;
}

bool haveDisplay() { return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"); }

} // namespace

class TestUiViewport : public QObject {
    Q_OBJECT

    // A GL offscreen viewport of 320x240 with the camera framed on the rest pose, from the front.
    bool makeGl(ui::OffscreenViewport& vp)
    {
        QString why;
        if (!vp.initialize(ui::OffscreenViewport::Backend::OpenGL, QSize(320, 240), 1, &why)) {
            qWarning("%s", qPrintable(why));
            return false;
        }
        vp.setHudEnabled(false);
        vp.camera().setPreset(ui::OrbitCamera::Preset::Front);
        vp.scene().build(restFrame(), vp.options());
        QVector3D c;
        float r = 0;
        vp.scene().bounds(&c, &r);
        vp.camera().frame(c, r);
        return true;
    }

private slots:
    void sceneHoldsWhatTheFrameHas()
    {
        ui::SkeletonScene scene;
        ViewFrame v = restFrame();
        scene.build(v, {});
        using S = ui::SkeletonScene;
        // Every joint but the tool's two gets a sphere; every such joint but the root a bone.
        const int body = body::kJointCount - 2;
        QCOMPARE(int(scene.instances(S::Opaque, S::Sphere).size()), body + 1);         // + the tool tip
        QCOMPARE(int(scene.instances(S::Opaque, S::Cylinder).size()), body - 1 + 1);   // + the tool shaft
        QVERIFY(scene.instances(S::Ghost, S::Cylinder).empty());
        QVERIFY(!scene.hasGhost());

        v.ghost = v.pose;
        v.trackerValid[ViewFrame::Tool] = true;
        v.planted[ViewFrame::LeftFoot] = true;
        v.reached[size_t(body::Limb::RightArm)] = false;
        v.targets[size_t(body::Limb::RightArm)] = Vec3(-0.5, 1.3, 0.5);
        scene.build(v, {});
        QVERIFY(scene.hasGhost());
        QCOMPARE(int(scene.instances(S::Ghost, S::Sphere).size()), body + 1);
        // + triad (3 rods, 1 sphere), planted disc (1 rod), unreached (1 rod, 1 sphere)
        QCOMPARE(int(scene.instances(S::Opaque, S::Cylinder).size()), body + 3 + 1 + 1);
        QCOMPARE(int(scene.instances(S::Opaque, S::Sphere).size()), body + 1 + 1 + 1);

        ui::SceneOptions noGhost;
        noGhost.ghost = false;
        noGhost.trackers = false;
        scene.build(v, noGhost);
        QVERIFY(scene.instances(S::Ghost, S::Sphere).empty());
        QCOMPARE(int(scene.instances(S::Opaque, S::Cylinder).size()), body + 1 + 1);

        // A NaN joint draws nothing for it and never poisons the rest.
        v.pose.joints[size_t(body::idx(Joint::LeftElbow))].position = Vec3(std::nan(""), 0, 0);
        scene.build(v, noGhost);
        QCOMPARE(int(scene.instances(S::Opaque, S::Sphere).size()), body + 1 + 1 - 1);   // tool tip, unreached target, no elbow
        QCOMPARE(int(scene.instances(S::Opaque, S::Cylinder).size()), body + 1 + 1 - 2);  // neither bone at the elbow
    }

    void cameraProjectsFramesAndPicks()
    {
        ui::OrbitCamera cam;
        const QSize px(400, 300);
        cam.setPreset(ui::OrbitCamera::Preset::Front);
        QVERIFY(cam.eye().z() > cam.target().z());   // front: on +z, where the performer faces
        const QPointF centre = cam.project(cam.target(), px);
        QVERIFY(std::abs(centre.x() - 200) < 0.5 && std::abs(centre.y() - 150) < 0.5);
        cam.setPreset(ui::OrbitCamera::Preset::Side);
        QVERIFY(cam.eye().x() > cam.target().x() + 1.0f);
        cam.setPreset(ui::OrbitCamera::Preset::Top);
        QVERIFY(cam.eye().y() > cam.target().y() + 1.0f);

        ui::SkeletonScene scene;
        ViewFrame v = restFrame();
        scene.build(v, {});
        cam.setPreset(ui::OrbitCamera::Preset::Front);
        QVector3D c;
        float r = 0;
        scene.bounds(&c, &r);
        cam.frame(c, r);
        for (int j = 0; j < body::kJointCount; ++j) {
            bool front = false;
            const QPointF p = cam.project(scene.joint(j), px, &front);
            QVERIFY2(front && QRectF(QPointF(0, 0), QSizeF(px)).contains(p), body::jointName(Joint(j)));
        }
        const QPointF head = cam.project(at(v.pose, Joint::Head), px);
        const QPointF ankle = cam.project(at(v.pose, Joint::LeftAnkle), px);
        QVERIFY(head.y() < ankle.y());   // y up in the world is up in the image

        // Hover: the joint under the cursor, and its error against the ghost.
        QCOMPARE(scene.pick(cam, px, head), body::idx(Joint::Head));
        QCOMPARE(scene.pick(cam, px, QPointF(2, 2)), -1);
        QCOMPARE(scene.jointError(body::idx(Joint::Head)), -1.0f);   // no ghost
        v.ghost = v.pose;
        v.ghost.joints[size_t(body::idx(Joint::Head))].position += Vec3(0.03, 0.04, 0);
        scene.build(v, {});
        QVERIFY(std::abs(scene.jointError(body::idx(Joint::Head)) - 0.05f) < 1e-5f);
        QCOMPARE(scene.jointError(body::idx(Joint::Waist)), 0.0f);

        cam.orbit(30, 100);
        QCOMPARE(cam.pitch(), 89.0f);   // clamped short of the pole
        const float d = cam.distance();
        cam.zoom(0.5f);
        QCOMPARE(cam.distance(), d * 0.5f);
    }

    void glDrawsJointsAndToolOnTheBackground()
    {
        if (!haveDisplay())
            QSKIP("OpenGL needs an X display (run under xvfb-run)");
        ui::OffscreenViewport vp;
        QVERIFY2(makeGl(vp), "a GL viewport could not be made although there is a display");
        QCOMPARE(vp.backendName(), QStringLiteral("OpenGL"));
        QString error;
        const ViewFrame v = restFrame();
        const QImage img = vp.render(v, &error);
        QVERIFY2(!img.isNull(), qPrintable(error));
        QCOMPARE(img.size(), QSize(320, 240));
        const QSize px = img.size();
        for (Joint j : {Joint::Head, Joint::Chest, Joint::Waist, Joint::LeftElbow, Joint::RightWrist, Joint::LeftKnee,
                        Joint::RightAnkle, Joint::ToolTip})
            QVERIFY2(drawnNear(img, vp.camera().project(at(v.pose, j), px)), body::jointName(j));
        // Along the tool's shaft, between butt and tip.
        const QVector3D mid = (at(v.pose, Joint::Tool) + at(v.pose, Joint::ToolTip)) * 0.5f;
        QVERIFY(drawnNear(img, vp.camera().project(mid, px), 1));
        // Above the head and in the top corners: background only (the grid is on the floor).
        QVERIFY(!drawnNear(img, vp.camera().project(at(v.pose, Joint::Head) + QVector3D(0, 0.3f, 0), px)));
        QVERIFY(isBackground(img.pixel(2, 2)) && isBackground(img.pixel(317, 2)));
        int drawn = 0;
        for (int y = 0; y < px.height(); ++y)
            for (int x = 0; x < px.width(); ++x)
                drawn += !isBackground(img.pixel(x, y));
        QVERIFY2(drawn > 2000 && drawn < px.width() * px.height() / 2, qPrintable(QString::number(drawn)));
    }

    void glTwoPosesGiveDifferentImages()
    {
        if (!haveDisplay())
            QSKIP("OpenGL needs an X display (run under xvfb-run)");
        ui::OffscreenViewport vp;
        QVERIFY(makeGl(vp));
        QString error;
        ViewFrame a = restFrame();
        const QImage first = vp.render(a, &error);
        QCOMPARE(vp.render(a, &error), first);   // the same pose: the same image
        ViewFrame b = a;
        // Raise the left forearm: the wrist 25 cm higher and forward.
        b.pose.joints[size_t(body::idx(Joint::LeftWrist))].position += Vec3(0, 0.25, 0.1);
        const QImage second = vp.render(b, &error);
        QRect where;
        const int n = differingPixels(first, second, &where);
        QVERIFY2(n > 50, qPrintable(QString::number(n)));
        // The change is around the left forearm, not elsewhere.
        const QPointF elbow = vp.camera().project(at(a.pose, Joint::LeftElbow), first.size());
        const QPointF wrist = vp.camera().project(at(b.pose, Joint::LeftWrist), first.size());
        const QRectF arm = QRectF(elbow, wrist).normalized().adjusted(-25, -45, 25, 45);
        QVERIFY2(arm.contains(QRectF(where)), qPrintable(QStringLiteral("changed %1,%2 %3x%4").arg(where.x()).arg(where.y()).arg(where.width()).arg(where.height())));
    }

    // The camera moved between two frames of one renderer draws what a fresh renderer
    // draws from the new camera: the skeleton, not only the grid (the live window showed
    // an upright figure from Top; OpenGL's uniforms are per program, and the skeleton's
    // programs were left with the first frame's camera).
    void glCameraChangeRedrawsTheSkeleton()
    {
        if (!haveDisplay())
            QSKIP("OpenGL needs an X display (run under xvfb-run)");
        ViewFrame v = restFrame();
        v.ghost = v.pose;
        v.ghost.joints[size_t(body::idx(Joint::RightWrist))].position += Vec3(-0.4, 0.3, 0.0);
        QString error;
        auto topOf = [&](ui::OffscreenViewport& vp) {
            vp.camera().setPreset(ui::OrbitCamera::Preset::Top);
            vp.scene().build(v, vp.options());   // framed on the same bounds in both
            QVector3D c;
            float r = 0;
            vp.scene().bounds(&c, &r);
            vp.camera().frame(c, r);
            return vp.render(v, &error);
        };
        ui::OffscreenViewport fresh;
        QVERIFY(makeGl(fresh));
        const QImage expected = topOf(fresh);
        ui::OffscreenViewport reused;
        QVERIFY(makeGl(reused));
        const QImage front = reused.render(v, &error);
        QVERIFY2(!front.isNull(), qPrintable(error));
        const QImage top = topOf(reused);
        QVERIFY(differingPixels(front, expected) > 500);   // the two views differ
        const int n = differingPixels(top, expected);
        QVERIFY2(n == 0, qPrintable(QStringLiteral("%1 pixels differ from a fresh renderer's Top").arg(n)));
    }

    void glGhostDiffersWhereThePoseDiffers()
    {
        if (!haveDisplay())
            QSKIP("OpenGL needs an X display (run under xvfb-run)");
        ui::OffscreenViewport vp;
        QVERIFY(makeGl(vp));
        QString error;
        ViewFrame v = restFrame();
        v.ghost = v.pose;
        // The truth's right arm reaches out to the side: 40 cm off the reconstruction's.
        const Vec3 out(-0.4, 0.3, 0.0);
        v.ghost.joints[size_t(body::idx(Joint::RightWrist))].position += out;
        const QImage withGhost = vp.render(v, &error);
        vp.options().ghost = false;
        const QImage without = vp.render(v, &error);
        vp.options().ghost = true;
        const QSize px = withGhost.size();
        const QPointF ghostWrist = vp.camera().project(at(v.ghost, Joint::RightWrist), px);
        // Where only the ghost is: drawn with the ghost, background without it, and greenish.
        QVERIFY(drawnNear(withGhost, ghostWrist));
        QVERIFY(!drawnNear(without, ghostWrist, 1));
        const QRgb g = withGhost.pixel(ghostWrist.toPoint());
        QVERIFY2(qGreen(g) > qRed(g) && qGreen(g) > qBlue(g), qPrintable(QColor(g).name()));
        // Where ghost and pose agree (the head) the image keeps the pose's colour, only
        // tinted: the ghost is translucent.
        const QPoint head = vp.camera().project(at(v.pose, Joint::Head), px).toPoint();
        const QRgb h0 = without.pixel(head), h1 = withGhost.pixel(head);
        QVERIFY(!isBackground(h0) && !isBackground(h1));
        QVERIFY(std::abs(qRed(h0) - qRed(h1)) < 90);
        // The HUD reports the error when a ghost is drawn.
        ui::SkeletonScene scene;
        scene.build(v, {});
        const QStringList lines = ui::hudLines(v, scene, QStringLiteral("main"));
        QVERIFY2(lines.join('\n').contains(QStringLiteral("mean joint error")), qPrintable(lines.join('\n')));
    }

    void nullBackendRendersWithoutAGpu()
    {
        ui::OffscreenViewport vp;
        QString why;
        QVERIFY2(vp.initialize(ui::OffscreenViewport::Backend::Null, QSize(64, 48), 1, &why), qPrintable(why));
        QCOMPARE(vp.backendName(), QStringLiteral("Null"));
        QVERIFY(vp.renderWithoutReadback(restFrame()));
        QString error;
        const QImage img = vp.render(restFrame(), &error);   // placeholder pixels: only the size means anything
        QVERIFY2(!img.isNull(), qPrintable(error));
        QCOMPARE(img.size(), QSize(64, 48));
    }

    void twoLiveViewportsShowOneChannel()
    {
        if (!haveDisplay())
            QSKIP("OpenGL needs an X display (run under xvfb-run)");
        NodeRegistry registry;
        nodes::registerBuiltinNodes(registry);
        GraphDocument doc(registry);
        const NodeId render = doc.addNode(QStringLiteral("body.skeleton_render"));
        QVERIFY(doc.setParam(render, QStringLiteral("channel"), QStringLiteral("tst_live")));
        ui::ViewportPanel a(doc), b(doc);
        QCOMPARE(a.channels(), QStringList{QStringLiteral("tst_live")});
        QCOMPARE(a.channel(), QStringLiteral("tst_live"));
        QVERIFY2(a.viewport() && b.viewport(), qPrintable(a.message()));
        a.resize(400, 320);
        b.resize(400, 320);
        a.show();
        b.show();
        auto channel = nodes::poseChannel(QStringLiteral("tst_live"));
        ViewFrame v = restFrame();
        v.frame = 7;
        channel->publish(v);
        // Both windows draw the one published frame (the channel's reader is shared).
        QTRY_VERIFY_WITH_TIMEOUT(a.viewport()->framesDrawn() > 0 && b.viewport()->framesDrawn() > 0, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(a.viewport()->scene().hasPose() && b.viewport()->scene().hasPose(), 10000);
        QCOMPARE(ui::ChannelReader::forChannel(QStringLiteral("tst_live"))->latest().frame, std::int64_t(7));
        const QImage img = a.viewport()->grabFrame();
        QVERIFY(!img.isNull());
        const QPointF head = a.viewport()->camera().project(at(v.pose, Joint::Head), img.size());
        QVERIFY(drawnNear(img, head, 3));
        // A new frame moves both.
        const std::uint64_t drawnA = a.viewport()->framesDrawn(), drawnB = b.viewport()->framesDrawn();
        v.frame = 8;
        channel->publish(v);
        QTRY_VERIFY_WITH_TIMEOUT(a.viewport()->framesDrawn() > drawnA && b.viewport()->framesDrawn() > drawnB, 10000);
        // Renaming the channel in the document updates the picker.
        QVERIFY(doc.setParam(render, QStringLiteral("channel"), QStringLiteral("other")));
        QTRY_VERIFY(a.channels().contains(QStringLiteral("other")));
    }

    void liveViewportCameraAnswersMouseAndKeys()
    {
        if (!haveDisplay())
            QSKIP("OpenGL needs an X display (run under xvfb-run)");
        NodeRegistry registry;
        nodes::registerBuiltinNodes(registry);
        GraphDocument doc(registry);
        ui::ViewportPanel panel(doc);
        QVERIFY2(panel.viewport(), qPrintable(panel.message()));
        panel.resize(400, 320);
        panel.show();
        ui::ViewportWindow* w = panel.viewport();
        QTRY_VERIFY_WITH_TIMEOUT(w->isReady() || !w->initError().isEmpty(), 10000);
        QVERIFY2(w->isReady(), qPrintable(w->initError()));
        auto send = [w](QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
                        Qt::KeyboardModifiers mods = {}) {
            QMouseEvent e(type, pos, w->mapToGlobal(pos.toPoint()), button, buttons, mods);
            QCoreApplication::sendEvent(w, &e);
        };
        // Left drag orbits: yaw changes, the target stays.
        const float yaw = w->camera().yaw();
        const QVector3D target = w->camera().target();
        send(QEvent::MouseButtonPress, {100, 100}, Qt::LeftButton, Qt::LeftButton);
        send(QEvent::MouseMove, {150, 100}, Qt::NoButton, Qt::LeftButton);
        send(QEvent::MouseButtonRelease, {150, 100}, Qt::LeftButton, Qt::NoButton);
        QVERIFY(std::abs(w->camera().yaw() - (yaw - 20.0f)) < 1e-3f);
        QCOMPARE(w->camera().target(), target);
        // Middle drag pans: the target moves, the angles stay.
        send(QEvent::MouseButtonPress, {100, 100}, Qt::MiddleButton, Qt::MiddleButton);
        send(QEvent::MouseMove, {100, 140}, Qt::NoButton, Qt::MiddleButton);
        send(QEvent::MouseButtonRelease, {100, 140}, Qt::MiddleButton, Qt::NoButton);
        QVERIFY(w->camera().target().y() > target.y());
        // The wheel zooms in.
        const float d = w->camera().distance();
        QWheelEvent wheel({100, 100}, w->mapToGlobal(QPoint(100, 100)), {}, {0, 120}, Qt::NoButton, {}, Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(w, &wheel);
        QVERIFY(w->camera().distance() < d);
        // 7: the top view; L: follow.
        QKeyEvent seven(QEvent::KeyPress, Qt::Key_7, {});
        QCoreApplication::sendEvent(w, &seven);
        QCOMPARE(w->camera().pitch(), 89.0f);
        QKeyEvent follow(QEvent::KeyPress, Qt::Key_L, {});
        QCoreApplication::sendEvent(w, &follow);
        QVERIFY(w->follow());
        // Following: the target moves with the waist (over the floor, not in height).
        auto channel = nodes::poseChannel(QStringLiteral("main"));
        ViewFrame v = restFrame();
        channel->publish(v);
        QTRY_VERIFY_WITH_TIMEOUT(w->scene().hasPose(), 10000);
        const QVector3D before = w->camera().target();
        for (Transform& j : v.pose.joints)
            j.position += Vec3(0.5, 0.2, 0);
        channel->publish(v);
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(w->camera().target().x() - before.x() - 0.5f) < 1e-4f, 10000);
        QCOMPARE(w->camera().target().y(), before.y());
    }

    // A live source still connecting gives poses with no valid tracker (a body at
    // rest wherever the pipeline holds it): the camera frames the first pose, then
    // again the first one with a valid tracker (the live example framed only the
    // legs); after the user moves the camera it stays the user's.
    void liveViewportFramesAgainWhenTrackersComeIn()
    {
        if (!haveDisplay())
            QSKIP("OpenGL needs an X display (run under xvfb-run)");
        NodeRegistry registry;
        nodes::registerBuiltinNodes(registry);
        GraphDocument doc(registry);
        const NodeId render = doc.addNode(QStringLiteral("body.skeleton_render"));
        QVERIFY(doc.setParam(render, QStringLiteral("channel"), QStringLiteral("tst_reframe")));
        ui::ViewportPanel panel(doc);
        QVERIFY2(panel.viewport(), qPrintable(panel.message()));
        panel.resize(400, 320);
        panel.show();
        ui::ViewportWindow* w = panel.viewport();
        QTRY_VERIFY_WITH_TIMEOUT(w->isReady() || !w->initError().isEmpty(), 10000);
        QVERIFY2(w->isReady(), qPrintable(w->initError()));
        auto channel = nodes::poseChannel(QStringLiteral("tst_reframe"));
        ViewFrame v = restFrame();
        v.trackerValid.fill(false);
        for (Transform& j : v.pose.joints)
            j.position += Vec3(0, -3.0, 0);   // held somewhere below the floor
        v.frame = 1;
        channel->publish(v);
        QTRY_VERIFY_WITH_TIMEOUT(w->scene().hasPose(), 10000);
        const QVector3D first = w->camera().target();
        QVERIFY(first.y() < -1.0f);
        // Trackers come in: the standing body is framed.
        v = restFrame();
        v.trackerValid.fill(true);
        v.frame = 2;
        channel->publish(v);
        QTRY_VERIFY_WITH_TIMEOUT(w->camera().target().y() > 0.0f, 10000);
        const QVector3D tracked = w->camera().target();
        // From then on the camera is the user's: later poses do not move it.
        for (Transform& j : v.pose.joints)
            j.position += Vec3(2.0, 0, 0);
        v.frame = 3;
        channel->publish(v);
        QTRY_VERIFY_WITH_TIMEOUT(w->scene().joint(0).x() > 1.5f, 10000);
        QCOMPARE(w->camera().target(), tracked);

        // A user who moved the camera before the trackers came keeps their camera.
        w->forgetFrame();
        v = restFrame();
        v.trackerValid.fill(false);
        for (Transform& j : v.pose.joints)
            j.position += Vec3(-1.0, 0, 0);
        v.frame = 4;
        channel->publish(v);
        QTRY_VERIFY_WITH_TIMEOUT(w->scene().hasPose() && w->scene().joint(0).x() < -0.5f, 10000);
        QWheelEvent wheel({100, 100}, w->mapToGlobal(QPoint(100, 100)), {}, {0, 120}, Qt::NoButton, {}, Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(w, &wheel);
        const float distance = w->camera().distance();
        const QVector3D mine = w->camera().target();
        v.trackerValid.fill(true);
        for (Transform& j : v.pose.joints)
            j.position += Vec3(0, 0, 4.0);
        v.frame = 5;
        channel->publish(v);
        QTRY_VERIFY_WITH_TIMEOUT(w->scene().joint(0).z() > 3.0f, 10000);
        QCOMPARE(w->camera().target(), mine);
        QCOMPARE(w->camera().distance(), distance);
    }

    void withoutGlThePanelSaysSo()
    {
        // A child process with no display: the panel shows the message and makes no window.
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        child.setProcessEnvironment(env);
        child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--no-gl-child")});
        QVERIFY(child.waitForFinished(30000));
        const QString out = QString::fromUtf8(child.readAllStandardOutput());
        QCOMPARE(child.exitCode(), 0);
        QVERIFY2(out.contains(QStringLiteral("OpenGL is not available")), qPrintable(out));
    }

    void cliRendersFramesToPng()
    {
        if (!haveDisplay())
            QSKIP("OpenGL needs an X display (run under xvfb-run)");
        QTemporaryDir dir;
        const auto r = test::runCliProcess({QStringLiteral("render"), QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword-fitted.kgraph"),
                                            QStringLiteral("--frames"), QStringLiteral("30:32"), QStringLiteral("--out"), dir.path(),
                                            QStringLiteral("--size"), QStringLiteral("320x240")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.out.contains("render: 3 frames of channel 'main'"), r.out.constData());
        const QStringList files = QDir(dir.path()).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
        QCOMPARE(files, (QStringList{"frame_000030.png", "frame_000031.png", "frame_000032.png"}));
        const QImage first(dir.filePath(files[0])), last(dir.filePath(files[2]));
        QCOMPARE(first.size(), QSize(320, 240));
        QVERIFY(differingPixels(first, last) > 20);   // the performer moved in 2 frames at 60 Hz
        // Without a display it says what is missing.
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(KG_CLI_PATH), {QStringLiteral("render"), QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword-fitted.kgraph"),
                                              QStringLiteral("--out"), dir.path()});
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 1);
        QVERIFY2(p.readAllStandardError().contains("OpenGL is not available"), "no message");
        // Bad options are named.
        const auto bad = test::runCliProcess({QStringLiteral("render"), QStringLiteral("x.kgraph"), QStringLiteral("--frames"),
                                              QStringLiteral("5:2"), QStringLiteral("--out"), dir.path()});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY(bad.err.contains("--frames '5:2'"));
    }
};

int main(int argc, char** argv)
{
    if (argc > 1 && QByteArray(argv[1]) == "--no-gl-child") {
        QApplication app(argc, argv);
        NodeRegistry registry;
        nodes::registerBuiltinNodes(registry);
        GraphDocument doc(registry);
        ui::ViewportPanel panel(doc);
        std::printf("%s\n", qPrintable(panel.message()));
        return panel.viewport() == nullptr && !panel.message().isEmpty() ? 0 : 3;
    }
    QApplication app(argc, argv);
    TestUiViewport t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_ui_viewport.moc"
