#include "file_paths.h"

#include "graph_document.h"
#include "node_registry.h"
#include "params.h"
#include "resource_cache.h"

#include <QDir>
#include <QFileInfo>

namespace kg {

QString storedFilePath(const QString& chosen, const QString& baseDirectory)
{
    if (chosen.isEmpty())
        return chosen;
    const QString absolute = QDir::cleanPath(QFileInfo(QDir::fromNativeSeparators(chosen)).absoluteFilePath());
    if (baseDirectory.isEmpty())
        return absolute;
    const QDir base(QFileInfo(QDir::fromNativeSeparators(baseDirectory)).absoluteFilePath());
    const QString relative = QDir::cleanPath(base.relativeFilePath(absolute));
    if (QDir::isAbsolutePath(relative))   // another drive
        return absolute;
    int up = 0;
    for (const QString& part : relative.split(QLatin1Char('/')))
        if (part == QLatin1String(".."))
            ++up;
    // Near: a few steps up, and not up to the filesystem's root (/tmp/x and /work/y
    // share no folder: ../../work/y would break as soon as either moves).
    const int depth = int(QDir::cleanPath(base.absolutePath()).split(QLatin1Char('/'), Qt::SkipEmptyParts).size());
    return up <= kMaxRelativeUpSteps && up < depth ? relative : absolute;
}

QList<FilePathRebase> filePathRebases(const GraphDocument& doc, const QString& newDirectory)
{
    const QString oldBase = doc.baseDirectory().isEmpty() ? QDir::currentPath() : doc.baseDirectory();
    QList<FilePathRebase> out;
    for (NodeId id : doc.nodeIds()) {
        const NodeTypeInfo* type = doc.typeOf(id);
        if (!type)
            continue;
        const NodeRecord* record = doc.node(id);
        for (const ParamSpec& spec : type->params) {
            if (!spec.isFilePath || !record->params.contains(spec.name))
                continue;
            const QString value = record->params.value(spec.name).toString();
            if (value.isEmpty() || isMemoryResource(value) || !QDir::isRelativePath(value))
                continue;
            const QString rebased = storedFilePath(resolveFilePath(value, oldBase), newDirectory);
            if (rebased != value)
                out.append({id, spec.name, value, rebased});
        }
    }
    return out;
}

void applyFilePathRebases(GraphDocument& doc, const QList<FilePathRebase>& rebases)
{
    for (const FilePathRebase& r : rebases)
        doc.applySetParam(r.node, r.param, r.to);
}

void moveToDirectory(GraphDocument& doc, const QString& newDirectory)
{
    const QString dir = QFileInfo(newDirectory).absoluteFilePath();
    applyFilePathRebases(doc, filePathRebases(doc, dir));
    doc.setBaseDirectory(dir);
}

} // namespace kg
