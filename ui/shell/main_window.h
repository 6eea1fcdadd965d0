// The editor's main window: the canvas in the centre; palette, inspector, problems,
// scopes and the 3D viewport as docks (View > New Viewport adds more); File / Edit / View / Run
// menus; the transport bar; a status bar with the graph rate, last and max frame
// time, dropped (late) frames and the number of node problems.
//
// One window edits one GraphDocument for its whole life: opening a file validates it
// in a scratch document first, so a file that does not load leaves the user's work as
// it was. A GraphRuntime keeps the running plan in step with every edit (compiles off
// the GUI thread; a graph that does not compile keeps the last good plan running and
// its errors show on the nodes and in the problems panel). Dock layout, window
// geometry and recent files persist in QSettings. Autosave (ui/shell/autosave.h)
// writes a recovery file every 30 s while there are unsaved changes.
//
// Thread: GUI thread. The registry must outlive the window.
#pragma once

#include "autosave.h"
#include "performer_calibration.h"

#include "graph/graph_document.h"

#include <QMainWindow>
#include <QMessageBox>

#include <functional>
#include <memory>

class QDockWidget;
class QLabel;
class QMenu;
class QSettings;

namespace kg {
class GraphRuntime;
class NodeRegistry;
} // namespace kg

namespace kg::ui {

class GraphScene;
class GraphView;
class Inspector;
class PalettePanel;
class ProblemsPanel;
class ScopePanel;
class Transport;
class TransportBar;
class ViewportPanel;

// The example the editor opens when started with no file (README says so).
inline constexpr const char* kDefaultExample = "sword.kgraph";

struct EditorOptions {
    QString settingsFile;      // empty: the user's settings (QSettings "Kinegraph", "kinegraph")
    QString recoveryDir;       // empty: Autosave::defaultDirectory()
    QString examplesDir;       // the Examples menu lists its *.kgraph
    int autosaveMs = 30000;
    // A graph rate (graph_rate.h) overriding the documents' own (the editor's --rate);
    // 0: each graph runs at its file's rate. Choosing Run > Graph Rate drops it.
    double rateOverride = 0;
    int statusIntervalMs = 100;
    // Questions to the user; unset: a message box. Tests answer them.
    std::function<QMessageBox::StandardButton(const QString& question)> askSaveChanges;
    std::function<bool(const Recovery& recovery)> askRestore;
    std::function<void(const QString& title, const QString& message)> showError;
    // Calibrate Performer's settings (defaults in *settings; `hasBody`: the performer
    // has a body file, so no height is asked); false cancels. Unset: a dialog.
    std::function<bool(CalibrationSettings* settings, bool hasBody)> askCalibration;
    // Before the graph's outputs are armed (the user's Play or Record), for each writer
    // that would replace a file Kinegraph did not write: true replaces it. Unset: a
    // dialog naming the file, the node and the graph.
    std::function<bool(const QString& question)> askOverwrite;
    // Lines put in the log once the window is built: the node plugins loaded and
    // refused (runs/node_plugins.h), so a refusal is seen in the editor too.
    QStringList startupLog;
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(const NodeRegistry& registry, EditorOptions options = {}, QWidget* parent = nullptr);
    ~MainWindow() override;
    // Shows the window as it was left (its saved geometry), or maximised on a first
    // run (no saved geometry).
    void showAsLastTime();
    // The viewport panels, the docked one first.
    const QList<ViewportPanel*>& viewports() const { return viewports_; }
    // The window as the user sees it, the viewports' GL frames included (docs, tests).
    QImage screenshot();

    GraphDocument& document() { return doc_; }
    GraphRuntime* runtime() const { return runtime_.get(); }
    GraphScene* scene() const { return scene_; }
    GraphView* view() const { return view_; }
    Inspector* inspector() const { return inspector_; }
    ProblemsPanel* problems() const { return problems_; }
    ScopePanel* scopes() const { return scopes_; }
    Transport* transport() const { return transport_; }
    Autosave* autosave() const { return autosave_.get(); }
    QString currentFile() const { return path_; }
    bool isDirty() const;
    QString statusText() const;   // what the status bar shows

    // ---- files (each asks about unsaved changes where it would lose them) ---------------
    void newGraph();
    bool openFile(const QString& path);
    bool save();
    // Relative file parameters are rebased onto the new folder (saveGraph), so the
    // saved graph opens the same files; the log says how many.
    bool saveAs(const QString& path);
    // Where Save As's dialog starts: the graph's own file, or for a bundled example
    // (or a folder the user cannot write) Documents/Kinegraph/NAME.kgraph.
    QString saveAsStart() const;
    bool revert();
    QStringList recentFiles() const;
    // Offers each recovery left by a crashed editor (newest first); true when one was
    // restored. Declining removes it.
    bool offerRecovery();
    // The graph's rate (GraphRuntime::setRate: one undo step, saved with the graph):
    // playback, probes and scope histories run on.
    void setRate(double rate);
    // The example `kinegraph` opens with no file (kDefaultExample in examplesDir).
    QString defaultExample() const;
    // Calibrate Performer (the canvas's context menu on a tracker source or a
    // performer): the application provides the runner; without one the action says so.
    void setCalibrationRunner(CalibrationRunner runner) { calibration_->setRunner(std::move(runner)); }
    PerformerCalibration* calibration() const { return calibration_; }
    // Asks for the settings (options.askCalibration) and starts; false when cancelled
    // or it could not start (the reason is logged).
    bool calibratePerformer(NodeId node);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildMenus();
    void buildDocks();
    QDockWidget* addViewport();   // the first is docked; later ones (View > New Viewport) float
    void makeRuntime();
    // Every view forgets the previous graph (pose, duration, problems) before the new
    // one's first frame; playback goes on, from the start, if it was on.
    void documentReplaced(bool wasPlaying);
    bool maybeSave();   // false: the user cancelled
    // The work is saved, reverted or discarded: no recovery file of ours, and the one
    // restored at start (if any) is removed.
    void forgetRecovery();
    bool loadInto(const QString& path, const QString& sourcePath);
    // The user started the run: the graph's writers may write from now on, each file
    // that is not Kinegraph's own replaced only if the user says so
    // (nodes/io/output_files.h). Recompiles when it armed them.
    void armOutputs();
    // Pasted nodes include an enabled writer: the outputs wait for the next Play or
    // Record (before the paste's queued compile configures it).
    void disarmPastedWriters(const QList<NodeId>& ids);
    void setCurrentFile(const QString& path);
    void addRecent(const QString& path);
    void refillRecentMenu();
    void refillExamplesMenu();
    void updateTitle();
    void updateStatusBar();
    void selectionChanged();
    void error(const QString& title, const QString& message);
    QSettings& settings();

    const NodeRegistry& registry_;
    EditorOptions options_;
    std::unique_ptr<QSettings> settings_;
    GraphDocument doc_;
    std::unique_ptr<GraphRuntime> runtime_;
    std::unique_ptr<Autosave> autosave_;
    GraphScene* scene_ = nullptr;
    GraphView* view_ = nullptr;
    Inspector* inspector_ = nullptr;
    QList<ViewportPanel*> viewports_;
    PalettePanel* palette_ = nullptr;
    ProblemsPanel* problems_ = nullptr;
    ScopePanel* scopes_ = nullptr;
    Transport* transport_ = nullptr;
    PerformerCalibration* calibration_ = nullptr;
    TransportBar* transportBar_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* examplesMenu_ = nullptr;
    QLabel* statusLabel_ = nullptr;
    QString path_;
    bool hadGeometry_ = false;       // settings held a window geometry at start
    bool restoredUnsaved_ = false;   // restored from a recovery: unsaved though the stack is clean
    Recovery adopted_;               // the recovery restored, removed once saved or discarded
};

} // namespace kg::ui
