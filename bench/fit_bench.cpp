// kinegraph-bench-fit: `kinegraph-cli fit --mocap 02_07_iclone.bvh --sport sword` run
// once in this process (the CLI's own fitCommand), timed, with the process's peak
// resident memory (getrusage ru_maxrss: the whole process, Qt and the loaded file
// included). The mocap file is argv[1], else ../shared/data/mocap/02_07_iclone.bvh
// beside the source tree; without it the lines say "skipped". The set and the fit
// table go to a temporary folder. Then the learned swivel fit's kernel: one ridge
// fit of 10 000 rows x 12 columns from the rows (fitting::fitRidge, QR) and from
// its moments (fitting::fitRidgeMoments, what body::fitSwivelModel does per fold),
// medians of 9 in this process and their ratio; and `eval --cv` of the learned
// estimator over the eight shared takes (every fold's nested fit), when they are
// there. Prints `name: value unit` lines. Configure Release.
#include "app/cli_commands.h"
#include "app/cli_common.h"
#include "runs/run_error.h"
#include "fitting/ridge.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QTemporaryDir>

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

namespace {

double seconds(const std::function<void()>& f)
{
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median9(const std::function<void()>& f)
{
    std::vector<double> t;
    for (int i = 0; i < 9; ++i)
        t.push_back(seconds(f));
    std::nth_element(t.begin(), t.begin() + 4, t.end());
    return t[4];
}

// Runs f with stdout sent to /dev/null (the CLI's tables), then restores it.
int quietly(const std::function<int()>& f)
{
    std::fflush(stdout);
    const int saved = dup(STDOUT_FILENO);
    const int devNull = open("/dev/null", O_WRONLY);
    if (devNull >= 0)
        dup2(devNull, STDOUT_FILENO);
    int rc = 0;
    try {
        rc = f();
    } catch (const kg::cli::CliError& e) {
        std::fprintf(stderr, "kinegraph-bench-fit: %s\n", qPrintable(e.message));
        rc = 1;
    } catch (const kg::runs::RunError& e) {
        std::fprintf(stderr, "kinegraph-bench-fit: %s\n", qPrintable(e.message));
        rc = 1;
    }
    std::fflush(stdout);
    if (saved >= 0)
        dup2(saved, STDOUT_FILENO);
    if (devNull >= 0)
        close(devNull);
    return rc;
}

void ridgeKernel()
{
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    const int rows = 10000, cols = 12;
    Eigen::MatrixXd X(rows, cols);
    Eigen::VectorXd y(rows), w(rows);
    for (int i = 0; i < rows; ++i) {
        for (int j = 0; j < cols; ++j)
            X(i, j) = n(rng);
        y[i] = X.row(i).sum() + n(rng);
        w[i] = 0.5 + (i % 3);
    }
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(cols + 2, cols + 2);
    for (int i = 0; i < rows; ++i) {
        Eigen::VectorXd v(cols + 2);
        v << 1.0, X.row(i).transpose(), y[i];
        M += w[i] * v * v.transpose();
    }
    double sink = 0.0;
    const double qr = median9([&] { sink += kg::fitting::fitRidge(X, y, 0.01, w).intercept; });
    const double mo = median9([&] { sink += kg::fitting::fitRidgeMoments(M, 0.01).intercept; });
    std::printf("ridge_10k_x_12_qr_us: %.1f us\n", qr * 1e6);
    std::printf("ridge_10k_x_12_moments_us: %.2f us (sink %.3g)\n", mo * 1e6, sink);
    std::printf("ridge_qr_over_moments: %.0f x\n", qr / mo);
}

} // namespace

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
    } catch (const kg::runs::RunError& e) {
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

    ridgeKernel();
    const QString dirPath = QFileInfo(mocap).absolutePath();
    QStringList cv{"kinegraph-cli", KG_SOURCE_DIR "/examples/graphs/sword.kgraph", "--cv", "--effectors", "mocap",
                   "--estimators", "learned", "--quiet"};
    bool all = true;
    for (const char* t : {"02_06_iclone.bvh", "02_07_iclone.bvh", "02_08_iclone.bvh", "06_10_iclone.bvh", "07_02_iclone.bvh",
                          "13_32.bvh", "13_42.bvh", "124_08.amc"}) {
        const QString path = dirPath + "/" + t;
        all = all && QFileInfo(path).isFile();
        cv << "--mocap" << path;
    }
    if (!all) {
        std::printf("eval_cv_8_takes_learned_s: skipped (the eight takes are not all in %s)\n", qPrintable(dirPath));
        return rc;
    }
    int cvRc = 0;
    const double cvSeconds = ::seconds([&] { cvRc = quietly([&] { return kg::cli::evalCommand(cv); }); });
    std::printf("eval_cv_8_takes_learned_s: %.2f s\n", cvSeconds);
    return rc == 0 ? cvRc : rc;
}
