// kinegraph-cli convert: a mocap file -> a virtual take (CSV) and body dimensions
// (JSON), with the construction of capture/virtual_capture.h.
#include "cli_commands.h"
#include "cli_common.h"
#include "cli_mocap.h"
#include "body/body_file.h"

#include <QCommandLineParser>

#include <cstdio>

namespace kg::cli {

namespace {

QString pair(const std::array<double, 2>& v) { return QStringLiteral("%1 / %2 m").arg(v[0], 0, 'f', 4).arg(v[1], 0, 'f', 4); }
QString vec(const Vec3& v)
{
    return QStringLiteral("(%1, %2, %3) m").arg(v.x(), 0, 'f', 4).arg(v.y(), 0, 'f', 4).arg(v.z(), 0, 'f', 4);
}

void printDims(const body::BodyDimensions& d)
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

} // namespace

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
    printDims(c.dims);
    std::printf("take: %s (%d trackers)\n", qPrintable(p.value("take")), int(c.take.trackers.size()));
    if (p.isSet("body"))
        std::printf("body: %s\n", qPrintable(p.value("body")));
    return 0;
}

} // namespace kg::cli
