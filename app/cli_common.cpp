#include "cli_common.h"

#include "graph/graph_file.h"
#include "graph/graph_rate.h"
#include "runs/node_plugins.h"

#include <QProcessEnvironment>

#include <cstdio>
#include <unistd.h>

namespace kg::cli {

namespace {

QString pair(const std::array<double, 2>& v) { return QStringLiteral("%1 / %2 m").arg(v[0], 0, 'f', 4).arg(v[1], 0, 'f', 4); }
QString vec(const Vec3& v)
{
    return QStringLiteral("(%1, %2, %3) m").arg(v.x(), 0, 'f', 4).arg(v.y(), 0, 'f', 4).arg(v.z(), 0, 'f', 4);
}

} // namespace

void printBodyDimensions(const body::BodyDimensions& d)
{
    std::printf("dimensions (left / right):\n");
    std::printf("  upper_arm        %s\n", qPrintable(pair(d.upperArm)));
    std::printf("  forearm          %s\n", qPrintable(pair(d.forearm)));
    std::printf("  thigh            %s\n", qPrintable(pair(d.thigh)));
    std::printf("  shank            %s\n", qPrintable(pair(d.shank)));
    std::printf("  left_shoulder_cs %s\n", qPrintable(vec(d.leftShoulder_cs)));
    std::printf("  left_hip_ps      %s\n", qPrintable(vec(d.leftHip_ps)));
    std::printf("  chest_ps         %s\n", qPrintable(vec(d.chest_ps)));
    std::printf("  head_cs          %s\n", qPrintable(vec(d.head_cs)));
    std::printf("  grip             %s\n", qPrintable(pair(d.grip)));
    std::printf("  tool_length      %.4f m\n", d.toolLength);
    std::printf("  ankle_height     %.4f m\n", d.ankleHeight);
    std::printf("  calibration_swivel %.2f %.2f %.2f %.2f deg (left_arm, right_arm, left_leg, right_leg)\n",
                d.calibrationSwivel[0], d.calibrationSwivel[1], d.calibrationSwivel[2], d.calibrationSwivel[3]);
}

double graphRateOverride(const QCommandLineParser& p, const QString& command)
{
    if (!p.isSet(QStringLiteral("rate")))
        return 0.0;
    QString why;
    const std::optional<double> hz = parseGraphRate(p.value(QStringLiteral("rate")), &why);
    if (!hz)
        throw CliError{QStringLiteral("%1: --rate: %2").arg(command, why), 2};
    return *hz;
}

double graphRateOption(const QCommandLineParser& p, const GraphDocument& doc, const QString& command)
{
    const double hz = graphRateOverride(p, command);
    return hz > 0 ? hz : doc.rate();
}

QString graphRateHelp()
{
    return QStringLiteral("Graph rate in Hz, %1 (default: the graph file's \"rate\", else %2).")
        .arg(graphRateRule())
        .arg(kDefaultGraphRate);
}

void loadGraphOrThrow(const QString& path, GraphDocument& doc, const QString& context, UnknownTypes unknown)
{
    const GraphLoadResult load = loadGraph(path, doc, {unknown == UnknownTypes::Refuse});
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
    for (const PluginLoadResult& r : runs::setUpNodeRegistry(registry, extraDirs))
        if (!r.ok)
            printErr(QStringLiteral("kinegraph-cli: warning: %1").arg(r.error));
}


} // namespace kg::cli
