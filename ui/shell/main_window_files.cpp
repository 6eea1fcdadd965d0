// MainWindow's files: New, Open, Save, Save As (the folder it starts in), Revert, the
// recovery of a crashed session, Open Recent and the Examples menu (main_window.h).
#include "main_window.h"

#include "transport.h"
#include "problems_panel.h"

#include "ui/canvas/graph_view.h"
#include "ui/viewport/viewport_panel.h"

#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "graph/playback.h"
#include "graph/json_file.h"
#include "nodes/io/output_files.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QSettings>
#include <QStandardPaths>

#include <algorithm>

namespace kg::ui {
namespace {

constexpr int kMaxRecent = 10;

// What an example is, from its first comment box (every bundled example opens with
// one saying so): the first clause for the menu, the whole text for the tooltip.
// Empty when the file has none or does not read.
QString exampleDescription(const QString& path)
{
    QJsonDocument json;
    QString why;
    if (!readJsonFile(path, &json, &why))
        return {};
    const QJsonArray comments = json.object().value(QLatin1String("layout")).toObject().value(QLatin1String("comments")).toArray();
    return comments.isEmpty() ? QString() : comments.first().toObject().value(QLatin1String("text")).toString().simplified();
}

QString firstClause(const QString& text)
{
    qsizetype end = text.size();
    for (const QChar stop : {QChar(':'), QChar('('), QChar('.'), QChar(';')})
        if (const qsizetype i = text.indexOf(stop); i > 0)
            end = std::min(end, i);
    QString clause = text.left(end).trimmed();
    if (clause.size() > 60)
        clause = clause.left(57).trimmed() + QStringLiteral("…");
    return clause;
}

} // namespace

// ---- files ---------------------------------------------------------------------------------------

void MainWindow::forgetRecovery()
{
    restoredUnsaved_ = false;
    autosave_->clear();
    if (!adopted_.graphFile.isEmpty())
        Autosave::discard(adopted_);
    adopted_ = {};
}

bool MainWindow::isDirty() const { return restoredUnsaved_ || !doc_.undoStack()->isClean(); }

void MainWindow::updateTitle()
{
    const QString name = path_.isEmpty() ? tr("untitled.kgraph") : QFileInfo(path_).fileName();
    setWindowTitle(QStringLiteral("%1[*] — Kinegraph").arg(name));
    setWindowModified(isDirty());
}

bool MainWindow::maybeSave()
{
    if (!isDirty())
        return true;
    const QString question = tr("%1 has unsaved changes. Save them?")
                                 .arg(path_.isEmpty() ? tr("The new graph") : QFileInfo(path_).fileName());
    const QMessageBox::StandardButton answer = options_.askSaveChanges
        ? options_.askSaveChanges(question)
        : QMessageBox::question(this, tr("Unsaved changes"), question,
                                QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Save)
        return save();
    return true;
}

void MainWindow::setCurrentFile(const QString& path)
{
    path_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    calibration_->setGraphPath(path_);
    autosave_->setSourcePath(path_);
    if (!path_.isEmpty())
        addRecent(path_);
    updateTitle();
}

void MainWindow::newGraph()
{
    if (!maybeSave())
        return;
    const bool wasPlaying = transport_->playing();
    transport_->stop();
    doc_.clear();
    doc_.setBaseDirectory({});
    forgetRecovery();
    setCurrentFile({});
    documentReplaced(wasPlaying);
}

bool MainWindow::loadInto(const QString& path, const QString& sourcePath)
{
    // Load into a scratch document: a file that does not load leaves the user's
    // graph as it was. What loaded then moves into the document as it was read
    // (the graph file round-trips exactly), so the file is read once.
    GraphDocument scratch(registry_);
    const GraphLoadResult check = loadGraph(path, scratch);
    if (!check.ok) {
        error(tr("Cannot open"), check.errorText());
        return false;
    }
    for (const GraphFileIssue& w : check.warnings)
        problems_->log(w.text());
    const bool wasPlaying = transport_->playing();
    transport_->stop();
    const GraphLoadResult r = loadGraphFromJson(graphToJson(scratch), path, doc_);
    // Relative file parameters resolve against the graph's own folder (a new graph's
    // recovery: the working directory, as before the crash).
    doc_.setBaseDirectory(sourcePath.isEmpty() ? QString() : QFileInfo(sourcePath).absolutePath());
    problems_->log(tr("opened %1%2").arg(sourcePath.isEmpty() ? path : sourcePath,
                                          wasPlaying ? tr(": playing from the start") : QString()));
    view_->frameAll();
    // Opening a graph never starts a write: its writers wait for the user's Play or
    // Record (armOutputs), whether or not it plays at once.
    nodes::setGraphOutputsArmed(false);
    runtime_->requestCompile();
    documentReplaced(wasPlaying);
    return r.ok;
}

namespace {

// The format node `id` writes when it is an enabled writer (nodes/io/output_files.h).
std::optional<nodes::OutputFormat> enabledWriterFormat(const GraphDocument& doc, NodeId id)
{
    const NodeTypeInfo* t = doc.typeOf(id);
    const std::optional<nodes::OutputFormat> format = t ? nodes::writerFormat(t->typeName) : std::nullopt;
    if (!format || !doc.paramValue(id, QStringLiteral("enabled")).toBool())
        return std::nullopt;
    return format;
}

} // namespace

void MainWindow::disarmPastedWriters(const QList<NodeId>& ids)
{
    QStringList writers;
    for (NodeId id : ids)
        if (enabledWriterFormat(doc_, id))
            writers << doc_.node(id)->name;
    if (writers.isEmpty())
        return;
    // Disarmed before the paste's compile configures them (the compile is queued).
    nodes::setGraphOutputsArmed(false);
    problems_->log(tr("pasted %1: not writing until you press Play or Record").arg(writers.join(QStringLiteral(", "))));
}

void MainWindow::armOutputs()
{
    const QString graph = path_.isEmpty() ? tr("this graph") : QFileInfo(path_).fileName();
    const bool newRun = !runtime_->playback().running();   // from stopped, not a resume from pause
    bool allowed = false;
    QList<QPair<NodeId, QString>> writers;   // enabled writers and their files, for the run's log
    for (NodeId id : doc_.nodeIds()) {
        const std::optional<nodes::OutputFormat> format = enabledWriterFormat(doc_, id);
        if (!format)
            continue;
        const QString file = resolveFilePath(doc_.paramValue(id, QStringLiteral("file")).toString(), doc_.baseDirectory());
        if (!file.isEmpty())
            writers.append({id, file});
        if (file.isEmpty() || !nodes::wouldReplaceForeignFile(file, *format))
            continue;
        const QString question = tr("The node '%1' of %2 would replace %3, which Kinegraph did not write. Replace it?")
                                     .arg(doc_.node(id)->name, graph, file);
        const bool replace = options_.askOverwrite
            ? options_.askOverwrite(question)
            : QMessageBox::question(this, tr("Replace a file?"), question, QMessageBox::Yes | QMessageBox::No, QMessageBox::No)
                == QMessageBox::Yes;
        if (replace) {
            allowed = true;
            nodes::allowOverwriting(file);
            problems_->log(tr("%1 may replace %2 (you allowed it)").arg(doc_.node(id)->name, file));
        }
    }
    const bool wasArmed = nodes::graphOutputsArmed();
    if (!wasArmed || allowed) {
        nodes::setGraphOutputsArmed(true);
        if (!wasArmed)
            problems_->log(tr("outputs on: the graph's writers write from this run"));
        runtime_->reloadAll();   // the writers configure again, armed (and allowed)
        runtime_->sync();        // so the run's first frame is written
    }
    // Each run's writes are said with their full paths before its first frame, except
    // a writer the compile refused (its error says why instead).
    if (!newRun)
        return;
    for (const auto& [id, file] : writers) {
        const bool refused = std::any_of(runtime_->lastErrors().begin(), runtime_->lastErrors().end(),
                                         [id = id](const CompileError& e) { return e.node == id; });
        if (!refused)
            problems_->log(tr("%1 writes %2").arg(doc_.node(id)->name, QFileInfo(file).absoluteFilePath()));
    }
}

bool MainWindow::openFile(const QString& path)
{
    if (!maybeSave())
        return false;
    if (!loadInto(path, path))
        return false;
    forgetRecovery();
    setCurrentFile(path);
    return true;
}

bool MainWindow::save()
{
    if (path_.isEmpty()) {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save graph"), {}, tr("Kinegraph graphs (*.kgraph)"));
        return !path.isEmpty() && saveAs(path);
    }
    return saveAs(path_);
}

QString MainWindow::saveAsStart() const
{
    const QString name = path_.isEmpty() ? QStringLiteral("untitled.kgraph") : QFileInfo(path_).fileName();
    const QString examples = QFileInfo(options_.examplesDir).canonicalFilePath();
    const QString folder = path_.isEmpty() ? QString() : QFileInfo(QFileInfo(path_).absolutePath()).canonicalFilePath();
    const bool bundled = !folder.isEmpty() && (folder == examples || !QFileInfo(folder).isWritable());
    if (!path_.isEmpty() && !bundled)
        return path_;
    // A bundled example (or a folder the user cannot write): the user's own folder.
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return QDir(documents.isEmpty() ? QDir::homePath() : documents).filePath(QStringLiteral("Kinegraph/") + name);
}

bool MainWindow::saveAs(const QString& path)
{
    QString why;
    int rebased = 0;
    QDir().mkpath(QFileInfo(path).absolutePath());
    if (!saveGraph(path, doc_, &why, &rebased)) {
        error(tr("Cannot save"), why);
        return false;
    }
    forgetRecovery();
    problems_->log(rebased > 0 ? tr("saved %1 (%2 file path(s) rebased onto its folder)").arg(path).arg(rebased)
                               : tr("saved %1").arg(path));
    setCurrentFile(path);
    return true;
}

bool MainWindow::revert()
{
    if (path_.isEmpty() || !isDirty())
        return false;
    const QMessageBox::StandardButton answer = options_.askSaveChanges
        ? options_.askSaveChanges(tr("Discard your changes and reload %1?").arg(QFileInfo(path_).fileName()))
        : QMessageBox::question(this, tr("Revert"), tr("Discard your changes and reload %1?").arg(QFileInfo(path_).fileName()),
                                QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer != QMessageBox::Discard)
        return false;
    if (!loadInto(path_, path_))
        return false;
    forgetRecovery();
    updateTitle();
    return true;
}

bool MainWindow::offerRecovery()
{
    const QList<Recovery> found = Autosave::pending(autosave_->directory());
    for (const Recovery& r : found) {
        const bool restore = options_.askRestore
            ? options_.askRestore(r)
            : QMessageBox::question(this, tr("Recover unsaved work"),
                                    tr("Kinegraph did not close normally. Restore the unsaved changes to %1 from %2?")
                                        .arg(r.source.isEmpty() ? tr("a new graph") : r.source,
                                             QLocale().toString(r.savedAt.toLocalTime(), QLocale::ShortFormat)),
                                    QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes)
                == QMessageBox::Yes;
        if (!restore) {
            Autosave::discard(r);
            continue;
        }
        if (!loadInto(r.graphFile, r.source)) {
            Autosave::discard(r);
            continue;
        }
        adopted_ = r;   // kept until saved or discarded: a second crash offers it again
        restoredUnsaved_ = true;
        path_ = r.source;
        autosave_->setSourcePath(path_);
        updateTitle();
        // The others (older) are not offered in the same start.
        return true;
    }
    return false;
}

QStringList MainWindow::recentFiles() const { return settings_->value(QStringLiteral("files/recent")).toStringList(); }

void MainWindow::addRecent(const QString& path)
{
    QStringList list = recentFiles();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent)
        list.removeLast();
    settings().setValue(QStringLiteral("files/recent"), list);
    refillRecentMenu();
}

void MainWindow::refillRecentMenu()
{
    if (!recentMenu_)
        return;
    recentMenu_->clear();
    for (const QString& path : recentFiles())
        recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { openFile(path); })->setToolTip(path);
    recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

void MainWindow::refillExamplesMenu()
{
    examplesMenu_->clear();
    const QDir dir(options_.examplesDir);
    examplesMenu_->setToolTipsVisible(true);
    for (const QFileInfo& fi : dir.entryInfoList({QStringLiteral("*.kgraph")}, QDir::Files, QDir::Name)) {
        const QString description = exampleDescription(fi.absoluteFilePath());
        const QString label = description.isEmpty() ? fi.completeBaseName()
                                                    : QStringLiteral("%1 — %2").arg(fi.completeBaseName(), firstClause(description));
        QAction* a = examplesMenu_->addAction(label, this, [this, path = fi.absoluteFilePath()] { openFile(path); });
        a->setObjectName(fi.completeBaseName());
        a->setToolTip(description.isEmpty() ? fi.absoluteFilePath() : description + QStringLiteral("\n\n") + fi.absoluteFilePath());
    }
    examplesMenu_->setEnabled(!examplesMenu_->isEmpty());
}

} // namespace kg::ui
