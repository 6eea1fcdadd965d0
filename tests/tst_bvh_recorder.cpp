// The streaming BVH export: capture::PoseBvhRecorder and the body.bvh_writer node. The
// streamed file must be the batch export (poseClip + bvhText) of the same poses, byte
// for byte apart from the padded "Frames:" line; takes, failures and recompiles.
#include "support/node_harness.h"

#include "body/body_value.h"
#include "mocap/bvh_reader.h"
#include "mocap/bvh_writer.h"
#include "capture/pose_bvh_recorder.h"
#include "capture/pose_clip.h"
#include "graph/compiler.h"
#include "graph/graph_file.h"
#include "graph/probe.h"
#include "graph/scheduler.h"
#include "nodes/builtin_library.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <cmath>
#include <numbers>

using namespace kg;

namespace {

QString graph(const char* name) { return QStringLiteral(KG_SOURCE_DIR "/examples/graphs/%1").arg(QLatin1String(name)); }

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Lines with trailing blanks removed: the streamed "Frames:" field is padded.
QByteArray rstripLines(const QByteArray& text)
{
    QByteArray out;
    const QList<QByteArray> lines = text.split('\n');
    for (qsizetype i = 0; i < lines.size(); ++i) {
        QByteArray l = lines[i];
        while (!l.isEmpty() && l.back() == ' ')
            l.chop(1);
        out.append(l);
        if (i + 1 < lines.size())
            out.append('\n');
    }
    return out;
}

// Poses of a body turning round several times (angles pass +-180 degrees, so the
// Euler continuity across the recorder's chunks is exercised), limbs at rest.
std::vector<Pose> turningPoses(const body::BodyDimensions& dims, int n)
{
    std::vector<Pose> poses;
    for (int i = 0; i < n; ++i) {
        const double a = 0.05 * i;
        const Transform root{Vec3(0.01 * i, 0.95, 0), Quat(Eigen::AngleAxisd(a, Vec3::UnitY()))
                                                          * Quat(Eigen::AngleAxisd(0.3 * std::sin(a), Vec3::UnitX()))};
        poses.push_back(body::restPose(dims, root));
    }
    return poses;
}

QByteArray batchText(const std::vector<Pose>& poses, double frameTime, const body::BodyDimensions& dims)
{
    QString why;
    const auto clip = capture::poseClip(poses, frameTime, dims, &why);
    if (!clip)
        return QByteArray("poseClip: ") + why.toUtf8();
    const auto text = mocap::bvhText(*clip, &why);
    return text ? *text : QByteArray("bvhText: ") + why.toUtf8();
}

} // namespace

class TstBvhRecorder : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }

    void streamedFileIsTheBatchExport()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("turn.bvh");
        const body::BodyDimensions dims;
        const std::vector<Pose> poses = turningPoses(dims, 700);   // > 5 chunks of 128
        {
            capture::PoseBvhRecorder r(path, 1.0 / 120.0);
            for (const Pose& p : poses)
                while (!r.push(p, dims))
                    QThread::usleep(100);
            QString why;
            QVERIFY2(r.finish(&why), qPrintable(why));
            QCOMPARE(r.framesWritten(), std::int64_t(poses.size()));
            QCOMPARE(r.framesDropped(), std::int64_t(0));
        }
        QVERIFY(!QFile::exists(path + ".part"));
        const QByteArray streamed = readAll(path);
        QVERIFY(streamed.contains("Frames: 700 "));
        QCOMPARE(rstripLines(streamed), rstripLines(batchText(poses, 1.0 / 120.0, dims)));
        // And it reads back: 700 frames, the root where it was.
        QString why;
        const auto clip = mocap::readBvhFile(path, &why);
        QVERIFY2(clip, qPrintable(why));
        QCOMPARE(clip->frameCount(), 700);
        const Transform root = clip->localTransform(0, clip->frame(699));
        QVERIFY((root.position - poses[699].joints[0].position).norm() < 1e-9);
    }

    void restartWritesTheTakeAgain()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("take.bvh");
        const body::BodyDimensions dims;
        const std::vector<Pose> poses = turningPoses(dims, 30);
        capture::PoseBvhRecorder r(path, 1.0 / 60.0);
        for (int i = 0; i < 20; ++i)
            QVERIFY(r.push(poses[size_t(i)], dims));
        r.restart();
        for (int i = 20; i < 30; ++i)
            QVERIFY(r.push(poses[size_t(i)], dims));
        QString why;
        QVERIFY2(r.finish(&why), qPrintable(why));
        const std::vector<Pose> second(poses.begin() + 20, poses.end());
        QCOMPARE(rstripLines(readAll(path)), rstripLines(batchText(second, 1.0 / 60.0, dims)));
    }

    void noFramesWriteNoFile()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("none.bvh");
        {
            capture::PoseBvhRecorder r(path, 1.0 / 60.0);
        }
        QVERIFY(!QFile::exists(path));
        QVERIFY(!QFile::exists(path + ".part"));
    }

    void unwritableFileFailsWithItsNameAndNeverBlocks()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("no/such/folder/out.bvh");
        const body::BodyDimensions dims;
        const std::vector<Pose> poses = turningPoses(dims, 600);
        capture::PoseBvhRecorder r(path, 1.0 / 60.0);
        // Offline-style producer: waits while the queue is full, gives up once the
        // recorder has failed (the node does the same).
        std::int64_t accepted = 0;
        for (const Pose& p : poses) {
            bool queued = r.push(p, dims);
            while (!queued && !r.failed()) {
                QThread::usleep(100);
                queued = r.push(p, dims);
            }
            accepted += queued ? 1 : 0;
        }
        QString why;
        QVERIFY(!r.finish(&why));
        QVERIFY(r.failed());
        QVERIFY2(why.contains("no/such/folder/out.bvh.part") && why.contains("cannot open"), qPrintable(why));
        QCOMPARE(r.framesWritten(), std::int64_t(0));
        QCOMPARE(r.framesDropped(), accepted);   // every frame it took was dropped, none written
        QVERIFY(accepted >= 1);
    }

    void nonFinitePosesAreSkippedAndCounted()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("nan.bvh");
        const body::BodyDimensions dims;
        std::vector<Pose> poses = turningPoses(dims, 10);
        Pose bad = poses[4];
        bad.joints[3].position.x() = std::nan("");
        capture::PoseBvhRecorder r(path, 1.0 / 60.0);
        for (int i = 0; i < 10; ++i)
            QVERIFY(r.push(i == 4 ? bad : poses[size_t(i)], dims));
        QString why;
        QVERIFY2(r.finish(&why), qPrintable(why));
        QCOMPARE(r.framesWritten(), std::int64_t(9));
        QCOMPARE(r.framesDropped(), std::int64_t(1));
        poses.erase(poses.begin() + 4);
        QCOMPARE(rstripLines(readAll(path)), rstripLines(batchText(poses, 1.0 / 60.0, dims)));
    }

    // The node in a real graph (bat-paper.kgraph), offline: every frame arrives (the node
    // waits for the writer), and the file is the batch export of the probed poses.
    void nodeInAGraphWritesEveryFrame()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("bat.bvh");
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(graph("bat-paper.kgraph"), doc).ok);
        QString why;
        const NodeId writer = doc.addNode("body.bvh_writer", "bvh", &why);
        QVERIFY2(writer != kInvalidNode, qPrintable(why));
        QVERIFY(doc.setParam(writer, "file", path, &why));
        QVERIFY(doc.connectPorts({doc.findNode("pose"), "pose", writer, "pose"}).ok());
        QVERIFY(doc.connectPorts({doc.findNode("performer"), "body", writer, "body"}).ok());
        ProbeSet probes;
        auto poseRing = probes.add(doc.findNode("pose"), "pose", typeId<Pose>(), 1024);
        auto bodyRing = probes.add(doc.findNode("performer"), "body", typeId<body::BodyDimensions>(), 1024);
        const int frames = 500;
        {
            Compiler compiler;
            CompileResult compiled = compiler.compile(doc, &probes, PrepareContext{120.0});
            QVERIFY2(compiled.ok(), compiled.ok() ? "" : qPrintable(compiled.errors.first().message));
            Scheduler s;
            s.submit(std::move(compiled.plan));
            s.runOffline(frames, 120.0);
        }   // the plan (and the recorder) released: the file is complete
        std::vector<Pose> poses;
        poseRing->drain([&](std::int64_t, double, const void* v) { poses.push_back(*static_cast<const Pose*>(v)); });
        body::BodyDimensions dims;
        bodyRing->drain([&](std::int64_t, double, const void* v) { dims = *static_cast<const body::BodyDimensions*>(v); });
        QCOMPARE(int(poses.size()), frames);
        QVERIFY(QFile::exists(path));
        QCOMPARE(rstripLines(readAll(path)), rstripLines(batchText(poses, 1.0 / 120.0, dims)));
    }

    // A recompile (a new plan) keeps recording into the same file.
    void adoptedRecorderKeepsTheTake()
    {
        QTemporaryDir tmp;
        const QString path = tmp.filePath("adopt.bvh");
        const body::BodyDimensions dims;
        const std::vector<Pose> poses = turningPoses(dims, 80);
        auto b = std::make_unique<test::Harness>(registry_, "body.bvh_writer", QVariantMap{{"file", path}});
        {
            test::Harness a(registry_, "body.bvh_writer", QVariantMap{{"file", path}});
            QVERIFY(a.configured());
            a.in<body::BodyDimensions>(1) = dims;
            for (int i = 0; i < 50; ++i) {
                a.in<Pose>(0) = poses[size_t(i)];
                a.run(i);
            }
            QCOMPARE(a.out<Scalar>(0), 50.0);
            b->node().adoptState(a.node());
        }   // the old instance goes with the old plan: no file yet, nothing truncated
        QVERIFY(!QFile::exists(path));
        b->in<body::BodyDimensions>(1) = dims;
        for (int i = 50; i < 80; ++i) {
            b->in<Pose>(0) = poses[size_t(i)];
            b->run(i);
        }
        QCOMPARE(b->out<Scalar>(0), 80.0);
        b.reset();
        QCOMPARE(rstripLines(readAll(path)), rstripLines(batchText(poses, 1.0 / 60.0, dims)));
    }

    void nodeWithoutAFileRefusesToConfigure()
    {
        test::Harness h(registry_, "body.bvh_writer");
        QVERIFY(!h.configured());
    }

private:
    NodeRegistry registry_;
};

QTEST_GUILESS_MAIN(TstBvhRecorder)
#include "tst_bvh_recorder.moc"
