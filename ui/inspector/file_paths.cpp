#include "file_paths.h"

#include "graph/params.h"

#include <QDir>
#include <QFileInfo>

namespace kg::ui {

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
