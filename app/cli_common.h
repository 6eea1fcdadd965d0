// Shared pieces of kinegraph-cli's commands. Control (main) thread only.
#pragma once

#include "graph/graph_document.h"
#include "graph/node_registry.h"
#include "body/skeleton.h"

#include <QCommandLineParser>
#include <QStringList>

namespace kg::cli {

// Thrown by commands for any user-facing error: main prints "kinegraph-cli: <what>"
// on one line and exits with `code`.
struct CliError {
    QString message;
    int code = 1;
};

// Registry with the built-in nodes plus every plugin in $KINEGRAPH_PLUGIN_PATH
// (colon-separated folders) and in `extraDirs`. Plugin refusals are printed to
// stderr as warnings; the run goes on without them.
void setUpRegistry(NodeRegistry& registry, const QStringList& extraDirs);


void printErr(const QString& line);

// Loads a graph file into doc, printing its warnings to stderr; on failure throws
// CliError with the first error (file and JSON path) and how many more there were,
// prefixed by `context` when given ("format: ..."). A node of an unknown type is an
// error for the commands that run the graph (Refuse: one line naming it, its plugin
// not loaded) and a warning for `format`, which keeps it (Keep).
enum class UnknownTypes { Refuse, Keep };
void loadGraphOrThrow(const QString& path, GraphDocument& doc, const QString& context = {},
                      UnknownTypes unknown = UnknownTypes::Refuse);
bool stderrIsTerminal();

// --rate HZ as every command reads it (graph_rate.h): the option's value when given
// (refused with CliError, naming `command`, when it is not a graph rate), else the
// graph file's rate (GraphDocument::rate: its "rate", or the default).
double graphRateOption(const QCommandLineParser& p, const GraphDocument& doc, const QString& command);
// The same before a graph is loaded: the option's rate, or 0 when it is not given.
double graphRateOverride(const QCommandLineParser& p, const QString& command);
// The --rate option's help line, the same for every command.
QString graphRateHelp();

// Prints the body dimensions (lengths, offsets, grip, tool, ankle height, calibration
// swivels) to stdout, as convert, performer and calibrate report them.
void printBodyDimensions(const body::BodyDimensions& dims);

} // namespace kg::cli
