// kinegraph-cli calibrate: a performer's calibration from a still pose on a graph's
// tracker source (body/tracker_calibration.h): the window's mean tracker poses give
// the heading, the trunk trackers' rotation offsets and (with elbow / knee
// trackers) the calibration swivels, written over a base body (--height or --body).
// --graph-out saves the graph with its yaw state machines fixed on the heading.
#include "cli_commands.h"
#include "runs/calibration_run.h"
#include "cli_common.h"
#include "cli_run_options.h"
#include "runs/graph_edit.h"
#include "runs/source_capture.h"

#include "body/anthropometry.h"
#include "body/body_file.h"
#include "body/euler.h"
#include "body/tracker_calibration.h"

#include "graph/file_paths.h"
#include "graph/graph_file.h"
#include "graph/params.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace kg::cli {

using namespace kg::runs;   // the runners this command drives

namespace {

double number(const QCommandLineParser& p, const QString& option, const QString& what)
{
    return numberOption(p, option, what, QStringLiteral("calibrate"));
}

} // namespace

int calibrateCommand(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Calibrate a performer from a still pose: run GRAPH's tracker source (source.take or source.tracker) for "
        "--seconds from --start, average the valid tracker samples and write the body with the measured tracker "
        "rotation offsets and calibration swivels (elbow / knee trackers) over the base body. The stance "
        "assumption: the trunk segments upright, facing the heading the base body's offsets give them.");
    p.addHelpOption();
    p.addPositionalArgument("graph", "The .kgraph file with the tracker source.");
    addCaptureOptions(p, QStringLiteral("2"));
    p.addOption({"height", "Base body from this height (kinegraph-cli performer's ratios).", "M"});
    p.addOption({"body", "Base body file.", "BASE.json"});
    p.addOption({"set", "Override a parameter (repeatable).", "NODE.PARAM=VALUE"});
    p.addOption({"max-position-spread", "Refuse when a tracker's RMS distance from its mean exceeds this (default 0.03).",
                 "M", "0.03"});
    p.addOption({"max-rotation-spread", "Refuse when a tracker's RMS angle from its mean exceeds this (default 5).",
                 "DEG", "5"});
    p.addOption({"out", "Calibrated body JSON to write.", "OUT.json"});
    p.addOption({"graph-out", "Also write the graph with every body.yaw_state fixed on the measured heading and "
                              "every body.performer reading OUT.json.",
                 "G.kgraph"});
    p.addOption({"plugins", "Also load node plugins from this folder (repeatable).", "DIR"});
    if (!p.parse(args))
        throw CliError{QStringLiteral("calibrate: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    if (p.positionalArguments().size() != 1)
        throw CliError{QStringLiteral("calibrate: expected one GRAPH file (try calibrate --help)"), 2};
    if (!p.isSet("out"))
        throw CliError{QStringLiteral("calibrate: --out OUT.json is required"), 2};
    if (p.isSet("height") == p.isSet("body"))
        throw CliError{QStringLiteral("calibrate: give the base body: --height M or --body BASE.json (one of them)"), 2};
    CalibrationRequest request;
    request.capture = captureOptionsFrom(p, QStringLiteral("calibrate"));
    request.limits.maxPositionRmsM = number(p, "max-position-spread", "a distance in metres");
    request.limits.maxRotationRmsDeg = number(p, "max-rotation-spread", "an angle in degrees");
    if (!(request.limits.maxPositionRmsM > 0) || !(request.limits.maxRotationRmsDeg > 0))
        throw CliError{QStringLiteral("calibrate: the spread limits must be above 0"), 2};
    QString why;
    if (p.isSet("height")) {
        const double h = number(p, "height", "a height in metres");
        request.base = body::fromHeight(h, {}, &why);
        if (!why.isEmpty())
            throw CliError{QStringLiteral("calibrate: --height %1: %2").arg(p.value("height"), why.mid(why.indexOf(": ") + 2)), 2};
        request.baseText = QStringLiteral("from height %1 m").arg(h);
    } else {
        if (!body::loadBodyFile(p.value("body"), &request.base, &why))
            throw CliError{QStringLiteral("--body: %1").arg(why)};
        request.baseText = p.value("body");
    }
    request.sourceName = p.value("source");
    request.outPath = p.value("out");

    const QString path = p.positionalArguments().first();
    NodeRegistry registry;
    setUpRegistry(registry, p.values("plugins"));
    GraphDocument doc(registry);
    loadGraphOrThrow(path, doc);
    GraphEditor g(doc, path);
    g.applySets(p.values("set"));
    const CalibrationOutcome outcome = runCalibration(doc, path, request);
    for (const QString& line : outcome.lines)
        std::printf("%s\n", qPrintable(line));
    std::fflush(stdout);
    if (!outcome.ok)
        throw CliError{outcome.error};
    if (p.isSet("graph-out")) {
        const QStringList lines = writeCalibratedGraph(g, outcome.result, p.value("graph-out"), p.value("out"));
        std::printf("graph: %s\n", qPrintable(p.value("graph-out")));
        for (const QString& l : lines)
            std::printf("  %s\n", qPrintable(l));
    }
    return 0;
}

} // namespace kg::cli
