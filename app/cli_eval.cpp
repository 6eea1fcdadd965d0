// kinegraph-cli eval: a pipeline graph against mocap truth (eval_run.h).
#include "cli_commands.h"
#include "cli_common.h"
#include "cli_run_options.h"
#include "runs/mocap_input.h"
#include "runs/eval_cv.h"
#include "runs/eval_run.h"

#include "graph/params.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <cstdio>

namespace kg::cli {

using namespace kg::runs;   // the runners this command drives

namespace {

// The virtual capture's options, with eval's own --shoe-sensor (foot sensors on the
// shoes, capture/virtual_capture.h).
capture::VirtualOptions evalVirtualOptions(const QCommandLineParser& p)
{
    capture::VirtualOptions o = virtualOptionsFrom(p, "eval");
    if (p.isSet("shoe-sensor")) {
        // Read as a vec3 parameter is (graph/params.h), within half a metre.
        ParamSpec spec;
        spec.type = ParamType::Vec3;
        spec.min = -0.5;
        spec.max = 0.5;
        spec.unit = QStringLiteral("m");
        QString why;
        const std::optional<QVariant> v = checkParamValue(spec, p.value("shoe-sensor"), &why);
        if (!v)
            throw CliError{QStringLiteral("eval: --shoe-sensor '%1': %2").arg(p.value("shoe-sensor"), why), 2};
        const QVariantList xyz = v->toList();
        o.shoeSensor = Vec3(xyz[0].toDouble(), xyz[1].toDouble(), xyz[2].toDouble());
    }
    return o;
}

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

QString takeLabel(const QString& path) { return QFileInfo(path).completeBaseName(); }

void writeJson(const QString& path, const QJsonObject& o)
{
    QSaveFile f(path);
    const QByteArray text = QJsonDocument(o).toJson(QJsonDocument::Indented);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit())
        throw CliError{QStringLiteral("%1: cannot write: %2").arg(path, f.errorString())};
}

int crossValidationCommand(const QCommandLineParser& p, const QStringList& trackers)
{
    CvSetup setup;
    setup.graphPath = p.positionalArguments().first();
    if (!QFileInfo::exists(setup.graphPath))
        throw CliError{QStringLiteral("%1: no such file").arg(setup.graphPath)};
    setup.effectors = parseEffectors(p.value("effectors"));
    if (p.value("baseline") != QLatin1String("none"))
        throw CliError{QStringLiteral("eval --cv: --baseline does not apply (list estimators with --estimators)"), 2};
    setup.estimators.clear();
    for (const QString& e : p.value("estimators").split(',', Qt::SkipEmptyParts))
        setup.estimators << e.trimmed();
    setup.sport = p.value("sport");
    setup.trackers = trackers;
    setup.poseNode = p.value("pose");
    setup.sets = p.values("set");
    setup.modelOut = p.value("model-out");
    setup.setOut = p.value("set-out");
    for (const QString& kv : p.values("learned")) {
        const qsizetype eq = kv.indexOf('=');
        if (eq <= 0)
            throw CliError{QStringLiteral("eval --cv: --learned '%1': expected PARAM=VALUE").arg(kv), 2};
        setup.learnedParams.insert(kv.left(eq), kv.mid(eq + 1));
    }
    if (!body::parseSwivelFitRule(p.value("learned-rule"), &setup.learnedFit.rule))
        throw CliError{QStringLiteral("eval --cv: --learned-rule '%1': expected auto, separate-best, mirrored-best or "
                                      "mirrored-mean").arg(p.value("learned-rule")), 2};
    const capture::VirtualOptions options = evalVirtualOptions(p);
    std::vector<CvTake> takes;
    for (const QString& path : p.values("mocap")) {
        const MocapInput in = loadMocap(path, p);
        CvTake t;
        t.label = takeLabel(path);
        QString why;
        if (!capture::makeVirtualCapture(in.clip, in.binding, options, &t.capture, &why))
            throw CliError{why};
        takes.push_back(std::move(t));
    }
    NodeRegistry registry;
    setUpRegistry(registry, p.values("plugins"));
    const bool quiet = p.isSet("quiet");
    const CvResult r = runCrossValidation(takes, setup, registry, [&](const QString& text) {
        if (!quiet)
            std::fprintf(stderr, "eval --cv: %s\n", qPrintable(text));
    });
    if (!quiet) {
        std::printf("graph: %s   effectors: %s   leave-one-take-out over %lld takes\n", qPrintable(setup.graphPath),
                    effectorsName(setup.effectors), static_cast<long long>(takes.size()));
        std::printf("mean error, cm (arms: two-handed frames; legs: all frames; '-': no such frame)\n");
        std::printf("%-12s %-16s", "estimator", "take");
        for (int k = 0; k < capture::kEvalJointCount; ++k)
            std::printf(" %11s", body::jointName(capture::evaluatedJoints()[size_t(k)].joint));
        std::printf("\n");
        for (qsizetype e = 0; e < r.estimators.size(); ++e)
            for (qsizetype t = 0; t <= r.takes.size(); ++t) {
                const bool pooled = t == r.takes.size();
                const CvCell& c = pooled ? r.pooled[size_t(e)] : r.cells[size_t(e)][size_t(t)];
                std::printf("%-12s %-16s", qPrintable(r.estimators[e]), pooled ? "POOLED" : qPrintable(r.takes[t]));
                for (int k = 0; k < capture::kEvalJointCount; ++k)
                    std::printf(" %s", qPrintable(cell(c[size_t(k)].frames ? c[size_t(k)].meanCm : std::nan(""), 11)));
                std::printf("\n");
            }
    }
    if (p.isSet("json"))
        writeJson(p.value("json"), crossValidationJson(r, setup));
    return 0;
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
    p.addOption({"trackers", "The trackers the pipeline sees, comma-separated (default: whatever the graph wires); e.g. "
                             "shoulder,waist,tool,left_ankle,right_ankle for foot sensors.", "LIST"});
    p.addOption({"cv", "Leave-one-take-out over every --mocap (repeat --mocap): each estimator fitted on the other "
                       "takes, evaluated on the held-out one (arms on two-handed frames, legs on all)."});
    p.addOption({"estimators", "With --cv: constant, heuristic, graph, paper, learned, smoothed (comma-separated; "
                               "default constant,heuristic,paper,learned).", "LIST", "constant,heuristic,paper,learned"});
    p.addOption({"sport", "With --cv: the paper estimator's cases (sword, bat, golf; default sword).", "S", "sword"});
    p.addOption({"model-out", "With --cv: also save the learned model fitted on all the takes.", "FILE.json"});
    p.addOption({"set-out", "With --cv: also save the paper's set fitted on all the takes.", "FILE.json"});
    p.addOption({"learned", "With --cv: a parameter of body.learned_swivel (repeatable), e.g. foot_heading=frame.",
                 "PARAM=VALUE"});
    p.addOption({"shoe-sensor", "Virtual foot sensors on the shoes, as real ones are worn: the left one at X,Y,Z "
                                "metres from the ankle joint in the foot's frame (x outward, y up, z toward the toe; "
                                "mirrored for the right), e.g. 0,0.04,0.10 on the laces. The graph's take then plays "
                                "them as left_ankle / right_ankle; the measurement keeps the joints (default: the "
                                "sensors on the ankle joints).", "X,Y,Z"});
    p.addOption({"learned-rule", "With --cv: the rule the learned model is fitted by (body/swivel_model_fit.h): auto "
                                 "(default: chosen per limb pair by leave-one-take-out), separate-best, mirrored-best, "
                                 "mirrored-mean.", "RULE", "auto"});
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
    QStringList trackers;
    if (p.isSet("trackers"))
        for (const QString& t : p.value("trackers").split(',', Qt::SkipEmptyParts))
            trackers << t.trimmed();
    if (p.isSet("cv"))
        return crossValidationCommand(p, trackers);
    if (p.values("mocap").size() > 1)
        throw CliError{QStringLiteral("eval: one --mocap FILE (several only with --cv)"), 2};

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
    setup.trackers = trackers;
    const capture::VirtualOptions options = evalVirtualOptions(p);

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
        writeJson(p.value("json"), reportJson(setup, p.value("mocap"), run));
    }
    return 0;
}

} // namespace kg::cli
