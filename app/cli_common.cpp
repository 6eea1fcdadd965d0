#include "cli_common.h"

#include "graph/graph_file.h"
#include "graph/plugin_loader.h"
#include "nodes/builtin_library.h"

#include <QProcessEnvironment>

#include <cstdio>
#include <unistd.h>

namespace kg::cli {

void loadGraphOrThrow(const QString& path, GraphDocument& doc, const QString& context)
{
    const GraphLoadResult load = loadGraph(path, doc);
    for (const GraphFileIssue& w : load.warnings)
        printErr(QStringLiteral("kinegraph-cli: warning: %1").arg(w.text()));
    if (load.ok)
        return;
    QString msg = load.errors.first().text();
    if (load.errors.size() > 1)
        msg += QStringLiteral(" (and %1 more errors)").arg(load.errors.size() - 1);
    throw CliError{context.isEmpty() ? msg : context + msg};
}

void printErr(const QString& line)
{
    std::fprintf(stderr, "%s\n", line.toLocal8Bit().constData());
}

bool stderrIsTerminal() { return ::isatty(2) == 1; }

void setUpRegistry(NodeRegistry& registry, const QStringList& extraDirs)
{
    nodes::registerBuiltinNodes(registry);
    QStringList dirs = qEnvironmentVariable("KINEGRAPH_PLUGIN_PATH").split(':', Qt::SkipEmptyParts);
    dirs << extraDirs;
    for (const QString& dir : dirs)
        for (const PluginLoadResult& r : loadNodePluginsFrom(dir, registry))
            if (!r.ok)
                printErr(QStringLiteral("kinegraph-cli: warning: %1").arg(r.error));
}

std::pair<QString, QString> splitDotted(const QString& text, const QString& what)
{
    const qsizetype dot = text.indexOf('.');
    if (dot <= 0 || dot == text.size() - 1)
        throw CliError{QStringLiteral("'%1' is not of the form %2").arg(text, what)};
    return {text.left(dot), text.mid(dot + 1)};
}

} // namespace kg::cli
