// Take files: CSV round trip (bit-exact doubles), metadata, invalid samples, and
// every parse error naming file, line and column.
#include "take/take.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using namespace kg;
using namespace kg::take;

namespace {

// Parses `rows` under a header of one tracker 'a' at 100 Hz; false (with a warning) when refused.
bool parsedOneTracker(const QByteArray& rows, Take* out)
{
    QString why;
    if (parseTake("# kinegraph-take 1\n# rate 100\ntime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.valid\n" + rows, "t.csv", out,
                  &why))
        return true;
    qWarning("%s", qPrintable(why));
    return false;
}

} // namespace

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
        const QByteArray magic = "# kinegraph-take 1\n# rate 60\n";
        const QByteArray head = magic + "time,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.valid\n";
        QTest::newRow("no magic") << QByteArray("time,a.px\n") << "take.csv:1: not a Kinegraph take";
        QTest::newRow("metadata before magic") << QByteArray("# rate 60\n# kinegraph-take 1\n")
                                               << "take.csv:1: not a Kinegraph take";
        QTest::newRow("newer version") << QByteArray("# kinegraph-take 7\n") << "take.csv:1: take format version '7'";
        QTest::newRow("bad rate") << QByteArray("# kinegraph-take 1\n# rate fast\n")
                                  << "take.csv:2: rate 'fast' is not a number of Hz from 0.1 to 100000";
        QTest::newRow("rate inf") << QByteArray("# kinegraph-take 1\n# rate inf\n")
                                  << "take.csv:2: rate 'inf' is not a number of Hz from 0.1 to 100000";
        QTest::newRow("rate 1e-300") << QByteArray("# kinegraph-take 1\n# rate 1e-300\n")
                                     << "take.csv:2: rate '1e-300' is not a number of Hz";
        QTest::newRow("rate 1e6") << QByteArray("# kinegraph-take 1\n# rate 1e6\n") << "take.csv:2: rate '1e6'";
        QTest::newRow("second rate") << magic + "# rate 30\n" << "take.csv:3: a second '# rate' line";
        QTest::newRow("no rate line") << QByteArray("# kinegraph-take 1\ntime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.valid\n")
                                      << "take.csv:2: no '# rate HZ' line before the header";
        QTest::newRow("header width") << magic + "time,a.px,a.py\n" << "take.csv:3: header must be";
        QTest::newRow("header name") << magic + "time,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.ok\n"
                                     << "take.csv:3: column 9: expected 'a.valid', found 'a.ok'";
        QTest::newRow("short row") << head + "0,1,2\n" << "take.csv:4: 3 values, expected 9";
        QTest::newRow("not a number") << head + "0,1,2,3,abc,0,0,0,1\n" << "take.csv:4: column 5 (a.qw): 'abc' is not a number";
        QTest::newRow("nan in valid sample") << head + "0,nan,0,0,1,0,0,0,1\n"
                                             << "take.csv:4: column 2 (a.px): 'nan' is not a position within +-10000 m";
        QTest::newRow("position 1e308") << head + "0,0,1e308,0,1,0,0,0,1\n"
                                        << "take.csv:4: column 3 (a.py): '1e308' is not a position within +-10000 m";
        QTest::newRow("zero quaternion") << head + "0,0,0,0,0,0,0,0,1\n"
                                         << "take.csv:4: columns 5-8 (a.qw..qz): quaternion ('0', '0', '0', '0') has length 0";
        QTest::newRow("qw 1e300") << head + "0,0,0,0,1e300,0,0,0,1\n"
                                  << "take.csv:4: columns 5-8 (a.qw..qz): quaternion ('1e300', '0', '0', '0') has length "
                                     "1e+300, not 1 within 0.001";
        QTest::newRow("quaternion 1 percent long") << head + "0,0,0,0,1.01,0,0,0,1\n"
                                                   << "has length 1.01, not 1 within 0.001";
        QTest::newRow("inf in quaternion") << head + "0,0,0,0,inf,0,0,0,1\n" << "('inf', '0', '0', '0') has length nan";
        QTest::newRow("valid 0.5") << head + "0,0,0,0,1,0,0,0,0.5\n" << "take.csv:4: column 9 (a.valid): '0.5' is not 0 or 1";
        QTest::newRow("valid nan") << head + "0,0,0,0,1,0,0,0,nan\n" << "take.csv:4: column 9 (a.valid): 'nan' is not 0 or 1";
        QTest::newRow("time backwards") << head + "1,0,0,0,1,0,0,0,1\n0.5,0,0,0,1,0,0,0,1\n"
                                        << "take.csv:5: column 1 (time): '0.5' goes back from the previous frame's 1 s";
        // Issue 24: a take whose times repeat (all 0) or jump plays a frozen pose.
        QTest::newRow("time repeated") << head + "0,0,0,0,1,0,0,0,1\n0,0,0,0,1,0,0,0,1\n"
                                       << "take.csv:5: column 1 (time): '0' repeats the previous frame's time (times must increase)";
        QTest::newRow("time jumps 1e6 s") << head + "0,0,0,0,1,0,0,0,1\n1e6,0,0,0,1,0,0,0,1\n"
                                          << "take.csv:5: column 1 (time): '1e6' is 1e+06 s after the previous frame's 0 s: a "
                                             "gap above 5 s";
        QTest::newRow("time -1e308") << head + "-1e308,0,0,0,1,0,0,0,1\n"
                                     << "take.csv:4: column 1 (time): '-1e308' is not a time within +-1e+07 s";
        QTest::newRow("time inf") << head + "inf,0,0,0,1,0,0,0,1\n" << "take.csv:4: column 1 (time): 'inf' is not a time";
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

    // A take cut mid-line (a recording killed mid-write): the complete frames and a
    // warning with the line and the counts. The same short line followed by a line end
    // or by more lines is an error.
    void cutTakeReadsTheCompleteFrames_data()
    {
        QTest::addColumn<QByteArray>("rows");
        QTest::addColumn<int>("frames");
        QTest::addColumn<QString>("warning");
        const QByteArray row0 = "0,1,2,3,1,0,0,0,1\n";
        QTest::newRow("cut in a number") << row0 + "0.01,1,2" << 1
                                         << "t.csv:5: the last line is incomplete (3 of 9 values, no line end: a recording "
                                            "cut off?); read 1 complete frames";
        QTest::newRow("cut after a comma") << row0 + "0.01,1,2,3,1,0,0,0," << 1 << "t.csv:5: the last line is incomplete (9 of 9 values";
        QTest::newRow("cut in the first row") << QByteArray("0,1") << 0 << "t.csv:4: the last line is incomplete (2 of 9 values";
        QTest::newRow("whole, no final line end") << row0 + "0.01,1,2,3,1,0,0,0,0" << 2 << "";
    }

    void cutTakeReadsTheCompleteFrames()
    {
        QFETCH(QByteArray, rows);
        QFETCH(int, frames);
        QFETCH(QString, warning);
        Take t;
        QVERIFY(parsedOneTracker(rows, &t));
        QCOMPARE(t.frameCount(), frames);
        if (warning.isEmpty())
            QVERIFY2(t.warning.isEmpty(), qPrintable(t.warning));
        else
            QVERIFY2(t.warning.startsWith(warning), qPrintable(t.warning));
        if (frames > 0)
            QCOMPARE(t.samples[0][0].pose.position, Vec3(1, 2, 3));
    }

    void shortLineBeforeTheEndIsAnError_data()
    {
        QTest::addColumn<QByteArray>("rows");
        QTest::addColumn<QString>("expected");
        QTest::newRow("line end after it") << QByteArray("0,1,2,3,1,0,0,0,1\n0.01,1,2\n") << "t.csv:5: 3 values, expected 9";
        QTest::newRow("blanks after its line end") << QByteArray("0,1,2,3,1,0,0,0,1\n0.01,1,2\n  ") << "t.csv:5: 3 values, expected 9";
        QTest::newRow("more lines after it") << QByteArray("0,1,2\n0.01,1,2,3,1,0,0,0,1") << "t.csv:4: 3 values, expected 9";
        QTest::newRow("bad value in a whole last line") << QByteArray("0,1,2,3,x,0,0,0,1") << "t.csv:4: column 5 (a.qw): 'x' is not a number";
    }

    void shortLineBeforeTheEndIsAnError()
    {
        QFETCH(QByteArray, rows);
        QFETCH(QString, expected);
        Take t;
        QString why;
        QVERIFY(!parseTake("# kinegraph-take 1\n# rate 100\ntime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.valid\n" + rows, "t.csv", &t, &why));
        QVERIFY2(why.startsWith(expected), qPrintable(why));
    }

    void invalidSamplesMayHoldAnything()
    {
        Take t;
        QVERIFY(parsedOneTracker("0,nan,nan,nan,0,0,0,0,0\n0.01,1,2,3,1,0,0,0,1\n", &t));
        QCOMPARE(t.frameCount(), 2);
        QVERIFY(!t.samples[0][0].valid);
        QVERIFY(t.samples[0][1].valid);
        QCOMPARE(t.samples[0][1].pose.position, Vec3(1, 2, 3));
        QCOMPARE(t.rate, 100.0);
    }

    // Inside the stated tolerance (| |q| - 1 | <= 1e-3) a quaternion is normalised.
    void quaternionNearUnitIsNormalised()
    {
        Take t;
        QVERIFY(parsedOneTracker("0,0,0,0,1.0009,0,0,0,1\n0.01,0,0,0,0,0,0.9991,0,1\n", &t));
        QCOMPARE(t.samples[0][0].pose.rotation.norm(), 1.0);
        QCOMPARE(t.samples[0][1].pose.rotation.norm(), 1.0);
        QCOMPARE(t.samples[0][1].pose.rotation.y(), 1.0);
    }

    // A lone CR ends a line, as LF and CRLF do: the same take, the same line numbers.
    void crOnlyAndCrlfLineEndsReadAsLines()
    {
        const QByteArray lf = "# kinegraph-take 1\n# rate 50\ntime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.valid\n"
                              "0,1,2,3,1,0,0,0,1\n0.02,4,5,6,1,0,0,0,1\n";
        for (const char* end : {"\r", "\r\n"}) {
            QByteArray other = lf;
            other.replace("\n", end);
            Take a, b;
            QString why;
            QVERIFY2(parseTake(lf, "t.csv", &a, &why), qPrintable(why));
            QVERIFY2(parseTake(other, "t.csv", &b, &why), qPrintable(why));
            QCOMPARE(takeToCsv(b), takeToCsv(a));
            QVERIFY(!parseTake(other + "x", "t.csv", &b, &why));
            QCOMPARE(why, QString("t.csv:6: 1 values, expected 9"));
        }
    }

    // Huge lines give a short message: quoted input is cut at 80 characters.
    void hugeLinesGiveShortMessages_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("expected");
        const QByteArray junk(2'000'000, 'x');
        const QByteArray head = "# kinegraph-take 1\n# rate 60\ntime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.valid\n";
        QTest::newRow("2 MB single line") << "# kinegraph-take " + junk << "take.csv:1: take format version 'xxx";
        QTest::newRow("2 MB rate") << "# kinegraph-take 1\n# rate 1" + junk << "take.csv:2: rate '1xx";
        QTest::newRow("2 MB column name") << "# kinegraph-take 1\n# rate 60\ntime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a."
                                                 + junk + "\n"
                                          << "take.csv:3: column 9: expected 'a.valid', found 'a.xxx";
        QTest::newRow("2 MB cell") << head + "0,1" + junk + ",0,0,1,0,0,0,1\n" << "take.csv:4: column 2 (a.px): '1xxx";
        // A CR-only take of ~850 KB whose last row is bad: the message names its line.
        QByteArray cr = "# kinegraph-take 1\r# rate 60\rtime,a.px,a.py,a.pz,a.qw,a.qx,a.qy,a.qz,a.valid\r";
        int line = 3;
        for (int f = 0; f < 30000; ++f, ++line)
            cr += QByteArray::number(f) + ",0.1,1.2,0.3,1,0,0,0,1\r";
        cr += "30000,0.1,1.2,0.3,1,0,0,0,7\r";
        QTest::newRow("850 KB CR-only") << cr << QStringLiteral("take.csv:%1: column 9 (a.valid): '7' is not 0 or 1").arg(line + 1);
    }

    void hugeLinesGiveShortMessages()
    {
        QFETCH(QByteArray, text);
        QFETCH(QString, expected);
        Take t;
        QString why;
        QVERIFY(!parseTake(text, "take.csv", &t, &why));
        QVERIFY2(why.startsWith(expected), qPrintable(why.left(300)));
        QVERIFY2(why.size() < 200, qPrintable(QString::number(why.size())));
        QVERIFY(!why.contains('\n') && !why.contains('\r'));
    }

    // The shipped takes keep every rule.
    void exampleTakesLoad()
    {
        const QDir dir(KG_SOURCE_DIR "/examples/takes");
        const QStringList files = dir.entryList({"*.csv"}, QDir::Files);
        QVERIFY(files.size() >= 4);
        for (const QString& f : files) {
            Take t;
            QString why;
            QVERIFY2(loadTake(dir.filePath(f), &t, &why), qPrintable(why));
            QVERIFY(t.frameCount() > 0);
            QCOMPARE(takeProblem(t), QString());
        }
    }

    // A take that would not read back is not written (convert, recorders).
    void saveRefusesWhatCannotBeRead()
    {
        Take t;
        t.rate = 60;
        t.addTracker("a");
        t.addFrame(0);
        t.samples[0].back() = validSample(Transform{Vec3(0, std::nan(""), 0), Quat::Identity()}, 0);
        QCOMPARE(takeProblem(t), QString("frame 0 (t = 0 s): tracker 'a': position (0, nan, 0) is not finite or beyond "
                                         "+-10000 m"));
        QTemporaryDir dir;
        QString why;
        QVERIFY(!saveTake(dir.filePath("t.csv"), t, &why));
        QVERIFY2(why.endsWith("t.csv: not written: frame 0 (t = 0 s): tracker 'a': position (0, nan, 0) is not finite "
                              "or beyond +-10000 m"), qPrintable(why));
        QVERIFY(!QFile::exists(dir.filePath("t.csv")));
        t.samples[0].back().pose.position = Vec3::Zero();
        t.rate = std::numeric_limits<double>::infinity();
        QCOMPARE(takeProblem(t), QString("rate inf Hz is not from 0.1 to 100000 Hz"));
        t.rate = 60;
        t.samples[0].back().pose.rotation = Quat(2, 0, 0, 0);
        QVERIFY(takeProblem(t).contains("rotation quaternion of length 2, not 1"));
    }
};

QTEST_GUILESS_MAIN(TestTake)
#include "tst_take.moc"
