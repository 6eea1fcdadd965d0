// body/swing_phase: the golf backswing/downswing classifier. Its filters' documented
// delays, its decisions on the synthetic drive (synthetic/) with and without
// tracker noise, invariance to where the golfer stands, copyable state, skipped
// samples, and no allocation in update() (global operator new counted here).
#include "body/swing_phase.h"
#include "synthetic/synthetic.h"
#include "synthetic/tracker_noise.h"

#include <QTest>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

using namespace kg;
using namespace kg::body;

namespace {

std::atomic<long> g_allocations{0};

void* countedAlloc(std::size_t n)
{
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1))
        return p;
    throw std::bad_alloc();
}

struct Run {
    std::vector<SwingPhase> phase;
    int switches = 0;
    double agreement = 0.0;                 // fraction of frames matching the true state
    std::vector<double> toDownswing;        // switch times
    std::vector<double> toBackswing;
};

SwingPhaseParams paramsFor(const synthetic::SyntheticTake& s)
{
    SwingPhaseParams p;
    p.pointOffset = s.dims.toolLength;      // the clubhead
    return p;
}

Run classify(const synthetic::SyntheticTake& s, const Transform& world = Transform{})
{
    SwingPhaseClassifier c(paramsFor(s));
    const int tool = s.take.trackerIndex("tool");
    Run r;
    SwingPhase last = SwingPhase::Backswing;
    int agree = 0;
    for (int f = 0; f < s.take.frameCount(); ++f) {
        const double dt = f ? s.take.times[size_t(f)] - s.take.times[size_t(f - 1)] : 0.0;
        const SwingPhase p = c.update(world * s.take.samples[size_t(tool)][size_t(f)].pose, dt);
        r.phase.push_back(p);
        agree += (p == SwingPhase::Downswing) == (s.upperState[size_t(f)] == "downswing");
        if (p != last) {
            ++r.switches;
            (p == SwingPhase::Downswing ? r.toDownswing : r.toBackswing).push_back(s.take.times[size_t(f)]);
            last = p;
        }
    }
    r.agreement = double(agree) / s.take.frameCount();
    return r;
}

synthetic::SyntheticTake golf(double noiseMm, double noiseDeg, unsigned seed)
{
    synthetic::SyntheticSpec spec = synthetic::defaultSpec(synthetic::Motion::GolfSwing);
    spec.noisePosition = noiseMm / 1000.0;
    spec.noiseRotation = noiseDeg;
    spec.seed = seed;
    synthetic::SyntheticTake s;
    QString error;
    if (!synthetic::generate(spec, &s, &error))
        qFatal("%s", qPrintable(error));
    return s;
}

} // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

class TestSwingPhase : public QObject {
    Q_OBJECT

private slots:
    void startsInBackswingAndSkipsBadSamples()
    {
        SwingPhaseClassifier c;
        QCOMPARE(c.phase(), SwingPhase::Backswing);
        QVERIFY(!c.primed());
        const Transform t{Vec3(0, 1, 0), Quat::Identity()};
        c.update(t, 0.0);   // the first sample's dt is not used
        c.update(t, 1.0 / 120);
        QVERIFY(!c.primed());
        c.update(t, 1.0 / 120);
        QVERIFY(c.primed());
        QCOMPARE(c.skippedSamples(), std::uint64_t(0));
        c.update(t, 0.0);
        c.update(t, -1.0);
        c.update(Transform{Vec3(std::nan(""), 0, 0), Quat::Identity()}, 1.0 / 120);
        c.update(t, std::nan(""));
        QCOMPARE(c.skippedSamples(), std::uint64_t(4));
        QCOMPARE(c.phase(), SwingPhase::Backswing);
        QCOMPARE(QString(swingPhaseName(SwingPhase::Downswing)), QString("downswing"));

        SwingPhaseParams bad;
        bad.velocityCutoffHz = -3;
        QVERIFY(!bad.valid());
        QCOMPARE(SwingPhaseClassifier(bad).params().velocityCutoffHz, SwingPhaseParams{}.velocityCutoffHz);
    }

    // A tool accelerating uniformly along its forward axis: the filtered acceleration
    // is exact, and each velocity lags the true one by exactly its documented delay.
    void filtersLagByTheirDocumentedDelay_data()
    {
        QTest::addColumn<double>("rate");
        QTest::newRow("120 Hz") << 120.0;
        QTest::newRow("240 Hz") << 240.0;
        QTest::newRow("60 Hz") << 60.0;
    }

    void filtersLagByTheirDocumentedDelay()
    {
        QFETCH(double, rate);
        const double a = 3.0, dt = 1.0 / rate;
        const Quat q = Quat(Eigen::AngleAxisd(0.7, Vec3(0.3, 1.0, -0.2).normalized()));
        SwingPhaseParams p;
        p.pointOffset = 0.8;
        SwingPhaseClassifier c(p);
        const Vec3 forward = q * Vec3(0, 0, 1);
        double t = 0.0;
        for (int i = 0; i < int(3.0 * rate); ++i) {
            t = i * dt;
            // The point at pointOffset moves by 0.5 a t^2 along the forward axis.
            const Vec3 point = Vec3(0.1, 1.2, -0.3) + 0.5 * a * t * t * forward;
            c.update(Transform{point - q * Vec3(0, p.pointOffset, 0), q}, i ? dt : 0.0);
        }
        QVERIFY((c.acceleration() - Vec3(0, 0, a)).norm() < 1e-6);
        QVERIFY2(std::abs(c.forwardVelocity() - a * (t - c.velocityDelay())) < 1e-6,
                 qPrintable(QString("%1 vs %2").arg(c.forwardVelocity()).arg(a * (t - c.velocityDelay()))));
        QVERIFY(std::abs(c.smoothVelocity().z() - a * (t - c.smoothDelay())) < 1e-6);
        if (rate == 120.0) {   // the numbers in the header
            QVERIFY2(std::abs(c.velocityDelay() - 0.0186) < 0.00005, qPrintable(QString::number(c.velocityDelay())));
            QVERIFY2(std::abs(c.smoothDelay() - 0.0456) < 0.00005, qPrintable(QString::number(c.smoothDelay())));
        }
    }

    // The synthetic drive without noise: the switches are the swing's, the downswing
    // starts within 50 ms of the true top and ends when the club rests at the finish.
    void followsTheSyntheticSwing()
    {
        const synthetic::SyntheticTake s = golf(0, 0, 1);
        const Run r = classify(s);
        QCOMPARE(r.switches, int(2 * s.swings.size()));
        QVERIFY2(r.agreement >= 0.95, qPrintable(QString::number(r.agreement)));
        for (size_t i = 0; i < s.swings.size(); ++i) {
            const double delay = r.toDownswing[i] - s.swings[i].top;
            QVERIFY2(delay >= 0.0 && delay <= 0.050, qPrintable(QString("swing %1: %2 ms").arg(i).arg(delay * 1000)));
            const double rest = r.toBackswing[i] - s.swings[i].finish;
            QVERIFY2(rest >= -0.05 && rest <= 0.1, qPrintable(QString("swing %1: %2 ms").arg(i).arg(rest * 1000)));
        }
    }

    // With tracker noise (2 mm, 0.5 deg per axis on the tool) the state never
    // flickers: exactly two switches per swing, for every seed.
    void neverFlickersWithTrackerNoise()
    {
        for (unsigned seed = 1; seed <= 10; ++seed) {
            const synthetic::SyntheticTake s = golf(2.0, 0.5, seed);
            const Run r = classify(s);
            QVERIFY2(r.switches == int(2 * s.swings.size()),
                     qPrintable(QString("seed %1: %2 switches").arg(seed).arg(r.switches)));
            QVERIFY2(r.agreement >= 0.95, qPrintable(QString("seed %1: %2").arg(seed).arg(r.agreement)));
            for (size_t i = 0; i < s.swings.size(); ++i) {
                const double delay = r.toDownswing[i] - s.swings[i].top;
                QVERIFY2(delay >= -0.02 && delay <= 0.065,
                         qPrintable(QString("seed %1 swing %2: %3 ms").arg(seed).arg(i).arg(delay * 1000)));
            }
        }
    }

    // The decision uses the tool's own frame: moving and turning the whole take in
    // the world changes nothing.
    void independentOfWhereTheGolferStands()
    {
        const synthetic::SyntheticTake s = golf(0, 0, 1);
        const Transform elsewhere{Vec3(3.0, 0.2, -5.0), Quat(Eigen::AngleAxisd(2.1, Vec3::UnitY()))
                                                            * Quat(Eigen::AngleAxisd(0.1, Vec3::UnitX()))};
        QVERIFY(classify(s).phase == classify(s, elsewhere).phase);
    }

    void aStillNoisyToolStaysInBackswing()
    {
        synthetic::TrackerNoise noise(5, 0.002, 0.5);
        SwingPhaseClassifier c;
        const Transform address{Vec3(0.0, 0.9, 0.3), Quat(Eigen::AngleAxisd(2.4, Vec3::UnitX()))};
        for (int i = 0; i < 120 * 60; ++i)
            QCOMPARE(c.update(noise.apply(address), 1.0 / 120), SwingPhase::Backswing);
    }

    // Copying carries the filters and the state (as across a plan swap): the copy
    // continues exactly like the original; a fresh classifier does not.
    void copiesCarryTheState()
    {
        const synthetic::SyntheticTake s = golf(2.0, 0.5, 3);
        const int tool = s.take.trackerIndex("tool");
        const int split = int(std::lround((s.swings[0].top + 0.1) * s.take.rate));   // mid-downswing
        SwingPhaseClassifier original(paramsFor(s));
        for (int f = 0; f < split; ++f)
            original.update(s.take.samples[size_t(tool)][size_t(f)].pose, f ? 1.0 / s.take.rate : 0.0);
        QCOMPARE(original.phase(), SwingPhase::Downswing);
        SwingPhaseClassifier copy = original;
        SwingPhaseClassifier fresh(paramsFor(s));
        bool freshDiffers = false;
        for (int f = split; f < s.take.frameCount(); ++f) {
            const Transform& pose = s.take.samples[size_t(tool)][size_t(f)].pose;
            const SwingPhase a = original.update(pose, 1.0 / s.take.rate);
            QCOMPARE(copy.update(pose, 1.0 / s.take.rate), a);
            QVERIFY(copy.velocity() == original.velocity() && copy.acceleration() == original.acceleration());
            freshDiffers |= fresh.update(pose, 1.0 / s.take.rate) != a;
        }
        QVERIFY(freshDiffers);
    }

    void updateNeverAllocates()
    {
        const synthetic::SyntheticTake s = golf(2.0, 0.5, 1);
        const int tool = s.take.trackerIndex("tool");
        SwingPhaseClassifier c(paramsFor(s));
        {   // the counter sees allocations (escaping through a volatile, so none is elided)
            const long start = g_allocations.load();
            static int* volatile sink = nullptr;
            sink = new int(3);
            QVERIFY(g_allocations.load() > start);
            delete sink;
        }
        const long before = g_allocations.load();
        int downswingFrames = 0;
        for (int f = 0; f < s.take.frameCount(); ++f)
            downswingFrames += c.update(s.take.samples[size_t(tool)][size_t(f)].pose, f ? 1.0 / s.take.rate : 0.0)
                == SwingPhase::Downswing;
        const long after = g_allocations.load();
        QCOMPARE(after - before, 0L);
        QVERIFY(downswingFrames > 0);
    }
};

QTEST_GUILESS_MAIN(TestSwingPhase)
#include "tst_swing_phase.moc"
