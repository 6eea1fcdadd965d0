// kinegraph-cli: headless runs of graphs. Commands: run, nodes, convert, eval, fit, format, devices,
// render, performer, calibrate.
#include "cli_commands.h"
#include "cli_common.h"
#include "runs/run_error.h"

#include "io/bounded_file.h"

#include <QGuiApplication>

#include <memory>

#include <cstdio>
#include <string_view>

namespace {

const char* kUsage =
    "Usage: kinegraph-cli <command> [options]\n"
    "\n"
    "Commands:\n"
    "  run GRAPH     run a graph offline and print a summary (probes to CSV)\n"
    "  nodes         list the node types (built-in and plugins)\n"
    "  convert MOCAP make a virtual take and body dimensions from a .bvh or CMU .amc\n"
    "  eval GRAPH    run a pipeline graph on virtual trackers and compare with the mocap\n"
    "  fit           fit a sport's swivel regression set from takes or mocap (with a report),\n"
    "                or any CSV column against others (fit --csv)\n"
    "  format FILES  rewrite graph files in the canonical form the editor saves\n"
    "                (--check: list the files that are not, write nothing)\n"
    "  devices       list serial ports and Polhemus USB trackers (the source URIs to use)\n"
    "  render GRAPH  run a graph and render frames of its skeleton to PNG (needs OpenGL:\n"
    "                a display, or xvfb-run)\n"
    "  performer     write a body file from a performer's height (Drillis & Contini ratios)\n"
    "                and any measured lengths\n"
    "  calibrate GRAPH  measure tracker offsets, heading and calibration swivels from a\n"
    "                still pose on the graph's tracker source; write the body\n"
    "  foot-pivot GRAPH  a foot sensor's offset to the ankle, from the foot circled about\n"
    "                it with the shank still (pivot calibration)\n"
    "\n"
    "Any command: --max-input-mb N raises the size cap of recordings (takes, BVH, AMC,\n"
    "CSV tables; default 1024 MiB, or KINEGRAPH_MAX_INPUT_MB).\n"
    "\n"
    "Run 'kinegraph-cli <command> --help' for a command's options.\n";

} // namespace

int main(int argc, char** argv)
{
    // render draws with OpenGL and QtGui: it alone gets a QGuiApplication (on the
    // offscreen platform unless QT_QPA_PLATFORM says otherwise; GL still needs an X
    // display there). Every other command stays a QtCore program.
    const bool gui = argc > 1 && std::string_view(argv[1]) == "render";
    if (gui && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    std::unique_ptr<QCoreApplication> appPtr(gui ? new QGuiApplication(argc, argv) : new QCoreApplication(argc, argv));
    QCoreApplication& app = *appPtr;
    QCoreApplication::setApplicationName("kinegraph-cli");
    QCoreApplication::setApplicationVersion(KINEGRAPH_VERSION);
    QStringList args = app.arguments();
    if (args.size() < 2) {   // a usage error: the usage goes to stderr, not into piped output
        std::fputs(kUsage, stderr);
        return 2;
    }
    if (args[1] == "--help" || args[1] == "-h" || args[1] == "help") {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (args[1] == "--version") {
        std::printf("kinegraph-cli %s\n", KINEGRAPH_VERSION);
        return 0;
    }
    // --max-input-mb N, anywhere: the size cap of recordings (takes, BVH, AMC, CSV).
    for (qsizetype i = 1; i < args.size(); ++i) {
        if (args[i] != QLatin1String("--max-input-mb"))
            continue;
        bool ok = false;
        const qint64 mb = args.value(i + 1).toLongLong(&ok);
        if (!ok || mb <= 0 || mb > (qint64(1) << 20)) {
            kg::cli::printErr(QStringLiteral("kinegraph-cli: --max-input-mb '%1' is not a size in MiB (1 to 1048576)").arg(args.value(i + 1)));
            return 2;
        }
        kg::io::setRecordingCap(mb * 1024 * 1024);
        args.remove(i, 2);
        break;
    }
    const QString command = args[1];
    args.removeAt(1);
    try {
        if (command == "run")
            return kg::cli::runCommand(args);
        if (command == "nodes")
            return kg::cli::nodesCommand(args);
        if (command == "convert")
            return kg::cli::convertCommand(args);
        if (command == "eval")
            return kg::cli::evalCommand(args);
        if (command == "fit")
            return kg::cli::fitCommand(args);
        if (command == "format")
            return kg::cli::formatCommand(args);
        if (command == "performer")
            return kg::cli::performerCommand(args);
        if (command == "calibrate")
            return kg::cli::calibrateCommand(args);
        if (command == "foot-pivot")
            return kg::cli::footPivotCommand(args);
        if (command == "render")
            return kg::cli::renderCommand(args);
        if (command == "devices")
            return kg::cli::devicesCommand(args);
        throw kg::cli::CliError{QStringLiteral("unknown command '%1' (try --help)").arg(command), 2};
    } catch (const kg::cli::CliError& e) {
        kg::cli::printErr(QStringLiteral("kinegraph-cli: %1").arg(e.message));
        return e.code;
    } catch (const kg::runs::RunError& e) {
        // A runner's error (runs/run_error.h): the caller's request 2, a failed run 1.
        kg::cli::printErr(QStringLiteral("kinegraph-cli: %1").arg(e.message));
        return e.kind == kg::runs::RunError::Usage ? 2 : 1;
    }
}
