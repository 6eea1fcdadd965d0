// One JSON reader for every format: a syntax error names the file, line, column and
// byte, whether it is a graph, a regression set, a body file or a rig mapping.
#include "body/body_file.h"
#include "body/regression.h"
#include "graph/json_file.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;

namespace {

QString write(const QTemporaryDir& dir, const char* name, const QByteArray& text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(text);
    return path;
}

} // namespace

class TestJsonFile : public QObject {
    Q_OBJECT

private slots:
    void positionsCountFromOne()
    {
        QCOMPARE(textPosition("ab\ncd", 0), QString("line 1, column 1 (byte 0)"));
        QCOMPARE(textPosition("ab\ncd", 4), QString("line 2, column 2 (byte 4)"));
    }

    void syntaxErrorsNameTheirPlace()
    {
        QJsonDocument doc;
        QString why;
        QVERIFY(parseJson("{\"a\": 1}", &doc, &why));
        QVERIFY(!parseJson("{\n  \"a\" 1\n}", &doc, &why));
        QVERIFY2(why.startsWith("not valid JSON: ") && why.contains("at line 2, column 8 (byte 9)"), qPrintable(why));
    }

    void everyFormatReportsFileLineAndColumn()
    {
        QTemporaryDir dir;
        const QByteArray broken = "{\n  \"cases\": [,]\n}";
        QString why;
        const QString set = write(dir, "set.json", broken);
        body::RegressionSet rs;
        QVERIFY(!body::RegressionSet::load(set, &rs, &why));
        QVERIFY2(why.startsWith(set + ": not valid JSON: ") && why.contains("line 2, column"), qPrintable(why));

        const QString bodyPath = write(dir, "body.json", broken);
        body::BodyDimensions d;
        QVERIFY(!body::loadBodyFile(bodyPath, &d, &why));
        QVERIFY2(why.startsWith(bodyPath + ": not valid JSON: ") && why.contains("line 2, column"), qPrintable(why));

        QVERIFY(!body::loadBodyFile(dir.filePath("missing.json"), &d, &why));
        QVERIFY2(why.startsWith(dir.filePath("missing.json") + ": cannot open"), qPrintable(why));
        QVERIFY(!body::loadBodyFile(write(dir, "array.json", "[]"), &d, &why));
        QVERIFY2(why.contains("array.json: $: expected a JSON object"), qPrintable(why));
    }

    void bodyFilesRoundTrip()
    {
        QTemporaryDir dir;
        body::BodyDimensions d;
        d.thigh = {0.41, 0.43};
        d.toolLength = 1.1;
        QString why;
        QVERIFY2(body::saveBodyFile(dir.filePath("b.json"), d, &why), qPrintable(why));
        body::BodyDimensions back;
        QVERIFY2(body::loadBodyFile(dir.filePath("b.json"), &back, &why), qPrintable(why));
        QCOMPARE(back.thigh, d.thigh);
        QCOMPARE(back.toolLength, d.toolLength);
        QVERIFY(!body::saveBodyFile(dir.filePath("no/such/folder/b.json"), d, &why));
        QVERIFY(why.contains("cannot write"));
    }
};

QTEST_GUILESS_MAIN(TestJsonFile)
#include "tst_json_file.moc"
