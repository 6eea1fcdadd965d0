// kinegraph-cli fit. With --csv: a regression on columns of any table
// (cli_fit_csv.cpp). Otherwise the sport mode: fits a sport's regression set from
// training data with elbow and knee trackers -- takes (a 7-tracker session, or
// `convert` output) and/or mocap files (virtual trackers, as `convert` makes them;
// the two-handed frames only unless --frames all) -- through the training pipeline
// (fit_training.h), each case's polynomial by body/fit_set.h, and with --report the
// analysis of METHOD.md section 5 (fit_report.h).
#include "cli_commands.h"
#include "cli_common.h"
#include "cli_run_options.h"
#include "cli_fit.h"

#include "take/take.h"
#include "runs/mocap_input.h"
#include "runs/fit_report.h"
#include "runs/fit_training.h"

#include <QCommandLineParser>
#include <QFileInfo>

#include <cstdio>

namespace kg::cli {

using namespace kg::runs;   // the runners this command drives

namespace {

// "\r<what> <done>/<total>" on stderr, only when it is a terminal.
class Progress {
public:
    Progress() : on_(stderrIsTerminal()) {}
    ~Progress() { finish(); }
    void show(const QString& what, long long done, long long total)
    {
        if (!on_)
            return;
        std::fprintf(stderr, "\r%s %lld/%lld   ", qPrintable(what), done, total);
        std::fflush(stderr);
        shown_ = true;
    }
    void finish()
    {
        if (shown_)
            std::fputs("\n", stderr);
        shown_ = false;
    }

private:
    bool on_;
    bool shown_ = false;
};

// The virtual take and body of a mocap file, handed to the training graph in memory
// (as a file would read back); the two-handed mask unless allFrames.
TrainingTake mocapTake(const QString& path, const QCommandLineParser& p, bool allFrames)
{
    const capture::VirtualOptions options = virtualOptionsFrom(p, "fit");
    const MocapInput in = loadMocap(path, p);
    for (const QString& note : in.notes)
        std::printf("note: %s\n", qPrintable(note));
    capture::VirtualCapture c;
    QString why;
    if (!capture::makeVirtualCapture(in.clip, in.binding, options, &c, &why))
        throw CliError{why};
    c.take.source = QStringLiteral("kinegraph-cli fit: %1").arg(c.take.source);
    TrainingTake t = trainingTakeFromCapture(c, path);
    if (!allFrames) {
        if (c.twoHandedCount == 0)
            throw CliError{QStringLiteral("fit: %1: no two-handed frame (wrists closer than %2 m; use --frames all or a "
                                          "larger --two-handed-threshold)").arg(path).arg(options.twoHandedThreshold)};
        t.usable = c.twoHanded;
    }
    std::printf("mocap: %s: %d frames, %d two-handed, rig %s\n", qPrintable(path), c.frameCount(), c.twoHandedCount, qPrintable(c.rig));
    return t;
}

int positiveInt(const QCommandLineParser& p, const char* name)
{
    bool ok = false;
    const int v = p.value(name).toInt(&ok);
    if (!ok || v < 1)
        throw CliError{QStringLiteral("fit: --%1 '%2': expected a positive whole number").arg(name, p.value(name)), 2};
    return v;
}

} // namespace

int fitCommand(const QStringList& args)
{
    for (const QString& a : args)
        if (a == QLatin1String("--csv") || a.startsWith(QLatin1String("--csv=")))
            return fitCsvCommand(args);
    return fitSportCommand(args);
}

namespace {

void addFitSportOptions(QCommandLineParser& p)
{
    p.addHelpOption();
    p.addOption({"take", "Training take (CSV) with left/right_elbow and left/right_knee trackers; repeat for several "
                         "(each calibrates on its own first frame).", "TAKE.csv"});
    p.addOption({"body", "Body dimensions JSON of the performer of the --take files (from convert, or measured).", "BODY.json"});
    p.addOption({"mocap", "Training mocap (.bvh, or CMU .amc): virtual trackers as convert makes them, the body from its "
                          "skeleton; repeat for several.", "FILE"});
    addMocapOptions(p);
    p.addOption({"frames", "Mocap frames fitted: two-handed (default) or all.", "F", "two-handed"});
    p.addOption({"rate", "Rate the --take files are run at (Hz; default: each take's own rate).", "HZ"});
    p.addOption({"sport", "sword, bat or golf: which cases, variables and state machine.", "NAME"});
    p.addOption({"out", "Regression set to write (JSON).", "FILE.json"});
    p.addOption({"min-frames", "Fewest frames a formula is fitted on: auto (default) is 10 per coefficient, 10 x (degree + 1); "
                               "fewer, and the set holds the mean UA there, said on stderr and in the report.", "N", "auto"});
    p.addOption({"group", "Fit only this body group's cases: upper (arms), lower (legs) or both (default).", "G", "both"});
    p.addOption({"base", "Regression set whose cases of the groups not fitted (see --group) are kept in --out: e.g. "
                         "the legs from a squat session, the arms from a sword session.", "SET.json"});
    p.addOption({"report", "Write the regression analysis (report.md, SVG figures) into this folder.", "DIR"});
    p.addOption({"max-degree", "Highest degree the report's CV degree selection tries (default 5).", "N", "5"});
    p.addOption({"folds", "Folds of the report's CV degree selection (default 5).", "K", "5"});
}

// --base: the set whose cases of the group not fitted are kept; it must be what fit
// makes (origin calibration, no mirroring) for the same sport.
body::RegressionSet baseSetOption(const QCommandLineParser& p, const QString& sport, const QString& group)
{
    body::RegressionSet base;
    if (p.isSet("base")) {
        if (group == QLatin1String("both"))
            throw CliError{QStringLiteral("fit: --base needs --group upper or lower (the base gives the other group)"), 2};
        QString why;
        if (!body::RegressionSet::load(p.value("base"), &base, &why))
            throw CliError{QStringLiteral("fit: --base %1").arg(why)};
        if (base.origin != QLatin1String("calibration") || base.sport != sport || base.mirror)
            throw CliError{QStringLiteral("fit: --base %1: a %2 set with origin %3; expected a %4 set with origin "
                                          "calibration and no mirroring (what fit makes)")
                               .arg(p.value("base"), base.sport, base.origin, sport)};
    }
    return base;
}

// The --take and --mocap files as training takes (a take at --rate, else its own).
std::vector<TrainingTake> trainingTakes(const QCommandLineParser& p, double rate, bool allFrames)
{
    std::vector<TrainingTake> takes;
    for (const QString& path : p.values("take")) {
        double takeRate = rate;
        if (takeRate <= 0) {   // the take's own rate, so every recorded frame is fitted once
            take::Take t;
            QString why;
            if (!take::loadTake(path, &t, &why))
                throw CliError{QStringLiteral("fit: --take %1").arg(why)};
            takeRate = t.rate;
        }
        TrainingTake t;
        t.takePath = path;
        t.bodyPath = p.value("body");
        t.label = path;
        t.rate = takeRate;
        takes.push_back(std::move(t));
    }
    for (const QString& path : p.values("mocap"))
        takes.push_back(mocapTake(path, p, allFrames));

    return takes;
}

void printFitTable(const std::vector<body::FitCaseResult>& results)
{
    std::printf("%-7s %-10s %-13s %-12s %6s %8s %6s %8s\n", "group", "state", "travel", "x", "n(L)", "R2(L)", "n(R)", "R2(R)");
    for (const body::FitCaseResult& r : results) {
        auto r2 = [](double v) { return v < 0 ? QStringLiteral("const") : QString::number(v, 'f', 3); };
        std::printf("%-7s %-10s %-13s %-12s %6d %8s %6d %8s\n", r.spec.group == body::Group::Upper ? "upper" : "lower",
                    r.spec.state.toLocal8Bit().constData(), body::travelName(r.spec.travel),
                    r.spec.variable.name().toLocal8Bit().constData(), r.frames[0], r2(r.r2[0]).toLocal8Bit().constData(),
                    r.frames[1], r2(r.r2[1]).toLocal8Bit().constData());
    }
    // A formula held constant rests on too few frames to be a fit: said on stderr, each.
    for (const body::FitCaseResult& r : results)
        for (int side = 0; side < 2; ++side)
            if (!r.error[size_t(side)].isEmpty())
                std::fprintf(stderr, "fit: not fitted: %s %s %s, %s limb: %s (held in the set, not a fit)\n",
                             r.spec.group == body::Group::Upper ? "upper" : "lower", qPrintable(r.spec.state),
                             body::travelName(r.spec.travel), side == 0 ? "left" : "right", qPrintable(r.error[size_t(side)]));
}

} // namespace

int fitSportCommand(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription("Fit a sport's swivel regression set from training data with elbow and knee trackers: "
                                "takes and/or mocap files. (fit --csv FILE ... fits any table: see fit --csv FILE --help.)");
    addFitSportOptions(p);
    if (!p.parse(args))
        throw CliError{QStringLiteral("fit: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    if (!p.isSet("take") && !p.isSet("mocap"))
        throw CliError{QStringLiteral("fit: --take or --mocap is required (try fit --help)"), 2};
    for (const char* required : {"sport", "out"})
        if (!p.isSet(required))
            throw CliError{QStringLiteral("fit: --%1 is required (try fit --help)").arg(required), 2};
    const QString sport = p.value("sport");
    std::vector<body::CaseSpec> cases;
    if (!body::sportCases(sport, &cases))
        throw CliError{QStringLiteral("fit: unknown sport '%1' (sword, bat, golf)").arg(sport), 2};
    const QString group = p.value("group");
    if (group != QLatin1String("both") && group != QLatin1String("upper") && group != QLatin1String("lower"))
        throw CliError{QStringLiteral("fit: --group '%1': expected upper, lower or both").arg(group), 2};
    auto fitted = [&](body::Group g) {
        return group == QLatin1String("both") || (g == body::Group::Upper) == (group == QLatin1String("upper"));
    };
    std::erase_if(cases, [&](const body::CaseSpec& c) { return !fitted(c.group); });
    const body::RegressionSet base = baseSetOption(p, sport, group);
    const QString framesMode = p.value("frames");
    if (framesMode != QLatin1String("two-handed") && framesMode != QLatin1String("all"))
        throw CliError{QStringLiteral("fit: --frames '%1': expected two-handed or all").arg(framesMode), 2};
    bool rateOk = true;
    const double rate = p.isSet("rate") ? p.value("rate").toDouble(&rateOk) : 0.0;   // 0: each take's own
    if (p.isSet("rate") && (!rateOk || !(rate > 0)))
        throw CliError{QStringLiteral("fit: --rate '%1' is not a positive number").arg(p.value("rate")), 2};
    const int minFrames = p.value("min-frames") == QLatin1String("auto") ? 0 : positiveInt(p, "min-frames");

    const std::vector<TrainingTake> takes = trainingTakes(p, rate, framesMode == QLatin1String("all"));

    Progress progress;
    std::vector<body::FitFrame> fitFrames;
    QStringList names;
    for (size_t k = 0; k < takes.size(); ++k) {
        const QString what = QStringLiteral("fit: take %1/%2 frame").arg(k + 1).arg(takes.size());
        TrainingFrames run = runTraining(takes[k], sport, [&](std::int64_t f, std::int64_t n) { progress.show(what, f, n); });
        progress.finish();
        std::printf("training: %s: %zu frames, %d with measured elbows and knees\n", qPrintable(takes[k].label),
                    run.frames.size(), run.usable);
        fitFrames.insert(fitFrames.end(), run.frames.begin(), run.frames.end());
        names << QFileInfo(takes[k].label).fileName();
    }

    std::vector<body::FitCaseResult> results;
    body::RegressionSet set = body::fitRegressionSet(fitFrames, cases, sport, "calibration", &results, minFrames);
    set.note = QStringLiteral("Fitted by kinegraph-cli fit from %1 (%2 frames%3); variables relative to each take's first "
                              "frame (the calibration pose); polynomial degrees after METHOD.md section 4.")
                   .arg(names.join(QLatin1String(", "))).arg(fitFrames.size())
                   .arg(p.isSet("mocap") && framesMode != QLatin1String("all") ? QStringLiteral(", mocap: two-handed frames") : QString());
    if (group != QLatin1String("both"))
        set.note += QStringLiteral(" Fitted group: %1.").arg(group);
    if (p.isSet("base")) {
        int kept = 0;
        for (const body::RegressionCase& c : base.cases)
            if (!fitted(c.group)) {
                set.cases.push_back(c);
                ++kept;
            }
        set.note += QStringLiteral(" The %1 %2 cases come from %3: %4")
                        .arg(kept).arg(group == QLatin1String("upper") ? "lower" : "upper",
                                       QFileInfo(p.value("base")).fileName(), base.note);
    }
    QString why;
    if (!set.save(p.value("out"), &why))
        throw CliError{QStringLiteral("fit: %1").arg(why)};
    printFitTable(results);
    std::printf("wrote %s (%d cases)\n", p.value("out").toLocal8Bit().constData(), int(set.cases.size()));

    if (p.isSet("report")) {
        SportReportSetup setup;
        setup.dir = p.value("report");
        setup.sport = sport;
        setup.sources = names;
        setup.minFrames = minFrames;
        setup.maxDegree = positiveInt(p, "max-degree");
        setup.folds = positiveInt(p, "folds");
        writeSportReport(fitFrames, cases, setup, [&](int done, int total) { progress.show("fit: report case/limb", done, total); });
        progress.finish();
        std::printf("wrote %s/report.md\n", qPrintable(setup.dir));
    }
    return 0;
}

} // namespace kg::cli
