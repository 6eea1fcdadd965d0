// kinegraph-cli eval: a pipeline graph against mocap truth (eval_run.h).
#include "cli_commands.h"
#include "cli_common.h"
#include "cli_mocap.h"
#include "eval_run.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <cstdio>

namespace kg::cli {

namespace {

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(std::round(v * 1e4) / 1e4) : QJsonValue(); }

QString cell(double v, int width)
{
    return (std::isfinite(v) ? QString::number(v, 'f', 2) : QStringLiteral("-")).rightJustified(width);
}

Baseline parseBaseline(const QString& s)
{
    for (Baseline b : {Baseline::None, Baseline::Constant, Baseline::Heuristic, Baseline::Oracle})
        if (s == QLatin1String(baselineName(b)))
            return b;
    throw CliError{QStringLiteral("eval: --baseline '%1': expected none, constant, heuristic or oracle").arg(s), 2};
}

Effectors parseEffectors(const QString& s)
{
    if (s == QLatin1String("mocap"))
        return Effectors::Mocap;
    if (s == QLatin1String("pipeline"))
        return Effectors::Pipeline;
    throw CliError{QStringLiteral("eval: --effectors '%1': expected mocap or pipeline").arg(s), 2};
}

QJsonObject reportJson(const EvalSetup& setup, const QString& mocap, const EvalRun& run)
{
    QJsonObject joints;
    for (int k = 0; k < capture::kEvalJointCount; ++k) {
        const capture::JointMetrics& m = run.metrics.joints[size_t(k)];
        joints.insert(QLatin1String(body::jointName(capture::evaluatedJoints()[size_t(k)].joint)),
                      QJsonObject{{"mean_cm", number(m.meanCm)},
                                  {"p95_cm", number(m.p95Cm)},
                                  {"max_cm", number(m.maxCm)},
                                  {"swivel_deg", number(m.swivelDeg)},
                                  {"jitter_mm", number(m.jitterMm)}});
    }
    return QJsonObject{{"graph", setup.graphPath},
                       {"mocap", mocap},
                       {"baseline", baselineName(setup.baseline)},
                       {"effectors", effectorsName(setup.effectors)},
                       {"frame_set", setup.allFrames ? "all" : "two-handed"},
                       {"frames", run.metrics.frames},
                       {"joints", joints}};
}

} // namespace

int evalCommand(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Run a pipeline graph on virtual trackers made from mocap and compare its pose with the mocap truth.");
    p.addHelpOption();
    p.addPositionalArgument("graph", "The pipeline .kgraph (one source.take, body.performer, body.pose; one "
                                     "body.two_bone_ik per limb).");
    p.addOption({"mocap", "The truth: a .bvh, or a CMU .amc.", "FILE"});
    addMocapOptions(p);
    p.addOption({"baseline", "UA source: none (the graph's; default), constant, heuristic or oracle.", "B", "none"});
    p.addOption({"effectors", "IK roots and targets: mocap (the true joints; default) or pipeline (the graph's).", "E",
                 "mocap"});
    p.addOption({"frames", "Frames compared: two-handed (default) or all.", "F", "two-handed"});
    p.addOption({"pose", "The body.pose node to compare (when the graph has several).", "NODE"});
    p.addOption({"set", "Override a parameter after the rewiring (repeatable).", "NODE.PARAM=VALUE"});
    p.addOption({"plugins", "Also load node plugins from this folder (repeatable).", "DIR"});
    p.addOption({"json", "Write the metrics as JSON.", "FILE"});
    p.addOption({"write-graph", "Also save the graph as evaluated (rewired for the baseline and effectors; the take and "
                                "body written beside it), to open in the editor or run with `run`.", "FILE.kgraph"});
    p.addOption({"quiet", "No table."});
    if (!p.parse(args))
        throw CliError{QStringLiteral("eval: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    if (p.positionalArguments().size() != 1)
        throw CliError{QStringLiteral("eval: expected one GRAPH file (try eval --help)"), 2};
    if (!p.isSet("mocap"))
        throw CliError{QStringLiteral("eval: --mocap FILE is required"), 2};

    EvalSetup setup;
    setup.graphPath = p.positionalArguments().first();
    if (!QFileInfo::exists(setup.graphPath))
        throw CliError{QStringLiteral("%1: no such file").arg(setup.graphPath)};
    setup.baseline = parseBaseline(p.value("baseline"));
    setup.effectors = parseEffectors(p.value("effectors"));
    if (p.value("frames") != QLatin1String("two-handed") && p.value("frames") != QLatin1String("all"))
        throw CliError{QStringLiteral("eval: --frames '%1': expected two-handed or all").arg(p.value("frames")), 2};
    setup.allFrames = p.value("frames") == QLatin1String("all");
    setup.poseNode = p.value("pose");
    setup.sets = p.values("set");
    setup.variantPath = p.value("write-graph");
    const capture::VirtualOptions options = virtualOptionsFrom(p, "eval");

    const MocapInput in = loadMocap(p.value("mocap"), p);
    capture::VirtualCapture capture;
    QString why;
    if (!capture::makeVirtualCapture(in.clip, in.binding, options, &capture, &why))
        throw CliError{why};

    NodeRegistry registry;
    setUpRegistry(registry, p.values("plugins"));
    const EvalRun run = runEvaluation(capture, setup, registry);
    for (const QString& problem : run.problems)
        printErr(QStringLiteral("kinegraph-cli: warning: node %1").arg(problem));

    if (!p.isSet("quiet")) {
        std::printf("graph: %s\nmocap: %s (rig %s, %d frames from mocap frame %d)\n",
                    qPrintable(setup.graphPath), qPrintable(p.value("mocap")), qPrintable(capture.rig),
                    capture.frameCount(), capture.firstFrame);
        std::printf("baseline: %s   effectors: %s   frames: %d (%s)\n", baselineName(setup.baseline),
                    effectorsName(setup.effectors), run.metrics.frames, setup.allFrames ? "all" : "two-handed");
        std::printf("%-14s %8s %8s %8s %11s %10s\n", "joint", "mean cm", "p95 cm", "max cm", "swivel deg", "jitter mm");
        for (int k = 0; k < capture::kEvalJointCount; ++k) {
            const capture::JointMetrics& m = run.metrics.joints[size_t(k)];
            std::printf("%-14s %s %s %s %s %s\n", body::jointName(capture::evaluatedJoints()[size_t(k)].joint),
                        qPrintable(cell(m.meanCm, 8)), qPrintable(cell(m.p95Cm, 8)), qPrintable(cell(m.maxCm, 8)),
                        qPrintable(cell(m.swivelDeg, 11)), qPrintable(cell(m.jitterMm, 10)));
        }
        std::printf("swivel: mean |IK swivel - true swivel|; jitter: RMS second difference of the position "
                    "(mm/frame^2) minus the truth's\n");
    }
    if (p.isSet("json")) {
        QSaveFile f(p.value("json"));
        const QByteArray text =
            QJsonDocument(reportJson(setup, p.value("mocap"), run)).toJson(QJsonDocument::Indented);
        if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit())
            throw CliError{QStringLiteral("%1: cannot write: %2").arg(p.value("json"), f.errorString())};
    }
    return 0;
}

} // namespace kg::cli
