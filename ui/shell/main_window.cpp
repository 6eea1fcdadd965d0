#include "main_window.h"

#include "recording.h"

#include "calibration_dialog.h"
#include "problems_panel.h"
#include "transport.h"
#include "undo_routing.h"

#include "ui/viewport/viewport_panel.h"

#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "graph/playback.h"
#include "graph/node_registry.h"
#include "ui/canvas/graph_scene.h"
#include "ui/canvas/graph_view.h"
#include "ui/canvas/palette_panel.h"
#include "ui/inspector/inspector.h"
#include "ui/scopes/scope_panel.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>
#include <QPainter>
#include <QTimer>
#include <QToolBar>

#include <algorithm>

namespace kg::ui {
namespace {

// The platform's bindings of `key`, or `fallback` where it has none.
QList<QKeySequence> shortcutsOr(QKeySequence::StandardKey key, const QKeySequence& fallback)
{
    QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    if (keys.isEmpty())
        keys << fallback;
    return keys;
}

} // namespace


MainWindow::MainWindow(const NodeRegistry& registry, EditorOptions options, QWidget* parent)
    : QMainWindow(parent), registry_(registry), options_(std::move(options)), doc_(registry)
{
    setObjectName(QStringLiteral("kinegraphMainWindow"));
    if (options_.settingsFile.isEmpty())
        settings_ = std::make_unique<QSettings>(QStringLiteral("Kinegraph"), QStringLiteral("kinegraph"));
    else
        settings_ = std::make_unique<QSettings>(options_.settingsFile, QSettings::IniFormat);
    autosave_ = std::make_unique<Autosave>(doc_, options_.recoveryDir.isEmpty() ? Autosave::defaultDirectory() : options_.recoveryDir);
    autosave_->setIntervalMs(options_.autosaveMs);

    scene_ = new GraphScene(doc_, this);
    scene_->setShippedDataDir(QDir(options_.examplesDir).absoluteFilePath(QStringLiteral("..")));   // examples/
    view_ = new GraphView(scene_, this);
    calibration_ = new PerformerCalibration(doc_, this);
    setCentralWidget(view_);
    new UndoRouting(this);   // Ctrl+Z reaches the document's stack from every committed field
    transport_ = new Transport(this);
    // Record writes into "recordings" beside the graph file (Documents/Kinegraph/recordings unsaved).
    transport_->setRecordFolder([this] { return Recording::defaultFolder(path_); });
    // The user's Play or Record arms the graph's outputs (opening a file disarms them).
    transport_->setUserStartHook([this] { armOutputs(); });
    QObject::connect(transport_, &Transport::recordingFailed, this,
                     [this](const QString& message) { error(tr("Record"), message); });
    QObject::connect(transport_, &Transport::stateChanged, this, &MainWindow::updateStatusBar);
    buildDocks();
    makeRuntime();
    buildMenus();

    statusLabel_ = new QLabel(this);
    statusLabel_->setObjectName(QStringLiteral("statusLabel"));
    statusBar()->addPermanentWidget(statusLabel_);

    QObject::connect(doc_.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    QObject::connect(doc_.undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateTitle);
    QObject::connect(scene_, &QGraphicsScene::selectionChanged, this, &MainWindow::selectionChanged);
    QObject::connect(scene_, &GraphScene::messageShown, problems_, &ProblemsPanel::log);
    QObject::connect(autosave_.get(), &Autosave::failed, problems_, &ProblemsPanel::log);

    resize(1500, 920);
    hadGeometry_ = restoreGeometry(settings().value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings().value(QStringLiteral("window/state")).toByteArray());
    updateTitle();
    updateStatusBar();
}

MainWindow::~MainWindow()
{
    transport_->setRuntime(nullptr);   // stop the run (and its recording) before the runtime goes
    QObject::disconnect(transport_, nullptr, this, nullptr);   // ~Transport's stop() must not reach this half-destroyed window
    // The document's views are children, which ~QWidget deletes only after this
    // class's members -- doc_ among them -- are gone (a scene disconnecting from a
    // destroyed document crashed tst_ui_shell once): delete them while it lives.
    delete calibration_;   // joins its worker
    calibration_ = nullptr;
    delete view_;
    view_ = nullptr;
    delete scene_;
    scene_ = nullptr;
    delete inspector_;
    inspector_ = nullptr;
    delete scopes_;
    scopes_ = nullptr;
    delete problems_;
    problems_ = nullptr;
}

QSettings& MainWindow::settings() { return *settings_; }

void MainWindow::showAsLastTime()
{
    if (hadGeometry_)
        show();
    else
        showMaximized();
}

void MainWindow::error(const QString& title, const QString& message)
{
    problems_->log(message);
    if (options_.showError)
        options_.showError(title, message);
    else
        QMessageBox::warning(this, title, message);
}

// ---- building ---------------------------------------------------------------------------------

QImage MainWindow::screenshot()
{
    QImage image = grab().toImage();
    QPainter p(&image);
    for (ViewportPanel* v : viewports_)
        if (v->isVisible() && v->window() == this)   // docked here (floating ones are their own windows)
            p.drawImage(v->mapTo(this, QPoint(0, 0)), v->snapshot());
    return image;
}

QDockWidget* MainWindow::addViewport()
{
    const int n = int(viewports_.size());
    auto* panel = new ViewportPanel(doc_, this);
    viewports_.push_back(panel);
    auto* d = new QDockWidget(n == 0 ? tr("Viewport") : tr("Viewport %1").arg(n + 1), this);
    d->setObjectName(n == 0 ? QStringLiteral("viewportDock") : QStringLiteral("viewportDock%1").arg(n + 1));
    d->setWidget(panel);
    addDockWidget(Qt::RightDockWidgetArea, d);
    if (n > 0) {   // a later one floats beside the window until the user docks it
        d->setAttribute(Qt::WA_DeleteOnClose);
        QObject::connect(d, &QObject::destroyed, this, [this, panel] { viewports_.removeOne(panel); });
        d->setFloating(true);
        d->resize(520, 420);
    }
    return d;
}

void MainWindow::buildDocks()
{
    auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    palette_ = new PalettePanel(registry_, this);
    dock(tr("Palette"), QStringLiteral("paletteDock"), palette_, Qt::LeftDockWidgetArea);
    QObject::connect(palette_, &PalettePanel::typeActivated, this, [this](const QString& type) {
        scene_->addNodeAt(type, view_->mapToScene(view_->viewport()->rect().center()));
    });
    inspector_ = new Inspector(doc_, this);
    dock(tr("Inspector"), QStringLiteral("inspectorDock"), inspector_, Qt::RightDockWidgetArea);
    QDockWidget* viewportDock = addViewport();
    splitDockWidget(viewportDock, findChild<QDockWidget*>(QStringLiteral("inspectorDock")), Qt::Vertical);
    // The side columns run the window's full height (the inspector is not squeezed
    // above the bottom panels); the bottom panels sit under the canvas only.
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    problems_ = new ProblemsPanel(doc_, this);
    QDockWidget* problemsDock = dock(tr("Problems and Log"), QStringLiteral("problemsDock"), problems_, Qt::BottomDockWidgetArea);
    QObject::connect(problems_, &ProblemsPanel::nodeActivated, this, [this](NodeId id) {
        scene_->selectNodes({id});
        view_->frameSelected();
    });
    scopes_ = new ScopePanel(doc_, this);
    tabifyDockWidget(problemsDock, dock(tr("Scopes"), QStringLiteral("scopeDock"), scopes_, Qt::BottomDockWidgetArea));
    problemsDock->raise();
    QObject::connect(scopes_, &ScopePanel::message, problems_, &ProblemsPanel::log);
    QObject::connect(calibration_, &PerformerCalibration::message, problems_, &ProblemsPanel::log);
    for (const QString& line : options_.startupLog)
        problems_->log(line);
    QObject::connect(view_, &GraphView::calibrateRequested, this, [this](NodeId node) { calibratePerformer(node); });
    QObject::connect(view_, &GraphView::fragmentPasted, this, &MainWindow::disarmPastedWriters);
    QObject::connect(view_, &GraphView::showInScopeRequested, this, [this](NodeId node, const QString& port) {
        QString why;
        if (scopes_->showInScope(node, port, &why))
            findChild<QDockWidget*>(QStringLiteral("scopeDock"))->raise();
        else
            problems_->log(why);
    });
    // First-run sizes, once the window has its size (a saved layout replaces them),
    // and the graph framed in the canvas as it is then.
    QTimer::singleShot(0, this, [this, problemsDock] {
        if (settings().value(QStringLiteral("window/state")).isNull()) {
            // Room for a scope in the tab beside it: its plot at the height it asks for.
            resizeDocks({problemsDock}, {std::max(220, scopes_->sizeHint().height())}, Qt::Vertical);
            resizeDocks({findChild<QDockWidget*>(QStringLiteral("paletteDock")),
                         findChild<QDockWidget*>(QStringLiteral("inspectorDock"))},
                        {230, 420}, Qt::Horizontal);
            resizeDocks({findChild<QDockWidget*>(QStringLiteral("viewportDock")),
                         findChild<QDockWidget*>(QStringLiteral("inspectorDock"))},
                        {height() * 9 / 20, height() * 11 / 20}, Qt::Vertical);   // the inspector's rows visible
        }
        // Once the docks have their sizes (the next pass of the event loop).
        QTimer::singleShot(0, view_, [this] { view_->frameAll(); });
    });
    auto* bar = new QToolBar(tr("Transport"), this);
    bar->setObjectName(QStringLiteral("transportToolBar"));
    transportBar_ = new TransportBar(*transport_, bar);
    bar->addWidget(transportBar_);
    addToolBar(Qt::TopToolBarArea, bar);
}

void MainWindow::makeRuntime()
{
    runtime_ = std::make_unique<GraphRuntime>(doc_, options_.rateOverride);
    runtime_->setStatusInterval(options_.statusIntervalMs);
    inspector_->setRuntime(runtime_.get());
    scopes_->setRuntime(runtime_.get());
    QObject::connect(runtime_.get(), &GraphRuntime::compileFailed, this, [this](const QList<CompileError>& errors) {
        scene_->setCompileErrors(errors);
        problems_->setCompileErrors(errors);
    });
    for (auto signal : {&GraphRuntime::compiled, &GraphRuntime::upToDate})
        QObject::connect(runtime_.get(), signal, this, [this] {
            scene_->setCompileErrors({});
            problems_->setCompileErrors({});
        });
    QObject::connect(runtime_.get(), &GraphRuntime::statusChanged, this, [this] {
        scene_->setStatus(runtime_->status());
        problems_->setStatus(runtime_->status());
        transportBar_->refresh();
        updateStatusBar();
    });
    QObject::connect(runtime_.get(), &GraphRuntime::rateChanged, this, [this](double hz) {
        problems_->log(tr("graph rate %1 Hz").arg(hz, 0, 'g', 6));
        updateStatusBar();
    });
    // Stop completed the writers' files; one that could not be written is said here.
    QObject::connect(&runtime_->playback(), &Playback::outputsFinished, this, [this](const QStringList& errors) {
        for (const QString& e : errors)
            problems_->log(tr("output not written: %1").arg(e));
    });
    transport_->setRuntime(runtime_.get());
    runtime_->requestCompile();
}

void MainWindow::setRate(double rate)
{
    QString why;
    if (!runtime_->setRate(rate, &why))
        error(tr("Graph rate"), why);
}

QString MainWindow::defaultExample() const { return QDir(options_.examplesDir).filePath(QLatin1String(kDefaultExample)); }

void MainWindow::documentReplaced(bool wasPlaying)
{
    for (ViewportPanel* v : viewports_)
        v->forgetFrame();
    transportBar_->refresh();
    updateStatusBar();
    if (wasPlaying)
        transport_->play();
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newGraph);
    file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open graph"), QFileInfo(path_).absolutePath(),
                                                          tr("Kinegraph graphs (*.kgraph);;All files (*)"));
        if (!path.isEmpty())
            openFile(path);
    });
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    examplesMenu_ = file->addMenu(tr("&Examples"));
    file->addSeparator();
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    QAction* saveAsAction = file->addAction(tr("Save &As…"), this, [this] {
        // The dialog opens in the folder it proposes (Documents/Kinegraph for a bundled
        // example), so it must exist.
        const QString start = saveAsStart();
        QDir().mkpath(QFileInfo(start).absolutePath());
        const QString path = QFileDialog::getSaveFileName(this, tr("Save graph"), start, tr("Kinegraph graphs (*.kgraph)"));
        if (!path.isEmpty())
            saveAs(path.endsWith(QLatin1String(".kgraph")) ? path : path + QStringLiteral(".kgraph"));
    });
    file->addAction(tr("Re&vert"), this, &MainWindow::revert);
    file->addSeparator();
    // Save As and Quit have no binding in some platform themes (Windows' scheme, which
    // offscreen and a bare X session use): Ctrl+Shift+S and Ctrl+Q there, as on GNOME/KDE.
    saveAsAction->setShortcuts(shortcutsOr(QKeySequence::SaveAs, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcuts(shortcutsOr(QKeySequence::Quit, QKeySequence(Qt::CTRL | Qt::Key_Q)));
    refillRecentMenu();
    refillExamplesMenu();

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    QAction* redo = doc_.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    for (QAction* a : {view_->cutAction(), view_->copyAction(), view_->pasteAction(), view_->duplicateAction(),
                       view_->deleteAction()})
        edit->addAction(a);
    edit->addSeparator();
    for (QAction* a : {view_->renameAction(), view_->bypassAction(), view_->commentAction()})
        edit->addAction(a);
    edit->addSeparator();
    for (QAction* a : {view_->collapseAction(), view_->explodeAction(), view_->enterAction(), view_->leaveAction()})
        edit->addAction(a);

    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    viewMenu->addAction(view_->frameAllAction());
    viewMenu->addAction(view_->frameSelectedAction());
    QAction* cook = viewMenu->addAction(tr("Show &Cook Times"));
    cook->setCheckable(true);
    cook->setObjectName(QStringLiteral("showCookTimes"));
    QObject::connect(cook, &QAction::toggled, scene_, &GraphScene::setShowCookTimes);
    viewMenu->addSeparator();
    QAction* newViewport = viewMenu->addAction(tr("New &Viewport"), this, [this] { addViewport(); });
    newViewport->setObjectName(QStringLiteral("newViewport"));
    newViewport->setToolTip(tr("Another 3D view (of the same or another pose channel)"));
    for (QDockWidget* d : findChildren<QDockWidget*>())
        viewMenu->addAction(d->toggleViewAction());

    QMenu* run = menuBar()->addMenu(tr("&Run"));
    QAction* play = run->addAction(tr("&Play / Pause"), transport_, &Transport::togglePlay);
    play->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space));
    run->addAction(tr("&Stop"), transport_, &Transport::stop);
    QAction* step = run->addAction(tr("Step &Frame"), transport_, &Transport::step);
    step->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Right));
    QMenu* rates = run->addMenu(tr("Graph &Rate"));
    for (double r : {30.0, 60.0, 120.0, 240.0}) {
        QAction* a = rates->addAction(QStringLiteral("%1 Hz").arg(r), this, [this, r] { setRate(r); });
        a->setCheckable(true);
        QObject::connect(rates, &QMenu::aboutToShow, a, [this, a, r] { a->setChecked(runtime_ && runtime_->rate() == r); });
    }
    // What the graph is for: its regression and model nodes are checked against it
    // (graph/graph_context.h). Saved in the file as "sport"; one undo step.
    QMenu* sports = run->addMenu(tr("Graph S&port"));
    sports->setObjectName(QStringLiteral("sportMenu"));
    sports->setToolTipsVisible(true);
    for (const QString& sport : {QString(), QStringLiteral("sword"), QStringLiteral("bat"), QStringLiteral("golf")}) {
        QAction* a = sports->addAction(sport.isEmpty() ? tr("None declared") : sport, this, [this, sport] { doc_.setSport(sport); });
        a->setCheckable(true);
        a->setToolTip(sport.isEmpty() ? tr("Regression sets of any sport are accepted")
                                      : tr("A regression set for another sport is a problem on its node"));
        QObject::connect(sports, &QMenu::aboutToShow, a, [this, a, sport] { a->setChecked(doc_.sport() == sport); });
    }
}

// ---- status -------------------------------------------------------------------------------------

QString MainWindow::statusText() const
{
    if (!runtime_)
        return {};
    const auto status = runtime_->status();
    int problems = 0;
    if (status)
        for (const NodeStatus& s : status->nodes)
            problems += s.problem.isEmpty() ? 0 : int(s.problem.count(QLatin1Char('\n'))) + 1;   // one per line
    problems += int(runtime_->lastErrors().size());
    const double lastMs = status ? status->lastFrameNs / 1e6 : 0.0;
    const double maxMs = status ? status->maxFrameNs / 1e6 : 0.0;
    const QString recording = transport_->recordingInfo()->statusText();
    return (recording.isEmpty() ? QString() : recording + QStringLiteral("   "))
        + tr("%1 Hz%2   frame %3 ms (max %4)   dropped %5   %6 problem(s)")
        .arg(transport_->frameRate(), 0, 'f', 0)
        .arg(transport_->live() ? tr(" (device)") : QString())
        .arg(lastMs, 0, 'f', 3)
        .arg(maxMs, 0, 'f', 3)
        .arg(status ? status->lateFrames : 0)
        .arg(problems);
}

void MainWindow::updateStatusBar()
{
    if (statusLabel_)
        statusLabel_->setText(statusText());
}

void MainWindow::selectionChanged()
{
    const QList<NodeId> sel = scene_->selectedNodes();
    inspector_->setNode(sel.size() == 1 ? sel.first() : kInvalidNode);
}

// ---- performer ---------------------------------------------------------------------------------

bool MainWindow::calibratePerformer(NodeId node)
{
    CalibrationSettings settings;
    CalibrationJob defaults;
    NodeId performer = kInvalidNode;
    QString why;
    if (!calibration_->makeJob(node, settings, &defaults, &performer, &why)) {
        problems_->log(tr("Calibrate Performer: %1").arg(why));
        return false;
    }
    settings.outPath = defaults.outPath;
    const bool hasBody = !defaults.baseBodyPath.isEmpty();
    const bool go = options_.askCalibration ? options_.askCalibration(&settings, hasBody) : askCalibrationSettings(this, &settings, hasBody);
    if (!go)
        return false;
    if (!calibration_->start(node, settings, &why)) {
        problems_->log(tr("Calibrate Performer: %1").arg(why));
        return false;
    }
    findChild<QDockWidget*>(QStringLiteral("problemsDock"))->raise();
    return true;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    settings().setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings().setValue(QStringLiteral("window/state"), saveState());
    settings().sync();
    transport_->stop();
    forgetRecovery();   // saved or discarded: nothing is left to recover
    event->accept();
}

} // namespace kg::ui
