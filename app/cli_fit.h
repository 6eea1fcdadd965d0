// The two modes of kinegraph-cli fit (cli_commands.h's fitCommand dispatches):
//   general: fit --csv FILE --y COL --x COL[,COL...] (--poly N | --poly auto |
//            --linear | --stepwise) [--no-intercept] [--json OUT] [--report DIR]
//   sport:   fit (--take T.csv | --mocap M.bvh|M.amc)... --sport S --out SET.json
//            [--report DIR]
// Control (main) thread; throw CliError.
#pragma once

#include <QStringList>

namespace kg::cli {

int fitCsvCommand(const QStringList& args);
int fitSportCommand(const QStringList& args);

} // namespace kg::cli
