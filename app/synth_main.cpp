// kinegraph-synth: writes a synthetic take (synthetic/synthetic.h) as a take file and prints
// what it holds.
//
//   kinegraph-synth --motion NAME --out TAKE.csv [--rate HZ] [--seed N]
//                   [--repetitions N] [--noise-mm X] [--noise-deg X]
//
// Exit code 0 on success; 1 with one line on stderr naming the problem otherwise.
#include "synthetic/synthetic.h"

#include "body/euler.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace kg;

namespace {

int fail(const QString& why)
{
    std::fprintf(stderr, "kinegraph-synth: %s\n", qPrintable(why));
    return 1;
}

int frameAt(const synthetic::SyntheticTake& s, double t)
{
    return std::clamp(int(std::lround(t * s.take.rate)), 1, s.take.frameCount() - 2);
}

Vec3 at(const synthetic::SyntheticTake& s, int f, body::Joint j) { return s.truth[size_t(f)].joints[size_t(body::idx(j))].position; }

double yawDeg(const synthetic::SyntheticTake& s, int f, body::Joint j)
{
    return body::eulerYXZFromQuat(s.truth[size_t(f)].joints[size_t(body::idx(j))].rotation).ry * 180.0 / M_PI;
}

void printGolf(const synthetic::SyntheticTake& s)
{
    const double dt = 1.0 / s.take.rate;
    for (size_t i = 0; i < s.swings.size(); ++i) {
        const synthetic::SwingEvents& e = s.swings[i];
        const int fi = frameAt(s, e.impact), ft = frameAt(s, e.top);
        const double speed =
            (at(s, fi + 1, body::Joint::ToolTip) - at(s, fi - 1, body::Joint::ToolTip)).norm() / (2.0 * dt);
        auto hinge = [&](int f) {
            const Vec3 arm = (at(s, f, body::Joint::LeftWrist) - at(s, f, body::Joint::LeftShoulder)).normalized();
            const Vec3 shaft = (at(s, f, body::Joint::ToolTip) - at(s, f, body::Joint::Tool)).normalized();
            return std::acos(std::clamp(arm.dot(shaft), -1.0, 1.0)) * 180.0 / M_PI;
        };
        std::printf("swing %zu: backswing %.3f s, downswing %.3f s, tempo %.2f; clubhead %.1f m/s at impact; "
                    "pelvis %.0f / %.0f deg, shoulders %.0f / %.0f deg, hinge %.0f / %.0f deg (top / impact)\n",
                    i + 1, e.top - e.takeaway, e.impact - e.top, (e.top - e.takeaway) / (e.impact - e.top), speed,
                    yawDeg(s, ft, body::Joint::Waist), yawDeg(s, fi, body::Joint::Waist),
                    yawDeg(s, ft, body::Joint::Chest), yawDeg(s, fi, body::Joint::Chest), hinge(ft), hinge(fi));
    }
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("kinegraph-synth");
    QCommandLineParser p;
    p.setApplicationDescription("Writes a synthetic take with ground truth motion as a take file.");
    p.addHelpOption();
    const QCommandLineOption motion("motion", "One of: " + synthetic::motionNames().join(", ") + ".", "NAME");
    const QCommandLineOption out("out", "The take file to write.", "TAKE.csv");
    const QCommandLineOption rate("rate", "Frame rate in Hz (default: the motion's).", "HZ");
    const QCommandLineOption seed("seed", "Noise seed (default 1).", "N", "1");
    const QCommandLineOption reps("repetitions", "Repetitions of the motion (default: the motion's).", "N");
    const QCommandLineOption noiseMm("noise-mm", "Position noise std dev, millimetres (default 0).", "X", "0");
    const QCommandLineOption noiseDeg("noise-deg", "Rotation noise std dev, degrees (default 0).", "X", "0");
    p.addOptions({motion, out, rate, seed, reps, noiseMm, noiseDeg});
    p.process(app);

    synthetic::Motion m;
    if (!p.isSet(motion) || !synthetic::motionFromName(p.value(motion), &m))
        return fail(QStringLiteral("--motion must be one of: %1").arg(synthetic::motionNames().join(", ")));
    if (!p.isSet(out))
        return fail(QStringLiteral("--out TAKE.csv is required"));
    synthetic::SyntheticSpec spec = synthetic::defaultSpec(m);
    bool ok = true;
    auto number = [&](const QCommandLineOption& o, double* v) {
        if (!p.isSet(o))
            return true;
        *v = p.value(o).toDouble(&ok);
        return ok;
    };
    double r = spec.rate, s = spec.seed, n = spec.repetitions, mm = 0.0, deg = 0.0;
    if (!number(rate, &r) || !number(seed, &s) || !number(reps, &n) || !number(noiseMm, &mm) || !number(noiseDeg, &deg)
        || s < 0 || s != std::floor(s) || n != std::floor(n))
        return fail(QStringLiteral("--rate, --seed, --repetitions, --noise-mm and --noise-deg take numbers "
                                   "(seed and repetitions whole)"));
    spec.rate = r;
    spec.seed = unsigned(s);
    spec.repetitions = int(n);
    spec.noisePosition = mm / 1000.0;
    spec.noiseRotation = deg;

    synthetic::SyntheticTake take;
    QString error;
    if (!synthetic::generate(spec, &take, &error))
        return fail(error);
    if (!take::saveTake(p.value(out), take.take, &error))
        return fail(error);
    std::printf("%s: %d frames, %.2f s at %g Hz, %lld bytes\n", qPrintable(p.value(out)), take.take.frameCount(),
                take.take.times.back(), spec.rate, static_cast<long long>(QFileInfo(p.value(out)).size()));
    for (int l = 0; l < body::kLimbCount; ++l) {
        const body::Limb limb = body::Limb(l);
        const body::LimbJoints j = body::limbJoints(limb);
        double lo = 1e9, hi = 0.0;
        for (int f = 0; f < take.take.frameCount(); ++f) {
            const double d = (at(take, f, j.end) - at(take, f, j.root)).norm()
                / (take.dims.upperLength(limb) + take.dims.lowerLength(limb));
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
        const auto& sw = take.swivelDeg[size_t(l)];
        std::printf("  %-9s reach %.3f .. %.3f, swivel %.1f .. %.1f deg\n", body::limbName(limb), lo, hi,
                    *std::min_element(sw.begin(), sw.end()), *std::max_element(sw.begin(), sw.end()));
    }
    if (m == synthetic::Motion::GolfSwing)
        printGolf(take);
    return 0;
}
