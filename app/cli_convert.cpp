// kinegraph-cli convert: a mocap file -> a virtual take (CSV) and body dimensions
// (JSON), with the construction of capture/virtual_capture.h.
#include "cli_commands.h"
#include "cli_common.h"
#include "cli_run_options.h"
#include "runs/mocap_input.h"
#include "body/body_file.h"

#include <QCommandLineParser>

#include <cstdio>

namespace kg::cli {

using namespace kg::runs;   // the runners this command drives

int convertCommand(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription("Make a virtual take (the three trackers and the joint trackers) and the body "
                                "dimensions from a mocap file.");
    p.addHelpOption();
    p.addPositionalArgument("mocap", "A .bvh, or a CMU .amc.");
    addMocapOptions(p);
    p.addOption({"take", "Take CSV to write.", "OUT.csv"});
    p.addOption({"body", "Body dimensions JSON to write.", "OUT.json"});
    if (!p.parse(args))
        throw CliError{QStringLiteral("convert: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    if (p.positionalArguments().size() != 1)
        throw CliError{QStringLiteral("convert: expected one mocap file (try convert --help)"), 2};
    if (!p.isSet("take"))
        throw CliError{QStringLiteral("convert: --take OUT.csv is required"), 2};
    const capture::VirtualOptions options = virtualOptionsFrom(p, "convert");
    const QString input = p.positionalArguments().first();
    const MocapInput in = loadMocap(input, p);

    capture::VirtualCapture c;
    QString why;
    if (!capture::makeVirtualCapture(in.clip, in.binding, options, &c, &why))
        throw CliError{why};
    c.take.source = QStringLiteral("kinegraph-cli convert: %1").arg(c.take.source);
    if (!take::saveTake(p.value("take"), c.take, &why))
        throw CliError{why};
    if (p.isSet("body")) {
        if (!body::saveBodyFile(p.value("body"), c.dims, &why))
            throw CliError{why};
    }

    for (const QString& note : in.notes)
        std::printf("note: %s\n", qPrintable(note));
    std::printf("mocap: %s (%d frames in the file)\n", qPrintable(input), in.clip.frameCount());
    std::printf("frames: %d (mocap frames %d..%d)\n", c.frameCount(), c.firstFrame, c.firstFrame + c.frameCount() - 1);
    std::printf("frame time: %g s (%g Hz)\n", c.frameTime, c.take.rate);
    std::printf("rig: %s\n", qPrintable(c.rig));
    std::printf("two-handed frames: %d of %d (wrist distance < %g m)\n", c.twoHandedCount, c.frameCount(),
                options.twoHandedThreshold);
    std::printf("calibration frame: %d (mocap frame %d)\n", c.calibrationFrame, c.firstFrame + c.calibrationFrame);
    std::printf("lowest toe: y = %.4f m (ankle_height is measured from y = 0)\n", c.lowestToeY);
    printBodyDimensions(c.dims);
    std::printf("take: %s (%d trackers)\n", qPrintable(p.value("take")), int(c.take.trackers.size()));
    if (p.isSet("body"))
        std::printf("body: %s\n", qPrintable(p.value("body")));
    return 0;
}

} // namespace kg::cli
