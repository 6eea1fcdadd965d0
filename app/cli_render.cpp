// kinegraph-cli render: runs a graph offline and renders frames of a pose channel
// to PNG with the editor's viewport renderer (ui/viewport: the same scene, shaders
// and HUD), for documents and tests. Needs OpenGL: a display, or xvfb-run on a
// headless machine (the message says so). main() makes a QGuiApplication for this
// command only, on the offscreen platform unless QT_QPA_PLATFORM says otherwise.
//
// The camera frames the performer at the first rendered frame and then stays (so
// the motion shows), unless --follow re-frames every frame. Files: OUT/frame_NNNNNN.png,
// NNNNNN the graph frame. Control (main) thread.
#include "cli_commands.h"
#include "cli_common.h"
#include "runs/graph_edit.h"
#include "runs/offline_run.h"

#include "nodes/body/pose_channel.h"
#include "ui/viewport/offscreen_viewport.h"

#include <QCommandLineParser>
#include <QDir>

#include <cstdio>

namespace kg::cli {

using namespace kg::runs;   // the runners this command drives
namespace {

struct FrameRange {
    std::int64_t first = 0, last = 0;
};

FrameRange parseFrames(const QString& text)
{
    const QStringList parts = text.split(':');
    bool okA = false, okB = false;
    FrameRange r;
    r.first = parts.value(0).toLongLong(&okA);
    r.last = parts.size() == 2 ? parts[1].toLongLong(&okB) : r.first;
    if (parts.size() == 1)
        okB = okA;
    if (!okA || !okB || parts.size() > 2 || r.first < 0 || r.last < r.first || r.last - r.first >= 100000)
        throw CliError{QStringLiteral("render: --frames '%1' is not A:B (0 <= A <= B, at most 100000 frames)").arg(text), 2};
    return r;
}

QSize parseSize(const QString& text)
{
    const QStringList parts = text.toLower().split('x');
    bool okW = false, okH = false;
    const int w = parts.value(0).toInt(&okW), h = parts.value(1).toInt(&okH);
    if (parts.size() != 2 || !okW || !okH || w < 16 || h < 16 || w > 8192 || h > 8192)
        throw CliError{QStringLiteral("render: --size '%1' is not WxH (16 to 8192 pixels each)").arg(text), 2};
    return {w, h};
}

} // namespace

namespace {

void addRenderOptions(QCommandLineParser& p)
{
    p.setApplicationDescription("Run a graph offline and render frames of its skeleton to PNG with the viewport's renderer "
                                "(OpenGL: needs a display, or xvfb-run).");
    p.addHelpOption();
    p.addPositionalArgument("graph", "The .kgraph file to run.");
    p.addOption({"frames", "Graph frames to render, A:B inclusive (default 0:0).", "A:B", "0:0"});
    p.addOption({"out", "Folder for the PNGs (made if missing).", "DIR"});
    p.addOption({"rate", graphRateHelp(), "HZ"});
    p.addOption({"size", "Image size in pixels (default 960x720).", "WxH", "960x720"});
    p.addOption({"channel", "Pose channel (default: the graph's Skeleton Render node's).", "NAME"});
    p.addOption({"camera", "front, side, top or three-quarter (default).", "VIEW", "three-quarter"});
    p.addOption({"follow", "Frame the performer in every image (default: the first, then hold)."});
    p.addOption({"no-ghost", "Do not draw the mocap truth."});
    p.addOption({"no-hud", "Do not draw the HUD."});
    p.addOption({"set", "Override a parameter (repeatable).", "NODE.PARAM=VALUE"});
    p.addOption({"plugins", "Also load node plugins from this folder (repeatable).", "DIR"});
}

// Ghost, HUD and camera preset as the options say (three-quarter is the camera's own).
void setUpViewport(ui::OffscreenViewport& viewport, const QCommandLineParser& p, const QString& channel, const QString& view)
{
    viewport.options().ghost = !p.isSet("no-ghost");
    viewport.setHudEnabled(!p.isSet("no-hud"));
    viewport.setHudChannel(channel);
    if (view == "front")
        viewport.camera().setPreset(ui::OrbitCamera::Preset::Front);
    else if (view == "side")
        viewport.camera().setPreset(ui::OrbitCamera::Preset::Side);
    else if (view == "top")
        viewport.camera().setPreset(ui::OrbitCamera::Preset::Top);
}

} // namespace

int renderCommand(const QStringList& args)
{
    QCommandLineParser p;
    addRenderOptions(p);
    if (!p.parse(args))
        throw CliError{QStringLiteral("render: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    if (p.positionalArguments().size() != 1)
        throw CliError{QStringLiteral("render: expected one GRAPH file (try render --help)"), 2};
    if (!p.isSet("out"))
        throw CliError{QStringLiteral("render: --out DIR is required"), 2};
    const FrameRange frames = parseFrames(p.value("frames"));
    const QSize size = parseSize(p.value("size"));
    const QString view = p.value("camera");
    if (!QStringList{"front", "side", "top", "three-quarter"}.contains(view))
        throw CliError{QStringLiteral("render: --camera '%1' is not front, side, top or three-quarter").arg(view), 2};

    NodeRegistry registry;
    setUpRegistry(registry, p.values("plugins"));
    GraphDocument doc(registry);
    const QString path = p.positionalArguments().first();
    loadGraphOrThrow(path, doc);
    const double rate = graphRateOption(p, doc, QStringLiteral("render"));
    GraphEditor g(doc, path);
    g.applySets(p.values("set"));
    QString channel = p.value("channel");
    if (channel.isEmpty()) {
        const NodeId render = g.single("body.skeleton_render", {}, "--channel NAME");
        channel = g.param(render, "channel").toString();
    }

    const QString outDir = p.value("out");
    if (!QDir().mkpath(outDir))
        throw CliError{QStringLiteral("render: cannot make the folder %1").arg(outDir)};

    ui::OffscreenViewport viewport;
    QString why;
    if (!viewport.initialize(ui::OffscreenViewport::Backend::OpenGL, size, 4, &why))
        throw CliError{QStringLiteral("render: %1").arg(why)};
    setUpViewport(viewport, p, channel, view);

    // Hold the channel before the plan is made, so the render node publishes into it.
    std::shared_ptr<nodes::PoseChannel> poses = nodes::poseChannel(channel);
    std::unique_ptr<Plan> plan = compileForRun(doc, nullptr, rate, path, runs::Mismatches::Keep);
    for (const QString& m : plan->mismatches())   // a picture, not a result: said, not refused
        std::fprintf(stderr, "render: %s: %s\n", qPrintable(path), qPrintable(m));

    std::int64_t frame = 0, written = 0;
    bool framed = false;
    QString failure;
    nodes::ViewFrame v;
    OfflineRunOptions options;
    options.frames = frames.last + 1;
    options.rate = rate;
    options.drainEvery = 1;
    options.label = path;
    options.drain = [&] {
        if (!poses->readLatest(&v) || !failure.isEmpty())
            return;
        frame = v.frame;
        if (frame < frames.first || frame > frames.last)
            return;
        if (!framed || p.isSet("follow")) {
            viewport.scene().build(v, viewport.options());
            QVector3D centre;
            float radius = 0;
            viewport.scene().bounds(&centre, &radius);
            viewport.camera().frame(centre, radius);
            framed = true;
        }
        QString e;
        const QImage image = viewport.render(v, &e);
        const QString file = QDir(outDir).filePath(QStringLiteral("frame_%1.png").arg(frame, 6, 10, QLatin1Char('0')));
        if (image.isNull())
            failure = QStringLiteral("render: frame %1: %2").arg(frame).arg(e);
        else if (!image.save(file))
            failure = QStringLiteral("render: cannot write %1").arg(file);
        else
            ++written;
    };
    runPlanOffline(std::move(plan), options);
    if (!failure.isEmpty())
        throw CliError{failure};
    if (written == 0)
        throw CliError{QStringLiteral("render: nothing was published on channel '%1' (is a Skeleton Render node on it?)").arg(channel)};
    std::printf("render: %lld frames of channel '%s' to %s (%dx%d, %s)\n", static_cast<long long>(written),
                channel.toLocal8Bit().constData(), QDir::toNativeSeparators(outDir).toLocal8Bit().constData(), size.width(),
                size.height(), viewport.backendName().toLocal8Bit().constData());
    return 0;
}

} // namespace kg::cli
