// Acceptance of the BVH we write by Blender's own importer (Debian's blender, run
// headless with tools/blender_import_bvh.py): a real graph (bat-paper.kgraph) records
// its pose with a body.bvh_writer node; Blender must import it with our 17 joints
// as bones, every frame, and put every bone's head where the pose put the joint.
// Skipped, saying so, where blender is not installed (tools/setup-debian.sh
// installs it, so CI runs it).
#include "body/body_value.h"
#include "body/skeleton.h"
#include "graph/compiler.h"
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "graph/probe.h"
#include "graph/scheduler.h"
#include "nodes/builtin_library.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;

class TstBlenderImport : public QObject {
    Q_OBJECT

private slots:
    void blenderImportsWhatTheWriterNodeRecords()
    {
        const QString blender = QStandardPaths::findExecutable("blender");
        if (blender.isEmpty())
            QSKIP("blender is not installed (tools/setup-debian.sh installs it)");

        NodeRegistry registry;
        nodes::registerBuiltinNodes(registry);
        QTemporaryDir tmp;
        const QString bvh = tmp.filePath("bat.bvh");
        GraphDocument doc(registry);
        QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/bat-paper.kgraph", doc).ok);
        QString why;
        const NodeId writer = doc.addNode("body.bvh_writer", "bvh", &why);
        QVERIFY2(writer != kInvalidNode, qPrintable(why));
        QVERIFY(doc.setParam(writer, "file", bvh, &why));
        QVERIFY(doc.connectPorts({doc.findNode("pose"), "pose", writer, "pose"}).ok());
        QVERIFY(doc.connectPorts({doc.findNode("performer"), "body", writer, "body"}).ok());
        ProbeSet probes;
        auto ring = probes.add(doc.findNode("pose"), "pose", typeId<Pose>(), 512);
        const int frames = 240;
        {
            Compiler compiler;
            CompileResult compiled = compiler.compile(doc, &probes, PrepareContext{120.0});
            QVERIFY(compiled.ok());
            Scheduler s;
            s.submit(std::move(compiled.plan));
            s.runOffline(frames, 120.0);
        }
        std::vector<Pose> poses;
        ring->drain([&](std::int64_t, double, const void* v) { poses.push_back(*static_cast<const Pose*>(v)); });
        QCOMPARE(int(poses.size()), frames);

        const QString json = tmp.filePath("blender.json");
        const QList<int> check{1, 2, 61, 150, frames};   // Blender frames (1-based)
        QStringList args{"-b", "--factory-startup", "--python", KG_SOURCE_DIR "/tools/blender_import_bvh.py", "--", bvh, json};
        for (int f : check)
            args << QString::number(f);
        QProcess p;
        p.start(blender, args);
        QVERIFY2(p.waitForFinished(180000), "blender did not finish in 3 minutes");
        QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0,
                 qPrintable(QString::fromUtf8(p.readAllStandardError() + p.readAllStandardOutput()).right(2000)));

        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject r = QJsonDocument::fromJson(f.readAll()).object();
        QStringList bones;
        for (const QJsonValue& b : r.value("bones").toArray())
            bones << b.toString();
        QCOMPARE(bones.size(), body::kJointCount);
        for (int j = 0; j < body::kJointCount; ++j)
            QVERIFY2(bones.contains(QLatin1String(body::jointName(body::Joint(j)))), body::jointName(body::Joint(j)));
        QCOMPARE(r.value("frame_range").toArray()[0].toInt(), 1);
        QCOMPARE(r.value("frame_range").toArray()[1].toInt(), frames);

        double worst = 0.0;
        const QJsonObject byFrame = r.value("frames").toObject();
        for (int bf : check) {
            const QJsonObject heads = byFrame.value(QString::number(bf)).toObject();
            const Pose& pose = poses[size_t(bf - 1)];
            for (int j = 0; j < body::kJointCount; ++j) {
                const QJsonArray h = heads.value(QLatin1String(body::jointName(body::Joint(j)))).toArray();
                QCOMPARE(h.size(), 3);
                const Vec3 blenderHead(h[0].toDouble(), h[1].toDouble(), h[2].toDouble());
                const double err = (blenderHead - pose.joints[size_t(j)].position).norm();
                worst = std::max(worst, err);
                QVERIFY2(err < 1e-4, qPrintable(QStringLiteral("frame %1 joint %2: Blender %3 m from the pose")
                                                    .arg(bf).arg(QLatin1String(body::jointName(body::Joint(j))))
                                                    .arg(err)));
            }
        }
        qDebug("worst bone head vs pose joint: %.3g m", worst);
    }
};

QTEST_GUILESS_MAIN(TstBlenderImport)
#include "tst_blender_import.moc"
