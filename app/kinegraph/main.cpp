// kinegraph: the editor. `kinegraph [FILE.kgraph]`; with no file it opens the sword
// example and plays its bundled take, so a first-time user sees the pipeline run.
// Options: --rate HZ (run at this graph rate instead of the file's), --no-play, --screenshot PNG (render the
// window to PNG after --after-ms milliseconds, default 3000, and quit: docs and CI),
// --select NAME (select a node: the inspector shows it), --probe NODE.PORT (repeatable:
// show the port in the current scope), --screenshot-dock NAME (with --screenshot: the
// dock of that object name alone, floated at 1400 x 620, e.g. scopeDock), --viewport-camera
// front|side|top (the docked viewport's camera once its first pose is framed),
// --enter NAME (show the subnetwork of that name on the canvas, as I does), --plugins DIR
// (also load the node plugins in DIR, repeatable; $KINEGRAPH_PLUGIN_PATH's come first).
#include "graph/graph_rate.h"
#include "graph/node_registry.h"
#include "runs/node_plugins.h"
#include "ui/canvas/graph_scene.h"
#include "ui/canvas/graph_view.h"
#include "ui/canvas/subnet_item.h"
#include "ui/scopes/scope_panel.h"
#include "ui/shell/main_window.h"
#include "ui/shell/transport.h"
#include "ui/viewport/viewport_panel.h"
#include "ui/viewport/viewport_window.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <QTimer>

#include <cstdio>

namespace {

// The editor's look: Fusion with a dark palette, as DCC tools are.
void useDarkTheme()
{
    QApplication::setStyle(QStringLiteral("Fusion"));
    QPalette dark;
    dark.setColor(QPalette::Window, QColor(0x2a, 0x2b, 0x2f));
    dark.setColor(QPalette::WindowText, QColor(0xdd, 0xdf, 0xe4));
    dark.setColor(QPalette::Base, QColor(0x22, 0x23, 0x26));
    dark.setColor(QPalette::AlternateBase, QColor(0x2a, 0x2b, 0x2f));
    dark.setColor(QPalette::Text, QColor(0xdd, 0xdf, 0xe4));
    dark.setColor(QPalette::Button, QColor(0x33, 0x35, 0x3a));
    dark.setColor(QPalette::ButtonText, QColor(0xdd, 0xdf, 0xe4));
    dark.setColor(QPalette::Highlight, QColor(0xd9, 0x8a, 0x2b));
    dark.setColor(QPalette::HighlightedText, Qt::black);
    dark.setColor(QPalette::ToolTipBase, QColor(0x22, 0x23, 0x26));
    dark.setColor(QPalette::ToolTipText, QColor(0xdd, 0xdf, 0xe4));
    dark.setColor(QPalette::PlaceholderText, QColor(0x80, 0x84, 0x8c));
    QApplication::setPalette(dark);

}

// The editor's options (the header above).
struct EditorCommandLine {
    const QCommandLineOption rate{QStringLiteral("rate"), QStringLiteral("Graph rate in Hz instead of the graph file's (its \"rate\", default 60)."), QStringLiteral("HZ")};
    const QCommandLineOption noPlay{QStringLiteral("no-play"), QStringLiteral("Do not start playing.")};
    const QCommandLineOption shot{QStringLiteral("screenshot"), QStringLiteral("Render the window to PNG and quit."), QStringLiteral("PNG")};
    const QCommandLineOption after{QStringLiteral("after-ms"), QStringLiteral("Delay before --screenshot (default 3000)."), QStringLiteral("MS"), QStringLiteral("3000")};
    const QCommandLineOption select{QStringLiteral("select"), QStringLiteral("Select the node of this name (shown in the inspector)."), QStringLiteral("NAME")};
    const QCommandLineOption probe{QStringLiteral("probe"), QStringLiteral("Show NODE.PORT in the current scope (repeatable)."), QStringLiteral("NODE.PORT")};
    const QCommandLineOption shotDock{QStringLiteral("screenshot-dock"), QStringLiteral("With --screenshot: only this dock (object name), floated."), QStringLiteral("NAME")};
    const QCommandLineOption camera{QStringLiteral("viewport-camera"), QStringLiteral("The viewport's camera: front, side or top."), QStringLiteral("VIEW")};
    const QCommandLineOption enter{QStringLiteral("enter"), QStringLiteral("Show the subnetwork of this name on the canvas."), QStringLiteral("NAME")};
    const QCommandLineOption plugins{QStringLiteral("plugins"), QStringLiteral("Also load node plugins from this folder (repeatable; after $KINEGRAPH_PLUGIN_PATH's)."), QStringLiteral("DIR")};

    void addTo(QCommandLineParser& parser) const { parser.addOptions({rate, noPlay, shot, after, select, probe, shotDock, camera, enter, plugins}); }
};

// --select, --enter and --probe on the graph just opened; a name that is not there is
// said on stderr and skipped.
void applyStartupSelection(kg::ui::MainWindow& window, const QCommandLineParser& parser, const EditorCommandLine& o)
{
    const QCommandLineOption &select = o.select, &enter = o.enter, &probe = o.probe;
    if (parser.isSet(select)) {
        const kg::NodeId id = window.document().findNode(parser.value(select));
        if (id == kg::kInvalidNode)
            std::fprintf(stderr, "kinegraph: --select %s: no such node\n", qPrintable(parser.value(select)));
        else
            window.scene()->selectNodes({id});
    }
    if (parser.isSet(enter)) {
        int id = 0;
        for (const kg::LayoutSubnetwork& s : window.document().layout().subnetworks)
            if (s.name == parser.value(enter))
                id = s.id;
        if (kg::ui::SubnetItem* item = id ? window.scene()->subnetItem(id) : nullptr) {
            window.scene()->clearSelection();
            item->setSelected(true);
            window.view()->enterAction()->trigger();
        } else {
            std::fprintf(stderr, "kinegraph: --enter %s: no such subnetwork\n", qPrintable(parser.value(enter)));
        }
    }
    for (const QString& p : parser.values(probe)) {
        const qsizetype dot = p.indexOf('.');
        const kg::NodeId id = dot > 0 ? window.document().findNode(p.left(dot)) : kg::kInvalidNode;
        QString why = QStringLiteral("no such node");
        if (id == kg::kInvalidNode || !window.scopes()->showInScope(id, p.mid(dot + 1), &why))
            std::fprintf(stderr, "kinegraph: --probe %s: %s\n", qPrintable(p), qPrintable(why));
    }
}

// --viewport-camera: the docked viewport's camera preset once its first pose is framed.
// False (said on stderr) for a name that is not a preset.
bool scheduleViewportCamera(kg::ui::MainWindow& window, const QString& view)
{
    const QHash<QString, kg::ui::OrbitCamera::Preset> presets{{QStringLiteral("front"), kg::ui::OrbitCamera::Preset::Front},
                                                              {QStringLiteral("side"), kg::ui::OrbitCamera::Preset::Side},
                                                              {QStringLiteral("top"), kg::ui::OrbitCamera::Preset::Top}};
    if (!presets.contains(view)) {
        std::fprintf(stderr, "kinegraph: --viewport-camera %s: expected front, side or top\n", qPrintable(view));
        return false;
    }
    // After the first frames have come (the first pose is framed from the front).
    QTimer::singleShot(1500, &window, [&window, preset = presets.value(view)] {
        if (kg::ui::ViewportWindow* vp = window.viewports().first()->viewport())
            vp->setPreset(preset);
    });
    return true;
}

} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("kinegraph"));
    QApplication::setOrganizationName(QStringLiteral("Kinegraph"));
    QApplication::setApplicationVersion(QStringLiteral(KINEGRAPH_VERSION));
    useDarkTheme();

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Kinegraph editor: wire, run and change a capture pipeline."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("Graph to open (.kgraph)."), QStringLiteral("[FILE]"));
    const EditorCommandLine o;
    o.addTo(parser);
    parser.process(app);

    kg::NodeRegistry registry;
    kg::ui::EditorOptions options;
    // Refusals on stderr and in the log; the plugins loaded in the log only.
    for (const kg::PluginLoadResult& r : kg::runs::setUpNodeRegistry(registry, parser.values(o.plugins))) {
        if (!r.ok)
            std::fprintf(stderr, "kinegraph: warning: %s\n", qPrintable(r.error));
        options.startupLog << kg::runs::describe(r);
    }

    if (parser.isSet(o.rate)) {
        QString why;
        const std::optional<double> hz = kg::parseGraphRate(parser.value(o.rate), &why);
        if (!hz) {
            std::fprintf(stderr, "kinegraph: --rate: %s\n", qPrintable(why));
            return 2;
        }
        options.rateOverride = *hz;
    }
    options.examplesDir = qEnvironmentVariable("KINEGRAPH_EXAMPLES", QStringLiteral(KG_EXAMPLES_DIR));
    if (parser.isSet(o.shot)) {
        // A screenshot run never asks and never touches the user's settings or recoveries.
        options.settingsFile = QDir::temp().filePath(QStringLiteral("kinegraph-screenshot-settings.ini"));
        options.recoveryDir = QDir::temp().filePath(QStringLiteral("kinegraph-screenshot-recovery"));
        options.askSaveChanges = [](const QString&) { return QMessageBox::Discard; };
        options.askRestore = [](const kg::ui::Recovery&) { return false; };
        options.showError = [](const QString&, const QString& message) { std::fprintf(stderr, "kinegraph: %s\n", qPrintable(message)); };
    }

    kg::ui::MainWindow window(registry, options);
    if (parser.isSet(o.shot))
        window.show();   // the screenshot's size, whatever the screen
    else
        window.showAsLastTime();   // maximised on a first run
    const bool restored = !parser.isSet(o.shot) && window.offerRecovery();
    if (!restored) {
        const QStringList files = parser.positionalArguments();
        const QString file = files.isEmpty() ? window.defaultExample() : files.first();
        if (!window.openFile(file) && !files.isEmpty())
            std::fprintf(stderr, "kinegraph: cannot open %s\n", qPrintable(file));
    }
    applyStartupSelection(window, parser, o);
    QDockWidget* dock = nullptr;
    if (parser.isSet(o.shotDock)) {
        dock = window.findChild<QDockWidget*>(parser.value(o.shotDock));
        if (!dock) {
            std::fprintf(stderr, "kinegraph: --screenshot-dock %s: no such dock\n", qPrintable(parser.value(o.shotDock)));
            return 2;
        }
        dock->setFloating(true);
        dock->resize(1400, 620);
        dock->show();
        dock->raise();
    }
    if (parser.isSet(o.camera) && !scheduleViewportCamera(window, parser.value(o.camera)))
        return 2;
    if (!parser.isSet(o.noPlay))
        QTimer::singleShot(0, &window, [&window] { window.transport()->play(); });

    if (parser.isSet(o.shot)) {
        const QString png = parser.value(o.shot);
        QTimer::singleShot(parser.value(o.after).toInt(), &window, [&window, png, dock] {
            const bool ok = (dock ? dock->grab().toImage() : window.screenshot()).save(png);
            std::fprintf(ok ? stdout : stderr, ok ? "kinegraph: wrote %s\n" : "kinegraph: cannot write %s\n", qPrintable(png));
            QApplication::exit(ok ? 0 : 1);
        });
    }
    return app.exec();
}
