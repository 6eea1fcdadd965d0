// Autosave and crash recovery for one editor window's document.
//
// While the document has unsaved changes, every interval (default 30 s) the graph is
// written (graph file format, atomically) to this process's recovery file in
// `directory`: recovery-<pid>.kgraph, beside recovery-<pid>.json naming the file the
// user was editing ("source", empty for a new graph) and the time. Saving, reverting
// or discarding the changes removes both; so does a clean exit (the destructor).
//
// After a crash (the process killed, so the files stay), the next editor finds them
// with pending(): recoveries whose process is no longer alive. The user restores one
// (load the recovery file, keep `source` as the path, the document stays unsaved) or
// declines (discard() removes it). A recovery of a process still running (another
// editor window) is never offered.
//
// Thread: GUI thread. The document must outlive the Autosave.
#pragma once

#include <QDateTime>
#include <QObject>
#include <QTimer>

namespace kg {
class GraphDocument;
}

namespace kg::ui {

struct Recovery {
    QString graphFile;   // the recovery graph to load
    QString metaFile;
    QString source;      // the file the user was editing; empty for an unsaved new graph
    QDateTime savedAt;
    qint64 pid = 0;
};

class Autosave : public QObject {
    Q_OBJECT
public:
    Autosave(GraphDocument& doc, QString directory, QObject* parent = nullptr);
    ~Autosave() override;   // a clean exit leaves no recovery behind

    void setIntervalMs(int ms);
    int intervalMs() const { return timer_.interval(); }
    void setSourcePath(const QString& path) { source_ = path; }
    // Writes now if the document has unsaved changes not yet written; removes the
    // recovery when it has none. Returns false (and *error) when the write failed.
    bool autosaveNow(QString* error = nullptr);
    // The user saved, reverted or discarded: nothing to recover.
    void clear();
    QString recoveryFile() const;
    bool hasRecovery() const;
    QString directory() const { return dir_; }

    // Recoveries left by editors that are no longer running, newest first.
    static QList<Recovery> pending(const QString& directory);
    static void discard(const Recovery& recovery);
    // The default directory: <AppDataLocation>/recovery, or $KINEGRAPH_RECOVERY_DIR.
    static QString defaultDirectory();

signals:
    void autosaved(const QString& file);
    void failed(const QString& message);

private:
    GraphDocument& doc_;
    QString dir_;
    QString source_;
    QTimer timer_;
    int writtenIndex_ = -1;   // undo index last written; -1: nothing written
};

} // namespace kg::ui
