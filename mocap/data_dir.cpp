#include "data_dir.h"

#include <QDir>
#include <QFileInfo>

namespace kg::mocap {

QString sharedMocapDir(const QString& sourceDir)
{
    const QStringList candidates{qEnvironmentVariable("KINEGRAPH_MOCAP_DIR"),
                                 sourceDir + QStringLiteral("/../shared/data/mocap")};
    for (const QString& dir : candidates)
        if (!dir.isEmpty() && QFileInfo::exists(dir + QStringLiteral("/SOURCES.md")))
            return QDir(dir).absolutePath();
    return {};
}

} // namespace kg::mocap
