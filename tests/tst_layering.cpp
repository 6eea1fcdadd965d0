// The layers include only downwards (docs/architecture.md, "Layers and targets"):
// runs/ (the runners every front end shares) includes neither ui/ nor app/; ui/
// includes no app/ (the editor calls runs/ itself; nothing is injected from main);
// app/ includes ui/ only where it is the editor (app/kinegraph/) or renders with the
// viewport's offscreen renderer (cli_render.cpp); the benches measure the libraries
// through runs/, not app/, except the benchmark of the `fit` command itself. Read
// from the source tree, so a new include that breaks a rule fails here by name.
#include <QDirIterator>
#include <QProcess>
#include <QFile>
#include <QRegularExpression>
#include <QTest>

namespace {

// "file: #include "x"" for every include in `dir` (recursive) whose path starts with
// one of `banned`, except in files whose path relative to the source root is in `allowed`.
QStringList offending(const QString& dir, const QStringList& banned, const QStringList& allowed = {})
{
    const QString root = QStringLiteral(KG_SOURCE_DIR "/");
    static const QRegularExpression include(QStringLiteral("^\\s*#\\s*include\\s+\"([^\"]+)\""),
                                            QRegularExpression::MultilineOption);
    QStringList out;
    QDirIterator it(root + dir, {QStringLiteral("*.h"), QStringLiteral("*.cpp")}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        const QString rel = path.mid(root.size());
        if (std::any_of(allowed.begin(), allowed.end(), [&](const QString& a) { return rel.startsWith(a); }))
            continue;
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            continue;
        const QString text = QString::fromUtf8(f.readAll());
        for (auto m = include.globalMatch(text); m.hasNext();) {
            const QString target = m.next().captured(1);
            for (const QString& b : banned)
                if (target.startsWith(b))
                    out << QStringLiteral("%1: #include \"%2\"").arg(rel, target);
        }
    }
    return out;
}

} // namespace

class TestLayering : public QObject {
    Q_OBJECT

private slots:
    void runsIncludesNoFrontEnd()
    {
        const QStringList bad = offending(QStringLiteral("runs"), {QStringLiteral("ui/"), QStringLiteral("app/")});
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join('\n')));
    }

    void uiIncludesNoApp()
    {
        const QStringList bad = offending(QStringLiteral("ui"), {QStringLiteral("app/")});
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join('\n')));
    }

    void appIncludesUiOnlyInTheEditorAndRender()
    {
        const QStringList bad = offending(QStringLiteral("app"), {QStringLiteral("ui/")},
                                          {QStringLiteral("app/kinegraph/"), QStringLiteral("app/cli_render.cpp")});
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join('\n')));
    }

    void benchesMeasureThroughRuns()
    {
        const QStringList bad = offending(QStringLiteral("bench"), {QStringLiteral("app/")}, {QStringLiteral("bench/fit_bench.cpp")});
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join('\n')));
    }

    // The nodes know no tracker vendor: a device publishes poses in Kinegraph's axes
    // and its capabilities (devices/live_tracker.h).
    void nodesKnowNoTrackerVendor()
    {
        const QStringList bad = offending(QStringLiteral("nodes"), {QStringLiteral("devices/polhemus/")});
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join('\n')));
    }

    // The engine a node plugin links (kg_graph, libkinegraph-graph.so) needs QtCore and
    // not QtGui: the document and its undo stack are kg_model's, which only the host
    // links.
    void thePluginsEngineNeedsNoQtGui()
    {
        QProcess readelf;
        readelf.start(QStringLiteral("readelf"), {QStringLiteral("-d"), QStringLiteral(KG_BINARY_DIR "/graph/libkinegraph-graph.so")});
        QVERIFY2(readelf.waitForStarted(5000), "readelf (binutils, tools/setup-debian.sh) is not installed");
        QVERIFY(readelf.waitForFinished(10000));
        const QString out = QString::fromUtf8(readelf.readAllStandardOutput());
        QVERIFY2(out.contains(QLatin1String("libQt6Core")), qPrintable(out));
        QVERIFY2(!out.contains(QLatin1String("libQt6Gui")), qPrintable(out));
        QVERIFY2(!out.contains(QLatin1String("libQt6Widgets")), qPrintable(out));
        // And no engine source includes the document's side.
        const QStringList engine = {QStringLiteral("graph/compiler.cpp"), QStringLiteral("graph/graph_snapshot.cpp"),
                                    QStringLiteral("graph/node.h"), QStringLiteral("graph/node_spec.h")};
        for (const QString& f : engine) {
            QFile file(QStringLiteral(KG_SOURCE_DIR "/") + f);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QVERIFY2(!file.readAll().contains("graph_document.h"), qPrintable(f));
        }
    }

    void theEngineIncludesNoHigherLayer()
    {
        const QStringList bad = offending(QStringLiteral("graph"), {QStringLiteral("nodes/"), QStringLiteral("runs/"), QStringLiteral("ui/"),
                                                                    QStringLiteral("app/"), QStringLiteral("devices/")});
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join('\n')));
        const QStringList nodes = offending(QStringLiteral("nodes"), {QStringLiteral("runs/"), QStringLiteral("ui/"), QStringLiteral("app/")});
        QVERIFY2(nodes.isEmpty(), qPrintable(nodes.join('\n')));
    }
};

QTEST_GUILESS_MAIN(TestLayering)
#include "tst_layering.moc"
