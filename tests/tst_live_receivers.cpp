// The live protocols against receivers and senders that are not our code, on
// loopback ports: liblo's oscdump receives the VMC stream of the live example; a
// python3-liblo receiver rebuilds the body by forward kinematics over the VMC bones
// and matches Kinegraph's own joints; another turns the VRChat trackers' Unity Euler
// angles back into rotations and matches them; a python3-liblo sender replays a
// take's trackers into source.vmc_in and the pipeline gives the take's poses.
// Needs oscdump (liblo-tools) and /usr/bin/python3 with liblo (python3-liblo):
// tools/setup-debian.sh installs both.
#include "runs/graph_edit.h"
#include "runs/offline_run.h"
#include "graph/graph_file.h"
#include "graph/scheduler.h"
#include "net/udp_socket.h"
#include "graph/live_source.h"
#include "support/cli_process.h"
#include "support/test_nodes.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QTest>

#include <thread>

using namespace kg;

namespace {

const QString kLiveExample = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/live-vmc.kgraph");
const QString kScripts = QStringLiteral(KG_SOURCE_DIR "/tests/live");

int freePort()
{
    net::UdpReceiver r;
    QString err;
    return r.bind("127.0.0.1", 0, &err) ? r.port() : 0;
}

// True once something listens on the UDP port (binding it ourselves then fails).
bool waitForListener(int port, int ms)
{
    for (int i = 0; i < ms / 10; ++i) {
        net::UdpReceiver r;
        QString err;
        if (!r.bind("127.0.0.1", port, &err))
            return true;
        r.close();
        QThread::msleep(10);
    }
    return false;
}

bool waitForFile(const QString& path, int ms)
{
    for (int i = 0; i < ms / 10; ++i) {
        if (QFile::exists(path))
            return true;
        QThread::msleep(10);
    }
    return false;
}

void startPython(QProcess& p, const QString& script, const QStringList& args)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("PYTHONPATH", kScripts);
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start("/usr/bin/python3", QStringList{kScripts + "/" + script} + args);
}

QString csvNumber(double v) { return QString::number(v, 'g', 17); }

} // namespace

class TestLiveReceivers : public QObject {
    Q_OBJECT
    NodeRegistry registry_;
    QTemporaryDir tmp_;

    // Kinegraph's own poses (and foot frames) of `graph` over `frames` frames, as the
    // checks read them: time, 17 joints (p, q w x y z), the two foot frames' q.
    QString writeExpected(const QString& graph, int frames, double rate)
    {
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraph(graph, doc);
        if (!r.ok)
            return {};
        runs::GraphEditor(doc, graph).applySets({"vmc.enabled=false", "vrchat.enabled=false"});
        ProbeSet probes;
        auto pose = probes.add(doc.findNode("pose"), "pose", typeId<Pose>(), std::size_t(frames));
        auto left = probes.add(doc.findNode("feet"), "left_foot_frame", typeId<Transform>(), std::size_t(frames));
        auto right = probes.add(doc.findNode("feet"), "right_foot_frame", typeId<Transform>(), std::size_t(frames));
        Scheduler s;
        s.submit(test::compileOrFail(doc, &probes, rate));
        s.runOffline(frames, rate);
        std::vector<Pose> poses;
        std::vector<Transform> lf, rf;
        pose->drain([&](std::int64_t, double, const void* v) { poses.push_back(*static_cast<const Pose*>(v)); });
        left->drain([&](std::int64_t, double, const void* v) { lf.push_back(*static_cast<const Transform*>(v)); });
        right->drain([&](std::int64_t, double, const void* v) { rf.push_back(*static_cast<const Transform*>(v)); });
        if (int(poses.size()) != frames || int(lf.size()) != frames)
            return {};
        const QString path = tmp_.filePath(QStringLiteral("expected-%1.csv").arg(frames));
        QFile f(path);
        f.open(QIODevice::WriteOnly);
        f.write("time\n");
        for (int k = 0; k < frames; ++k) {
            QStringList row{csvNumber(k / rate)};
            for (int j = 0; j < 17; ++j) {
                const Transform& t = poses[size_t(k)].joints[size_t(j)];
                row << csvNumber(t.position.x()) << csvNumber(t.position.y()) << csvNumber(t.position.z())
                    << csvNumber(t.rotation.w()) << csvNumber(t.rotation.x()) << csvNumber(t.rotation.y())
                    << csvNumber(t.rotation.z());
            }
            for (const Transform* t : {&lf[size_t(k)], &rf[size_t(k)]})
                row << csvNumber(t->rotation.w()) << csvNumber(t->rotation.x()) << csvNumber(t->rotation.y())
                    << csvNumber(t->rotation.z());
            f.write(row.join(',').toUtf8() + "\n");
        }
        return path;
    }

private slots:
    void initTestCase()
    {
        test::registerTestNodes(registry_);
        QVERIFY(tmp_.isValid());
        QVERIFY2(QFile::exists("/usr/bin/oscdump"), "oscdump missing: bash tools/setup-debian.sh (liblo-tools)");
        QProcess py;
        py.start("/usr/bin/python3", {"-c", "import liblo"});
        QVERIFY(py.waitForFinished(20000));
        QVERIFY2(py.exitCode() == 0, "python3-liblo missing: bash tools/setup-debian.sh");
    }

    void oscdumpReceivesOneBundleAFrame()
    {
        const int port = freePort();
        QProcess dump;
        // To a file: a pipe nobody reads while the run goes would fill and stall it.
        const QString dumpPath = tmp_.filePath("oscdump.txt");
        dump.setStandardOutputFile(dumpPath);
        dump.start("/usr/bin/oscdump", {"-L", QString::number(port)});
        QVERIFY(dump.waitForStarted());
        QVERIFY(waitForListener(port, 10000));
        const int frames = 60;
        const test::CliResult r = test::runCli({"run", kLiveExample, "--frames", QString::number(frames), "--set",
                                                QStringLiteral("vmc.port=%1").arg(port), "--set", "vmc.max_datagram=65507",
                                                "--set", "vrchat.enabled=false"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("paced: real time at 60 Hz"), qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("stream: io.vmc_out udp 127.0.0.1:%1: %2 frames, %2 datagrams").arg(port).arg(frames)),
                 qPrintable(r.out));
        QThread::msleep(300);
        dump.terminate();
        QVERIFY(dump.waitForFinished(5000));
        QFile dumped(dumpPath);
        QVERIFY(dumped.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(dumped.readAll()).split('\n', Qt::SkipEmptyParts);
        QMap<QString, int> count;
        // oscdump prints each message with its packet's time tag: the messages of one
        // bundle share one, so runs of one time tag are the bundles.
        int bundles = 0;
        QString lastTag;
        for (const QString& line : lines) {
            const QStringList w = line.split(' ');
            QVERIFY2(w.size() >= 3, qPrintable(line));
            if (w[0] != lastTag)
                ++bundles;
            lastTag = w[0];
            if (w[1] == "/VMC/Ext/OK")
                QCOMPARE(bundles, count.value("/VMC/Ext/OK iiii") + 1);   // a frame starts a bundle
            ++count[w[1] + ' ' + w[2]];
        }
        qInfo("oscdump: %d lines, %d bundles, %d OK", int(lines.size()), bundles, count.value("/VMC/Ext/OK iiii"));
        QCOMPARE(bundles, frames);
        QCOMPARE(count.value("/VMC/Ext/OK iiii"), frames);
        QCOMPARE(count.value("/VMC/Ext/T f"), frames);
        QCOMPARE(count.value("/VMC/Ext/Root/Pos sfffffff"), frames);
        QCOMPARE(count.value("/VMC/Ext/Bone/Pos sfffffff"), frames * 16);
        QCOMPARE(count.value("/VMC/Ext/Tra/Pos sfffffff"), frames);   // the tool
        QCOMPARE(int(lines.size()), frames * 20);
        qInfo("oscdump: %d messages in %d frames", int(lines.size()), frames);
    }

    void vmcBonesRebuildTheBodyByForwardKinematics()
    {
        const int frames = 120;
        const QString expected = writeExpected(kLiveExample, frames, 60.0);
        QVERIFY(!expected.isEmpty());
        const int port = freePort();
        const QString ready = tmp_.filePath("vmc-ready");
        QProcess check;
        startPython(check, "vmc_fk_check.py",
                    {"--port", QString::number(port), "--frames", QString::number(frames), "--expected", expected,
                     "--foot-frames", "--ready", ready});
        QVERIFY(waitForFile(ready, 20000));
        const test::CliResult r = test::runCli({"run", kLiveExample, "--frames", QString::number(frames), "--set",
                                                QStringLiteral("vmc.port=%1").arg(port), "--set", "vrchat.enabled=false"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(check.waitForFinished(60000));
        const QString out = QString::fromUtf8(check.readAll());
        qInfo("%s", qPrintable(out.trimmed()));
        qInfo("%s", qPrintable(r.out.section("stream: ", 1).section('\n', 0, 0)));
        QVERIFY2(check.exitCode() == 0, qPrintable(out));
    }

    void vrchatTrackersMatchTheBody()
    {
        const int frames = 120;
        const QString expected = writeExpected(kLiveExample, frames, 60.0);
        QVERIFY(!expected.isEmpty());
        const int port = freePort();
        const QString ready = tmp_.filePath("vrc-ready");
        QProcess check;
        startPython(check, "vrchat_check.py",
                    {"--port", QString::number(port), "--frames", QString::number(frames), "--expected", expected,
                     "--trackers", "1,2,3,4,5,6,7,8,head", "--foot-frames", "--ready", ready});
        QVERIFY(waitForFile(ready, 20000));
        const test::CliResult r = test::runCli(
            {"run", kLiveExample, "--frames", QString::number(frames), "--set", "vmc.enabled=false", "--set",
             QStringLiteral("vrchat.port=%1").arg(port), "--set",
             "vrchat.trackers=hip,chest,left_foot,right_foot,left_knee,right_knee,left_elbow,right_elbow"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(check.waitForFinished(60000));
        const QString out = QString::fromUtf8(check.readAll());
        qInfo("%s", qPrintable(out.trimmed()));
        QVERIFY2(check.exitCode() == 0, qPrintable(out));
    }

    void vmcTrackersFromAnotherAppDriveThePipeline()
    {
        // The sword pipeline with its take node swapped for source.vmc_in (sender
        // clock), and the same pipeline on the take: poses equal, frame by frame.
        const QString sword = QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword.kgraph");
        const QString takeCsv = QStringLiteral(KG_SOURCE_DIR "/examples/takes/sword-02_07.csv");
        QFile in(sword);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject g = QJsonDocument::fromJson(in.readAll()).object();
        const int port = freePort();
        QJsonArray nodes;
        const QDir examples(KG_SOURCE_DIR "/examples/graphs");
        for (const QJsonValue& v : g["nodes"].toArray()) {
            QJsonObject n = v.toObject();
            if (n["name"] == "truth")
                continue;
            QJsonObject params = n["params"].toObject();
            for (const QString& key : params.keys())
                if (params[key].toString().startsWith("../"))
                    params[key] = examples.absoluteFilePath(params[key].toString());
            if (n["name"] == "take") {
                n["type"] = "source.vmc_in";
                params = QJsonObject{{"port", port}, {"clock", "sender"}, {"rate", 59.998800023999515}};
            }
            n["params"] = params;
            nodes.append(n);
        }
        QJsonArray links;
        for (const QJsonValue& v : g["links"].toArray()) {
            const QJsonObject l = v.toObject();
            const int from = l["from"].toObject()["node"].toInt(), to = l["to"].toObject()["node"].toInt();
            const QString port = l["from"].toObject()["port"].toString();
            if (to == 17 || from == 17 || (from == 1 && port != "shoulder" && port != "waist" && port != "tool"))
                continue;
            links.append(l);
        }
        g["nodes"] = nodes;
        g["links"] = links;
        QJsonObject layout = g["layout"].toObject();
        QJsonObject positions = layout["nodes"].toObject();
        positions.remove("17");
        layout["nodes"] = positions;
        layout.remove("subnetworks");   // its one group, "Truth ghost", holds node 17 alone
        g["layout"] = layout;
        const QString livePath = tmp_.filePath("sword-vmc-in.kgraph");
        QFile out(livePath);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(g).toJson());
        out.close();

        const int frames = 120;
        const double rate = 59.998800023999515;
        // The take, offline; a hair of start so each frame plays the take frame the
        // sender's clock names (k / rate may round below the take's own time).
        GraphDocument ref(registry_);
        QVERIFY(loadGraph(sword, ref).ok);
        runs::GraphEditor(ref, sword).applySets({"take.start=1e-7"});
        ProbeSet refProbes;
        auto refRing = refProbes.add(ref.findNode("pose"), "pose", typeId<Pose>(), frames);
        Scheduler s;
        s.submit(test::compileOrFail(ref, &refProbes, rate));
        s.runOffline(frames, rate);
        std::vector<Pose> expected;
        refRing->drain([&](std::int64_t, double, const void* v) { expected.push_back(*static_cast<const Pose*>(v)); });
        QCOMPARE(int(expected.size()), frames);

        // Live: source.vmc_in fed by python3-liblo.
        GraphDocument doc(registry_);
        const GraphLoadResult loaded = loadGraph(livePath, doc);
        QVERIFY2(loaded.ok, qPrintable(loaded.errorText()));
        ProbeSet probes;
        auto ring = probes.add(doc.findNode("pose"), "pose", typeId<Pose>(), 4 * 256);
        std::unique_ptr<Plan> plan = runs::compileForRun(doc, &probes, rate, livePath, runs::Mismatches::Refuse);
        LiveSource* live = findLiveSource(*plan);
        QVERIFY(live);
        QProcess sender;
        startPython(sender, "vmc_send_take.py",
                    {"--port", QString::number(port), "--take", takeCsv, "--frames", QString::number(frames), "--pace", "120"});
        std::vector<Pose> got;
        runs::OfflineRunOptions o;
        o.frames = frames;
        o.rate = rate;
        o.label = livePath;
        o.drain = [&] { ring->drain([&](std::int64_t, double, const void* v) { got.push_back(*static_cast<const Pose*>(v)); }); };
        const runs::OfflineRunResult result = runs::runPlanLive(std::move(plan), *live, o, 20.0);
        QVERIFY(sender.waitForFinished(30000));
        qInfo("%s; %s", sender.readAll().trimmed().constData(), qPrintable(result.liveStatus));
        QCOMPARE(int(got.size()), frames);
        double worstP = 0, worstQ = 0;
        for (int k = 0; k < frames; ++k)
            for (int j = 0; j < 17; ++j) {
                const Transform& a = got[size_t(k)].joints[size_t(j)];
                const Transform& b = expected[size_t(k)].joints[size_t(j)];
                worstP = std::max(worstP, (a.position - b.position).norm());
                worstQ = std::max(worstQ, 1.0 - std::abs(a.rotation.dot(b.rotation)));
            }
        qInfo("vmc_in vs the take: %d frames, max joint distance %.3g m, max 1 - |q.q'| %.3g", frames, worstP, worstQ);
        QVERIFY(worstP < 1e-4);
        QVERIFY(worstQ < 1e-8);
    }
};

QTEST_GUILESS_MAIN(TestLiveReceivers)
#include "tst_live_receivers.moc"
