// kinegraph-bench-fit: `kinegraph-cli fit --mocap 02_07_iclone.bvh --sport sword` run
// once in this process (the CLI's own fitCommand), timed, with the process's peak
// resident memory (getrusage ru_maxrss: the whole process, Qt and the loaded file
// included). The mocap file is argv[1], else ../shared/data/mocap/02_07_iclone.bvh
// beside the source tree; without it the lines say "skipped". The set and the fit
// table go to a temporary folder. Prints `name: value unit` lines. Configure Release.
#include "app/cli_commands.h"
#include "app/cli_common.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QTemporaryDir>

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const QString mocap = argc > 1 ? QString::fromLocal8Bit(argv[1])
                                   : QStringLiteral(KG_SOURCE_DIR "/../shared/data/mocap/02_07_iclone.bvh");
    std::printf("build_type: %s\n", KG_BENCH_BUILD_TYPE);
    if (!QFileInfo(mocap).isFile()) {
        std::printf("fit_mocap_02_07_s: skipped (%s not found)\n", qPrintable(mocap));
        std::printf("fit_mocap_02_07_peak_mb: skipped\n");
        return 0;
    }
    QTemporaryDir dir;
    const QStringList args{"kinegraph-cli", "--mocap", mocap, "--sport", "sword", "--out", dir.filePath("sword.json")};
    // The fit's own table goes to stdout: send it to /dev/null for the run, then put
    // stdout back for the bench's lines.
    std::fflush(stdout);
    const int savedStdout = dup(STDOUT_FILENO);
    const int devNull = open("/dev/null", O_WRONLY);
    if (devNull >= 0)
        dup2(devNull, STDOUT_FILENO);
    const auto start = std::chrono::steady_clock::now();
    int rc = 0;
    try {
        rc = kg::cli::fitCommand(args);
    } catch (const kg::cli::CliError& e) {
        std::fprintf(stderr, "kinegraph-bench-fit: %s\n", qPrintable(e.message));
        rc = 1;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fflush(stdout);
    if (savedStdout >= 0)
        dup2(savedStdout, STDOUT_FILENO);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("fit_mocap_02_07_s: %.3f s\n", seconds);
    std::printf("fit_mocap_02_07_peak_mb: %.1f MB\n", double(usage.ru_maxrss) / 1024.0);
    return rc;
}
