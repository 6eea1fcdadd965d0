#include "node_plugins.h"

#include "graph/node_registry.h"
#include "nodes/builtin_library.h"

namespace kg::runs {

QStringList nodePluginFolders(const QStringList& extraDirs)
{
    QStringList dirs = qEnvironmentVariable("KINEGRAPH_PLUGIN_PATH").split(QLatin1Char(':'), Qt::SkipEmptyParts);
    dirs << extraDirs;
    return dirs;
}

QList<PluginLoadResult> setUpNodeRegistry(NodeRegistry& registry, const QStringList& extraDirs)
{
    nodes::registerBuiltinNodes(registry);
    QList<PluginLoadResult> results;
    for (const QString& dir : nodePluginFolders(extraDirs))
        results << loadNodePluginsFrom(dir, registry);
    return results;
}

QString describe(const PluginLoadResult& result)
{
    if (!result.ok)
        return result.error;
    return QStringLiteral("loaded plugin %1 %2 (%3)").arg(result.libraryName, result.version, result.file);
}

} // namespace kg::runs
