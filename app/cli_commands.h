// kinegraph-cli commands. Each takes the arguments with the command word removed
// (args[0] is the program), returns the exit code, and throws CliError on errors.
#pragma once

#include <QStringList>

namespace kg::cli {

int runCommand(const QStringList& args);
int nodesCommand(const QStringList& args);
int convertCommand(const QStringList& args);
int evalCommand(const QStringList& args);
int fitCommand(const QStringList& args);
int formatCommand(const QStringList& args);
int devicesCommand(const QStringList& args);
int performerCommand(const QStringList& args);   // app/cli_performer.cpp
int calibrateCommand(const QStringList& args);   // app/cli_calibrate.cpp
int footPivotCommand(const QStringList& args);   // app/cli_foot_pivot.cpp
int renderCommand(const QStringList& args);   // app/cli_render.cpp, linked into kinegraph-cli (needs QtGui)

} // namespace kg::cli
