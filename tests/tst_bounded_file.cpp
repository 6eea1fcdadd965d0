// io/bounded_file: every reader takes regular files within their format's cap and
// refuses devices, FIFOs, folders and oversized files with one line naming the file;
// quoteInput keeps messages short. Also through kinegraph-cli for each file kind.
#include "io/bounded_file.h"
#include "support/cli_process.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace kg;

class TestBoundedFile : public QObject {
    Q_OBJECT

private slots:
    void readsARegularFileWhole()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("a.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"a\": 1}");
        f.close();
        QByteArray bytes;
        QString why;
        QVERIFY2(io::readBoundedFile(path, io::FileKind::Json, &bytes, &why), qPrintable(why));
        QCOMPARE(bytes, QByteArray("{\"a\": 1}"));
    }

    void refusesWhatIsNotARegularFile()
    {
        QTemporaryDir dir;
        const QString link = dir.filePath("zero.bvh");
        QVERIFY(QFile::link("/dev/zero", link));
        const QString fifo = dir.filePath("pipe.csv");
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        // Issue 24: a loop of links is said to be one, a dangling link names its target.
        const QString loopA = dir.filePath("a.json"), loopB = dir.filePath("b.json"), dangling = dir.filePath("gone.csv");
        QVERIFY(QFile::link(loopB, loopA) && QFile::link(loopA, loopB));
        QVERIFY(QFile::link(dir.filePath("nowhere.csv"), dangling));
        struct Case {
            QString path;
            QString says;
        } cases[] = {{"/dev/zero", "not a regular file"}, {"/dev/urandom", "not a regular file"}, {link, "not a regular file"},
                     {fifo, "not a regular file"}, {dir.path(), "is a folder"}, {dir.filePath("missing"), "cannot open"},
                     {QString(), "no file name given"}, {loopA, "is a loop of symbolic links"},
                     {dangling, "is a symbolic link to " + dir.filePath("nowhere.csv") + ", which does not exist"}};
        for (const Case& c : cases) {
            QByteArray bytes = "untouched";
            QString why;
            QVERIFY(!io::readBoundedFile(c.path, io::FileKind::Recording, &bytes, &why));
            QVERIFY2(why.startsWith(c.path + ": ") && why.contains(c.says), qPrintable(why));
            QVERIFY(!why.contains('\n'));
            QCOMPARE(bytes, QByteArray("untouched"));
        }
    }

    void refusesFilesOverTheCap()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("big.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(3 * 1024 * 1024, 'x'));
        f.close();
        io::setRecordingCap(2 * 1024 * 1024);
        QByteArray bytes;
        QString why;
        QVERIFY(!io::readBoundedFile(path, io::FileKind::Recording, &bytes, &why));
        QVERIFY2(why.contains("larger than the 2 MiB limit") && why.contains("--max-input-mb"), qPrintable(why));
        io::setRecordingCap(4 * 1024 * 1024);
        QVERIFY2(io::readBoundedFile(path, io::FileKind::Recording, &bytes, &why), qPrintable(why));
        QCOMPARE(bytes.size(), 3 * 1024 * 1024);
        QCOMPARE(io::capBytes(io::FileKind::Graph), std::int64_t(64) * 1024 * 1024);
    }

    void quotesAtMostEightyCharacters()
    {
        QCOMPARE(io::quoteInput(QStringLiteral("shoulder")), QStringLiteral("shoulder"));
        QCOMPARE(io::quoteInput(QStringLiteral("a\nb\rc\td\x01")), QStringLiteral("a\\nb\\rc\\td\\x01"));
        const QString q = io::quoteInput(QString(70000, 'p'));
        QVERIFY(q.size() < 120);
        QVERIFY2(q.startsWith(QString(80, 'p')) && q.endsWith("... (70000 characters)"), qPrintable(q));
        const QString b = io::quoteInput(QByteArray(2000000, 'x'));
        QVERIFY2(b.size() < 120 && b.contains("2000000 bytes"), qPrintable(b));
        // Escaped control characters count as what they show (libFuzzer found a BVH
        // token and a CSV header of 0x02 / 0x00 bytes giving 1,000-character messages).
        const QString c = io::quoteInput(QString(5000, QChar(2)));
        QVERIFY2(c.size() < 120 && c.startsWith("\\x02\\x02") && c.endsWith("... (5000 characters)"), qPrintable(c));
        const QString z = io::quoteInput(QByteArray(300, '\0'));
        QVERIFY2(z.size() < 120 && z.endsWith("... (300 bytes)"), qPrintable(z));
        QCOMPARE(io::quoteInput(QByteArray("ok")), QStringLiteral("ok"));
        // Issue 24: bytes that are not UTF-8 are shown as \xNN, not raw and not as U+FFFD;
        // valid multi-byte characters stay.
        QCOMPARE(io::quoteInput(QByteArray("\xff\xfe" "ab\x01")), QStringLiteral("\\xff\\xfeab\\x01"));
        QCOMPARE(io::quoteInput(QByteArray("R\xc2\xb2 \xe2\x82\xac")), QStringLiteral("R\u00b2 \u20ac"));
        QCOMPARE(io::quoteInput(QByteArray("\xc2")), QStringLiteral("\\xc2"));   // a sequence cut short
    }

    void everyCommandRefusesDevicesInOneLine()
    {
        const QStringList graph{"run", "/dev/zero", "--quiet"};
        const QStringList take{"run", QStringLiteral(KG_SOURCE_DIR "/examples/graphs/sword-paper.kgraph"), "--set",
                               "take.file=/dev/zero", "--frames", "1", "--quiet"};
        QTemporaryDir dir;
        const QString zeroBvh = dir.filePath("zero.bvh");
        QVERIFY(QFile::link("/dev/zero", zeroBvh));
        const QStringList bvh{"convert", zeroBvh, "--take", dir.filePath("never.csv")};
        const QStringList csv{"fit", "--csv", "/dev/urandom", "--y", "a", "--x", "b", "--linear"};
        const QStringList format{"format", "/dev/zero"};
        for (const QStringList& args : {graph, take, bvh, csv, format}) {
            const auto r = test::runCliProcess(args, 20000);
            QVERIFY2(r.exitCode > 0, qPrintable(args.join(' ')));
            const QByteArray err = r.err.trimmed();
            QVERIFY2(err.contains("not a regular file") && !err.contains('\n'), err.constData());
        }
        const auto bad = test::runCliProcess({"--max-input-mb", "zero", "nodes"});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY(bad.err.contains("--max-input-mb 'zero'"));
    }
};

QTEST_GUILESS_MAIN(TestBoundedFile)
#include "tst_bounded_file.moc"
