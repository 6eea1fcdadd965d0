// The command-line options of the runners in runs/: how kinegraph-cli's commands
// read a capture window (calibrate, foot-pivot) and a mocap input (convert, eval)
// from QCommandLineParser into the runners' plain option structs. A bad value throws
// CliError (code 2) naming the command and the option. Control (main) thread.
#pragma once

#include "runs/mocap_input.h"
#include "runs/source_capture.h"

#include <QCommandLineParser>

namespace kg::cli {

// The capture window's options (--seconds, --start, --rate, --source) of a command
// that captures a graph's tracker source (calibrate, foot-pivot), and their values;
// a bad one throws CliError (code 2) naming `command` and the option.
void addCaptureOptions(QCommandLineParser& p, const QString& defaultSeconds);
runs::SourceCaptureOptions captureOptionsFrom(const QCommandLineParser& p, const QString& command);
// A finite number option; else CliError (code 2): "COMMAND: --OPTION 'TEXT' is not WHAT".
double numberOption(const QCommandLineParser& p, const QString& option, const QString& what, const QString& command);

// The options shared by convert and eval: --asf, --rig, --rig-file,
// --two-handed-threshold M (default 0.25), --calibration-frame N, --frames-from A,
// --frames-to B (mocap frames, 0-based, inclusive).
void addMocapOptions(QCommandLineParser& parser);
// loadMocap with --asf, --rig and --rig-file.
runs::MocapInput loadMocap(const QString& path, const QCommandLineParser& parser);
// The virtual capture's options from those flags; `command` names the command in
// messages ("eval: --frames-to 'x' is not a frame number").
capture::VirtualOptions virtualOptionsFrom(const QCommandLineParser& parser, const QString& command);

} // namespace kg::cli
