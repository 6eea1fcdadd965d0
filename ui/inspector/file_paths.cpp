#include "file_paths.h"

#include "graph/params.h"

#include <QDir>
#include <QFileInfo>

namespace kg::ui {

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
    return up <= kMaxRelativeUpSteps ? relative : absolute;
}

QString fileDialogStart(const QString& current, const QString& baseDirectory)
{
    if (!current.isEmpty()) {
        const QFileInfo file(resolveFilePath(current, baseDirectory));
        if (file.absoluteDir().exists())
            return file.absolutePath();
    }
    return baseDirectory.isEmpty() ? QDir::currentPath() : baseDirectory;
}

} // namespace kg::ui
