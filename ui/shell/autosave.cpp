#include "autosave.h"

#include "graph/graph_document.h"
#include "graph/graph_file.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>
#include <csignal>
#include <cerrno>

namespace kg::ui {
namespace {

bool processAlive(qint64 pid)
{
    if (pid <= 0)
        return false;
    return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

bool writeAtomically(const QString& path, const QByteArray& bytes, QString* error)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace

Autosave::Autosave(GraphDocument& doc, QString directory, QObject* parent)
    : QObject(parent), doc_(doc), dir_(std::move(directory))
{
    timer_.setInterval(30000);
    QObject::connect(&timer_, &QTimer::timeout, this, [this] {
        QString why;
        if (!autosaveNow(&why))
            emit failed(why);
    });
    timer_.start();
}

Autosave::~Autosave() { clear(); }

void Autosave::setIntervalMs(int ms) { timer_.start(std::max(ms, 10)); }

QString Autosave::recoveryFile() const
{
    return QDir(dir_).filePath(QStringLiteral("recovery-%1.kgraph").arg(QCoreApplication::applicationPid()));
}

bool Autosave::hasRecovery() const { return QFile::exists(recoveryFile()); }

bool Autosave::autosaveNow(QString* error)
{
    QUndoStack* undo = doc_.undoStack();
    if (undo->isClean()) {
        clear();
        return true;
    }
    if (writtenIndex_ == undo->index() && hasRecovery())
        return true;   // nothing new since the last write
    if (!QDir().mkpath(dir_)) {
        if (error)
            *error = QStringLiteral("%1: cannot create the recovery folder").arg(dir_);
        return false;
    }
    const QString graph = recoveryFile();
    QString meta = graph;
    meta.replace(QStringLiteral(".kgraph"), QStringLiteral(".json"));
    const QJsonObject info{{"source", source_},
                           {"savedAt", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
                           {"pid", QCoreApplication::applicationPid()}};
    if (!writeAtomically(graph, graphToJson(doc_), error)
        || !writeAtomically(meta, QJsonDocument(info).toJson(QJsonDocument::Indented), error))
        return false;
    writtenIndex_ = undo->index();
    emit autosaved(graph);
    return true;
}

void Autosave::clear()
{
    QString meta = recoveryFile();
    meta.replace(QStringLiteral(".kgraph"), QStringLiteral(".json"));
    QFile::remove(recoveryFile());
    QFile::remove(meta);
    writtenIndex_ = -1;
}

QList<Recovery> Autosave::pending(const QString& directory)
{
    QList<Recovery> out;
    const QDir dir(directory);
    for (const QFileInfo& fi : dir.entryInfoList({QStringLiteral("recovery-*.json")}, QDir::Files)) {
        QFile f(fi.absoluteFilePath());
        if (!f.open(QIODevice::ReadOnly) || f.size() > (1 << 20))
            continue;
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        Recovery r;
        r.metaFile = fi.absoluteFilePath();
        r.graphFile = dir.filePath(fi.completeBaseName() + QStringLiteral(".kgraph"));
        r.source = o.value("source").toString();
        r.savedAt = QDateTime::fromString(o.value("savedAt").toString(), Qt::ISODate);
        r.pid = o.value("pid").toInteger();
        if (!QFile::exists(r.graphFile) || r.pid == QCoreApplication::applicationPid() || processAlive(r.pid))
            continue;
        out.append(r);
    }
    std::sort(out.begin(), out.end(), [](const Recovery& a, const Recovery& b) { return a.savedAt > b.savedAt; });
    return out;
}

void Autosave::discard(const Recovery& recovery)
{
    QFile::remove(recovery.graphFile);
    QFile::remove(recovery.metaFile);
}

QString Autosave::defaultDirectory()
{
    const QString env = qEnvironmentVariable("KINEGRAPH_RECOVERY_DIR");
    if (!env.isEmpty())
        return env;
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("recovery"));
}

} // namespace kg::ui
