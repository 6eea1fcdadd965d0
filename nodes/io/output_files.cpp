#include "output_files.h"

#include "body/skeleton.h"
#include "io/bounded_file.h"

#include <QFile>
#include <QFileInfo>
#include <QMutex>
#include <QSet>

#include <atomic>

namespace kg::nodes {
namespace {

struct Consent {
    QMutex mutex;
    QSet<QString> paths;   // absolute, cleaned
    bool all = false;
};

Consent& consent()
{
    static Consent c;
    return c;
}

QString key(const QString& path) { return QFileInfo(path).absoluteFilePath(); }

std::atomic<bool> g_armed{true};

// The names after ROOT/JOINT in a BVH's HIERARCHY, up to MOTION (at most 64 KB read).
QStringList bvhJointNames(QFile& f)
{
    QStringList names;
    const QByteArray head = f.read(64 * 1024);
    const QList<QByteArray> lines = head.split('\n');
    if (lines.isEmpty() || lines.first().trimmed() != "HIERARCHY")
        return {};
    for (const QByteArray& raw : lines) {
        const QByteArray line = raw.trimmed();
        if (line == "MOTION")
            break;
        if (line.startsWith("ROOT ") || line.startsWith("JOINT "))
            names << QString::fromUtf8(line.mid(line.indexOf(' ') + 1).trimmed());
    }
    return names;
}

QStringList kinegraphJointNames()
{
    QStringList names;
    for (int j = 0; j < body::kJointCount; ++j)
        names << QString::fromLatin1(body::jointName(body::Joint(j)));
    return names;
}

QString formatName(OutputFormat format) { return format == OutputFormat::Bvh ? QStringLiteral("BVH") : QStringLiteral("take"); }

} // namespace

void allowOverwriting(const QString& path)
{
    Consent& c = consent();
    const QMutexLocker lock(&c.mutex);
    c.paths.insert(key(path));
}

void allowOverwritingAll(bool allow)
{
    Consent& c = consent();
    const QMutexLocker lock(&c.mutex);
    c.all = allow;
}

bool overwriteAllowed(const QString& path)
{
    Consent& c = consent();
    const QMutexLocker lock(&c.mutex);
    return c.all || c.paths.contains(key(path));
}

void clearOverwriteConsent()
{
    Consent& c = consent();
    const QMutexLocker lock(&c.mutex);
    c.paths.clear();
    c.all = false;
}

void setGraphOutputsArmed(bool armed) { g_armed.store(armed); }
bool graphOutputsArmed() { return g_armed.load(); }

std::optional<OutputFormat> writerFormat(const QString& typeName)
{
    if (typeName == QLatin1String("body.bvh_writer"))
        return OutputFormat::Bvh;
    if (typeName == QLatin1String("io.take_recorder"))
        return OutputFormat::Take;
    return std::nullopt;
}

bool wouldReplaceForeignFile(const QString& path, OutputFormat format)
{
    const QFileInfo file(path);
    return file.isFile() && file.size() > 0 && !isKinegraphFile(path, format) && !overwriteAllowed(path);
}

bool isKinegraphFile(const QString& path, OutputFormat format)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    if (format == OutputFormat::Take)
        return f.readLine(64).startsWith("# kinegraph-take ");
    const QStringList names = bvhJointNames(f);
    return !names.isEmpty() && names == kinegraphJointNames();
}

bool checkOutputFile(const QString& path, OutputFormat format, QString* error)
{
    const QFileInfo file(path);
    const QFileInfo folder(file.absolutePath());
    const QString what = formatName(format);
    QString why;
    if (!folder.exists())
        why = QStringLiteral("cannot write the %1: the folder %2 does not exist").arg(what, folder.filePath());
    else if (!folder.isDir())
        why = QStringLiteral("cannot write the %1: %2 is not a folder").arg(what, folder.filePath());
    else if (!folder.isWritable())
        why = QStringLiteral("cannot write the %1: the folder %2 is not writable").arg(what, folder.filePath());
    else if (file.isDir())
        why = QStringLiteral("cannot write the %1: it is a folder").arg(what);
    else if (wouldReplaceForeignFile(path, format))
        why = QStringLiteral("exists and is not a %1 file Kinegraph wrote; refused, so it is not replaced (choose another "
                             "file, or allow replacing it: kinegraph-cli --overwrite, or pick it in the editor)")
                  .arg(what);
    if (why.isEmpty())
        return true;
    *error = QStringLiteral("file: %1: %2").arg(io::quoteInput(path, 200), why);
    return false;
}

} // namespace kg::nodes
