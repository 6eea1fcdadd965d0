// kinegraph-cli format: rewrite graph files in the canonical form, the bytes the
// editor saves (graphToJson: Qt's indented JSON, 4 spaces, keys sorted), so that
// opening and saving a file in the editor changes nothing.
//
// Every file is loaded (loadGraph) before any is written: a file that does not load
// stops the command with the loader's message and nothing is written. Loader
// warnings (an unknown type while its plugin is not loaded: kept as it is) go to
// stderr and the file is formatted as the editor would save it. A node saved with an
// older typeVersion is written upgraded, as the editor saves it. Unchanged files are
// not touched. stdout lists the files that were (or, with --check, are) not
// canonical, one path a line.
#include "cli_commands.h"
#include "cli_common.h"

#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "io/bounded_file.h"

#include <QCommandLineParser>
#include <QFile>

#include <cstdio>
#include <memory>
#include <vector>

namespace kg::cli {

int formatCommand(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription("Rewrite graph files in the canonical form the editor saves (loaded and saved again: "
                                "Qt's indented JSON, keys sorted). Prints the files that were not canonical.");
    p.addHelpOption();
    p.addPositionalArgument("graphs", "The .kgraph files.", "FILE.kgraph...");
    p.addOption({"check", "Write nothing: list the files that are not canonical, and exit 1 if there is one."});
    p.addOption({"plugins", "Also load node plugins from this folder (repeatable).", "DIR"});
    if (!p.parse(args))
        throw CliError{QStringLiteral("format: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    const QStringList paths = p.positionalArguments();
    if (paths.isEmpty())
        throw CliError{QStringLiteral("format: expected one or more FILE.kgraph (try format --help)"), 2};

    NodeRegistry registry;
    setUpRegistry(registry, p.values("plugins"));
    struct Graph {
        QString path;
        std::unique_ptr<GraphDocument> doc;
    };
    std::vector<Graph> stale;   // the files whose bytes are not the canonical ones
    for (const QString& path : paths) {
        auto doc = std::make_unique<GraphDocument>(registry);
        try {
            loadGraphOrThrow(path, *doc, QStringLiteral("format: "), UnknownTypes::Keep);
        } catch (CliError& e) {
            e.message += QStringLiteral(" (nothing written)");
            throw;
        }
        QByteArray bytes;
        QString why;
        if (!io::readBoundedFile(path, io::FileKind::Graph, &bytes, &why))   // it loaded a moment ago
            throw CliError{QStringLiteral("format: %1 (nothing written)").arg(why)};
        if (bytes != graphToJson(*doc))
            stale.push_back({path, std::move(doc)});
    }
    for (Graph& g : stale) {
        if (!p.isSet("check")) {
            QString why;
            if (!saveGraph(g.path, *g.doc, &why))
                throw CliError{QStringLiteral("format: %1").arg(why)};
        }
        std::printf("%s\n", g.path.toLocal8Bit().constData());
    }
    std::fflush(stdout);
    return p.isSet("check") && !stale.empty() ? 1 : 0;
}

} // namespace kg::cli
