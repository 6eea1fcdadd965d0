// Take files: CSV round trip (bit-exact doubles), metadata, invalid samples, and
// every parse error naming file, line and column.
#include "take/take.h"

#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace kg;
using namespace kg::take;

class TestTake : public QObject {
    Q_OBJECT

private slots:
    // A take handed over in memory (canonicalTake) is exactly what a save and load
    // would give: odd quality, stale timestamps, junk in invalid samples and quaternions
    // slightly off unit length included.
    void canonicalTakeEqualsASaveAndLoad()
    {
        Take t;
        for (const char* name : {"shoulder", "tool"})
            t.addTracker(name);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-2, 2);
        for (int f = 0; f < 40; ++f) {
            t.addFrame(f / 60.0);
            for (auto& column : t.samples) {
                TrackerSample& s = column.back();
                Quat q = Quat::UnitRandom();
                if (f % 5 == 0)
                    q.coeffs() *= 1.0 + 1e-9;   // off unit length: normalised by the loader
                s.pose = Transform{Vec3(u(rng), u(rng), u(rng)), q};
                s.valid = (f % 6) != 2;
                s.quality = 0.5f;
                s.timestamp = -1.0;
            }
        }
        Take read;
        QString why;
        QVERIFY2(parseTake(takeToCsv(t), "t.csv", &read, &why), qPrintable(why));
        const Take mem = canonicalTake(t);
        QCOMPARE(mem.times, read.times);
        for (std::size_t c = 0; c < read.samples.size(); ++c)
            for (std::size_t f = 0; f < read.samples[c].size(); ++f) {
                const TrackerSample& a = mem.samples[c][f];
                const TrackerSample& b = read.samples[c][f];
                QCOMPARE(a.valid, b.valid);
                QCOMPARE(a.quality, b.quality);
                QCOMPARE(a.timestamp, b.timestamp);
                QVERIFY(a.pose.position == b.pose.position);
                QVERIFY(a.pose.rotation.coeffs() == b.pose.rotation.coeffs());
            }
    }

    void roundTripIsExact()
    {
        Take t;
        t.rate = 120;
        t.source = "unit test";
        for (const char* name : {"shoulder", "waist", "tool"})
            t.addTracker(name);
        std::mt19937 rng(2);
        std::uniform_real_distribution<double> u(-2, 2);
        for (int f = 0; f < 50; ++f) {
            t.addFrame(f / 120.0);
            for (auto& column : t.samples) {
                TrackerSample& s = column.back();
                s.pose = Transform{Vec3(u(rng), u(rng), u(rng)), Quat::UnitRandom()};
                s.valid = (f % 7) != 3;
                s.timestamp = f / 120.0;
            }
        }
        QTemporaryDir dir;
        QString why;
        QVERIFY(saveTake(dir.filePath("t.csv"), t, &why));
        Take back;
        QVERIFY2(loadTake(dir.filePath("t.csv"), &back, &why), qPrintable(why));
        QCOMPARE(back.trackers, t.trackers);
        QCOMPARE(back.rate, 120.0);
        QCOMPARE(back.source, QString("unit test"));
        QCOMPARE(back.frameCount(), 50);
        for (int tr = 0; tr < 3; ++tr)
            for (int f = 0; f < 50; ++f) {
                const TrackerSample& a = t.samples[size_t(tr)][size_t(f)];
                const TrackerSample& b = back.samples[size_t(tr)][size_t(f)];
                QCOMPARE(b.valid, a.valid);
                if (a.valid) {
                    QCOMPARE(b.pose.position, a.pose.position);   // shortest round-trip text: exact
                    QVERIFY(b.pose.rotation.coeffs().isApprox(a.pose.rotation.coeffs(), 1e-15));
                }
            }
        // After one load (quaternions normalised, invalid poses dropped) the text is stable.
        Take again;
        QVERIFY(parseTake(takeToCsv(back), "again.csv", &again, &why));
        QCOMPARE(takeToCsv(again), takeToCsv(back));
        QCOMPARE(back.trackerIndex("tool"), 2);
    }

    void parseErrors_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("expected");
        const QByteArray head = "# kinegraph-take 1\n# rate 60\ntime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.valid\n";
        QTest::newRow("no magic") << QByteArray("time,a.px\n") << "take.csv:1: not a Kinegraph take";
        QTest::newRow("newer version") << QByteArray("# kinegraph-take 7\n") << "take.csv:1: take format version '7'";
        QTest::newRow("bad rate") << QByteArray("# kinegraph-take 1\n# rate fast\n") << "take.csv:2: rate 'fast'";
        QTest::newRow("header width") << QByteArray("# kinegraph-take 1\ntime,a.px,a.py\n") << "take.csv:2: header must be";
        QTest::newRow("header name") << QByteArray("# kinegraph-take 1\ntime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.ok\n")
                                     << "column 9: expected 'a.valid'";
        QTest::newRow("short row") << head + "0,1,2\n" << "take.csv:4: 3 values, expected 9";
        QTest::newRow("not a number") << head + "0,1,2,3,abc,0,0,0,1\n" << "take.csv:4: column 5 (a.qw): 'abc' is not a number";
        QTest::newRow("nan in valid sample") << head + "0,nan,0,0,1,0,0,0,1\n" << "take.csv:4: tracker 'a'";
        QTest::newRow("zero quaternion") << head + "0,0,0,0,0,0,0,0,1\n" << "non-zero quaternion";
        QTest::newRow("time backwards") << head + "1,0,0,0,1,0,0,0,1\n0.5,0,0,0,1,0,0,0,1\n" << "take.csv:5: column 1 (time)";
        QTest::newRow("no header") << QByteArray("# kinegraph-take 1\n") << "no header line";
    }

    void parseErrors()
    {
        QFETCH(QByteArray, text);
        QFETCH(QString, expected);
        Take t;
        QString why;
        QVERIFY(!parseTake(text, "take.csv", &t, &why));
        QVERIFY2(why.contains(expected), qPrintable(why));
        QVERIFY(why.startsWith("take.csv:"));
    }

    void invalidSamplesMayHoldAnything()
    {
        const QByteArray text = "# kinegraph-take 1\ntime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.valid\n"
                                "0,nan,nan,nan,0,0,0,0,0\n0.01,1,2,3,1,0,0,0,1\n";
        Take t;
        QString why;
        QVERIFY2(parseTake(text, "t.csv", &t, &why), qPrintable(why));
        QCOMPARE(t.frameCount(), 2);
        QVERIFY(!t.samples[0][0].valid);
        QVERIFY(t.samples[0][1].valid);
        QCOMPARE(t.samples[0][1].pose.position, Vec3(1, 2, 3));
        QCOMPARE(t.rate, 120.0);   // default when no rate line
    }
};

QTEST_GUILESS_MAIN(TestTake)
#include "tst_take.moc"
