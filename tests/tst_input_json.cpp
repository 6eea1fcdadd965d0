// Issue 11's JSON formats and tables, each refusal with its exact message: graph
// parameters (one rule for booleans, ranges, capped echoes), a BVH writer whose file
// cannot be made, regression sets (no cases, unknown states, broken coefficients, a
// version that is not a number), body files (every key, human bounds), fit --csv
// tables (magnitudes) and polynomial overflow. The shipped files still load.
#include "body/body_file.h"
#include "body/regression.h"
#include "fitting/delimited_table.h"
#include "fitting/least_squares.h"
#include "graph/compiler.h"
#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "support/cli_process.h"
#include "support/mocap_data.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;

namespace {

QString write(const QTemporaryDir& dir, const QString& name, const QByteArray& text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(text);
    return path;
}

QByteArray json(const QJsonObject& o) { return QJsonDocument(o).toJson(QJsonDocument::Compact); }

// One node of `type` with `params` (a JSON object text) as a whole graph file.
QByteArray oneNodeGraph(const char* type, const QByteArray& params)
{
    return QByteArray(R"({"format": "kinegraph-graph", "version": 1, "nodes": [{"id": 1, "type": ")") + type
        + R"(", "name": "n", "params": )" + params + R"(}], "links": []})";
}

QJsonObject shippedBody()
{
    QFile f(QStringLiteral(KG_SOURCE_DIR "/examples/takes/sword-02_07.body.json"));
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
}

QJsonObject shippedSet()
{
    QFile f(QStringLiteral(KG_SOURCE_DIR "/examples/regressions/sword.json"));
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
}

} // namespace

class TestInputJson : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }

    void graphParameters_data();
    void graphParameters();
    void longNamesAreQuoted();
    void savedGraphsStillLoad();
    void bvhWriterFolderIsCheckedAtConfigure();
    void regressionSets_data();
    void regressionSets();
    void shippedRegressionSetsLoad();
    void bodyFiles_data();
    void bodyFiles();
    void shippedBodyFilesLoad();
    void tableMagnitudes();
    void polynomialOverflowIsNotCollinear();
    void cliRefusals();
    void zeroBoneIsNamedWhereMeasured();

private:
    NodeRegistry registry_;
};

void TestInputJson::graphParameters_data()
{
    QTest::addColumn<QByteArray>("type");
    QTest::addColumn<QByteArray>("params");
    QTest::addColumn<QString>("message");   // the whole line after "g.kgraph: "; empty: loads
    QTest::newRow("bool true") << QByteArray("source.take") << QByteArray(R"({"loop": true})") << QString();
    QTest::newRow("bool \"yes\"") << QByteArray("source.take") << QByteArray(R"({"loop": "yes"})")
                                << QString("$.nodes[0].params.loop: expected true or false, got the string \"yes\"");
    QTest::newRow("bool 2") << QByteArray("source.take") << QByteArray(R"({"loop": 2})")
                            << QString("$.nodes[0].params.loop: expected true or false, got the number 2");
    QTest::newRow("bool 1") << QByteArray("source.take") << QByteArray(R"({"loop": 1})")
                            << QString("$.nodes[0].params.loop: expected true or false, got the number 1");
    QTest::newRow("scalar as string") << QByteArray("time.clock") << QByteArray(R"({"speed": "2"})")
                                      << QString("$.nodes[0].params.speed: expected a number, got the string \"2\"");
    QTest::newRow("1e308 speed") << QByteArray("time.clock") << QByteArray(R"({"speed": 1e308})")
                                 << QString("$.nodes[0].params.speed: 1e+308 is outside the range [-1000, 1000]");
    QTest::newRow("1e308 clock offset") << QByteArray("time.clock") << QByteArray(R"({"offset": -1e308})")
                                        << QString("$.nodes[0].params.offset: -1e+308 is outside the range [-1e+06, 1e+06] s");
    QTest::newRow("1e308 floor") << QByteArray("body.foot_lock") << QByteArray(R"({"floor_y": 1e308})")
                                 << QString("$.nodes[0].params.floor_y: 1e+308 is outside the range [-10, 10] m");
    QTest::newRow("vec3 component") << QByteArray("body.segment")
                                    << QByteArray(R"({"alignment_position": [0, 1e308, 0]})")
                                    << QString("$.nodes[0].params.alignment_position: 1e+308 is outside the range [-100, 100] m");
    QTest::newRow("vec3 as text") << QByteArray("body.segment") << QByteArray(R"({"alignment_position": "0,1,0"})")
                                  << QString("$.nodes[0].params.alignment_position: expected an array of three numbers "
                                             "[x, y, z], got the string \"0,1,0\"");
    QTest::newRow("enum as number") << QByteArray("body.segment") << QByteArray(R"({"segment": 3})")
                                    << QString("$.nodes[0].params.segment: expected one of shoulder, waist, tool (a "
                                               "string), got the number 3");
    QTest::newRow("file as number") << QByteArray("source.take") << QByteArray(R"({"file": 5})")
                                    << QString("$.nodes[0].params.file: expected a string, got the number 5");
}

void TestInputJson::graphParameters()
{
    QFETCH(QByteArray, type);
    QFETCH(QByteArray, params);
    QFETCH(QString, message);
    GraphDocument doc(registry_);
    const GraphLoadResult r = loadGraphFromJson(oneNodeGraph(type.constData(), params), "g.kgraph", doc);
    if (message.isEmpty()) {
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        return;
    }
    QVERIFY(!r.ok);
    QCOMPARE(r.errorText(), QStringLiteral("g.kgraph: ") + message);
}

void TestInputJson::longNamesAreQuoted()
{
    // A 70,000-character parameter name and port name come back as 80 characters
    // and their length, never whole.
    const QByteArray longName(70000, 'p');
    GraphDocument doc(registry_);
    GraphLoadResult r = loadGraphFromJson(oneNodeGraph("time.clock", "{\"" + longName + "\": 1}"), "g.kgraph", doc);
    QVERIFY(r.ok);
    QCOMPARE(r.warnings.size(), 1);
    const QString cut = QString(80, 'p') + "... (70000 characters)";
    QCOMPARE(r.warnings[0].text(),
             QStringLiteral("g.kgraph: $.nodes[0].params.%1: time.clock has no parameter '%1'; ignored").arg(cut));

    const QByteArray withLink = R"({"format": "kinegraph-graph", "version": 1, "nodes": [{"id": 1, "type": "time.clock", )"
                                R"("name": "a"}, {"id": 2, "type": "math.unary", "name": "b"}], "links": [{"from": )"
                                R"({"node": 1, "port": ")" + longName + R"("}, "to": {"node": 2, "port": "x"}}]})";
    GraphDocument doc2(registry_);
    r = loadGraphFromJson(withLink, "g.kgraph", doc2);
    QVERIFY(!r.ok);
    QVERIFY2(r.errorText().contains(cut) && r.errorText().size() < 300, qPrintable(r.errorText().left(400)));

    // Issue 24: a 100,000-character node name is refused, quoted short; it is never
    // printed whole (a run's summary prints node names). 64 characters still load.
    const QByteArray longNode = QByteArray(R"({"format": "kinegraph-graph", "version": 1, "nodes": [{"id": 1, "type": "time.clock", "name": ")")
        + QByteArray(100000, 'n') + R"("}], "links": []})";
    GraphDocument doc3(registry_);
    r = loadGraphFromJson(longNode, "g.kgraph", doc3);
    QVERIFY(!r.ok);
    QCOMPARE(r.errorText(), QStringLiteral("g.kgraph: $.nodes[0].name: '%1... (100000 characters)' is not a valid node name (at most 64 characters)")
                                .arg(QString(40, 'n')));
    GraphDocument doc4(registry_);
    r = loadGraphFromJson(QByteArray(R"({"format": "kinegraph-graph", "version": 1, "nodes": [{"id": 1, "type": "time.clock", "name": ")")
                              + QByteArray(64, 'n') + R"("}], "links": []})",
                          "g.kgraph", doc4);
    QVERIFY2(r.ok, qPrintable(r.errorText()));
}

void TestInputJson::savedGraphsStillLoad()
{
    // Every example, and what the editor writes (saveGraph), loads under the one rule.
    const QDir examples(QStringLiteral(KG_SOURCE_DIR "/examples/graphs"));
    for (const QString& name : examples.entryList({"*.kgraph"})) {
        GraphDocument doc(registry_);
        const GraphLoadResult r = loadGraph(examples.filePath(name), doc);
        QVERIFY2(r.ok, qPrintable(r.errorText()));
        QTemporaryDir dir;
        QString why;
        QVERIFY2(saveGraph(dir.filePath(name), doc, &why), qPrintable(why));
        GraphDocument again(registry_);
        const GraphLoadResult back = loadGraph(dir.filePath(name), again);
        QVERIFY2(back.ok, qPrintable(back.errorText()));
    }
}

void TestInputJson::bvhWriterFolderIsCheckedAtConfigure()
{
    QTemporaryDir dir;
    GraphDocument doc(registry_);
    QString why;
    const NodeId w = doc.addNode("body.bvh_writer", "bvh", &why);
    QVERIFY2(w != kInvalidNode, qPrintable(why));
    const QString missing = dir.filePath("no-such-folder/out.bvh");
    QVERIFY(doc.setParam(w, "file", missing, &why));
    Compiler compiler;
    CompileResult c = compiler.compile(doc, nullptr, PrepareContext{60.0});
    QVERIFY(!c.ok());
    QCOMPARE(c.errors.first().message,
             QStringLiteral("bvh: file: %1: cannot write the BVH: the folder %2 does not exist").arg(missing, dir.filePath("no-such-folder")));

    // Disabled, it writes nothing and needs no folder; enabled in an existing one, it compiles.
    QVERIFY(doc.setParam(w, "enabled", false, &why));
    QVERIFY(compiler.compile(doc, nullptr, PrepareContext{60.0}).ok());
    QVERIFY(doc.setParam(w, "enabled", true, &why));
    QVERIFY(doc.setParam(w, "file", dir.filePath("out.bvh"), &why));
    QVERIFY(compiler.compile(doc, nullptr, PrepareContext{60.0}).ok());
}

void TestInputJson::regressionSets_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("message");   // after "PATH: "
    const QJsonObject set = shippedSet();
    QTest::newRow("[]") << QByteArray("[]") << QString("$.format: expected \"kinegraph-regressions\"");
    QTest::newRow("{}") << QByteArray("{}") << QString("$.format: expected \"kinegraph-regressions\"");
    QJsonObject o = set;
    o.remove("cases");
    QTest::newRow("no cases") << json(o) << QString("$.cases: missing: a set needs its cases (without one, every swivel would be 0)");
    o["cases"] = QJsonArray();
    QTest::newRow("cases []") << json(o) << QString("$.cases: no cases: a set needs at least one (without one, every swivel would be 0)");
    o["cases"] = QJsonObject();
    QTest::newRow("cases {}") << json(o) << QString("$.cases: expected an array of cases");
    o = set;
    o["version"] = "1";
    QTest::newRow("version \"1\"") << json(o) << QString("$.version: must be a number (1), not the string \"1\"");
    o["version"] = 2;
    QTest::newRow("version 2") << json(o) << QString("$.version: this build reads version 1, the file says 2");
    o = set;
    o["mirror"] = "yes";
    QTest::newRow("mirror \"yes\"") << json(o) << QString("$.mirror: expected true or false");

    auto withCase = [&](int i, const char* key, const QJsonValue& v, const char* sub = nullptr) {
        QJsonObject s = set;
        QJsonArray cs = s["cases"].toArray();
        QJsonObject c = cs[i].toObject();
        if (sub) {
            QJsonObject f = c[key].toObject();
            f[sub] = v;
            c[key] = f;
        } else {
            c[key] = v;
        }
        cs[i] = c;
        s["cases"] = cs;
        return json(s);
    };
    QTest::newRow("state sideways") << withCase(2, "state", "sideways")
                                    << QString("$.cases[2].state: unknown state \"sideways\" (known: front, left, right, "
                                               "backswing, downswing)");
    QTest::newRow("coefficients 1e300")
        << withCase(0, "left", QJsonArray{0.0, 1e300, 1e300, 1e300}, "coefficients")
        << QString("$.cases[0].left.coefficients: UA reaches -2.1e+301 deg at tool.ty = -3 (more than 1e+06 deg: the "
                   "coefficients are broken)");
    QTest::newRow("coefficients overflow")
        << withCase(0, "left", QJsonArray{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1e306}, "coefficients")
        << QString("$.cases[0].left.coefficients: UA is not finite at tool.ty = -3 (the coefficients overflow)");
    // Issue 24: every number bounded by its meaning, each case once.
    QTest::newRow("r2 \"good\"") << withCase(0, "left", "good", "r2")
                                 << QString("$.cases[0].left.r2: expected R² as a number from 0 to 1 (or no \"r2\"), not a string");
    QTest::newRow("r2 1e308") << withCase(0, "left", 1e308, "r2")
                              << QString("$.cases[0].left.r2: expected R² as a number from 0 to 1 (or no \"r2\"), not 1e+308");
    QTest::newRow("r2 -1") << withCase(0, "left", -1, "r2")
                           << QString("$.cases[0].left.r2: expected R² as a number from 0 to 1 (or no \"r2\"), not -1");
    {
        QJsonObject s = set;
        QJsonArray cs = s["cases"].toArray();
        const QJsonObject first = cs[0].toObject();
        cs.append(first);
        s["cases"] = cs;
        QTest::newRow("case twice")
            << json(s)
            << QString("$.cases[%1]: the left formula of this case (%2, %3, travel %4) is already given by $.cases[0]; a set "
                       "gives each case once")
                   .arg(cs.size() - 1)
                   .arg(first["group"].toString(), first["state"].toString(), first["travel"].toString("any"));
    }
}

void TestInputJson::regressionSets()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString path = write(dir, "set.json", text);
    body::RegressionSet s;
    QString why;
    QVERIFY(!body::RegressionSet::load(path, &s, &why));
    QCOMPARE(why, path + ": " + message);
}

void TestInputJson::shippedRegressionSetsLoad()
{
    const QDir sets(QStringLiteral(KG_SOURCE_DIR "/examples/regressions"));
    QVERIFY(!sets.entryList({"*.json"}).isEmpty());
    for (const QString& name : sets.entryList({"*.json"})) {
        body::RegressionSet s;
        QString why;
        QVERIFY2(body::RegressionSet::load(sets.filePath(name), &s, &why), qPrintable(why));
    }
    body::RegressionSet back;
    QString why;
    QVERIFY2(body::RegressionSet::fromJson(body::paperTable3().toJson(), &back, &why), qPrintable(why));
}

void TestInputJson::bodyFiles_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("message");   // after "PATH: "
    const QJsonObject body = shippedBody();
    QTest::newRow("[]") << QByteArray("[]") << QString("$: expected a JSON object of body dimensions");
    QTest::newRow("{}") << QByteArray("{}")
                        << QString("$.ankle_height: missing (a body file gives every dimension: %1; convert writes whole ones)")
                               .arg(body.keys().join(", "));
    QJsonObject o = body;
    o.remove("thigh");
    QTest::newRow("no thigh") << json(o)
                              << QString("$.thigh: missing (a body file gives every dimension: %1; convert writes whole ones)")
                                     .arg(body.keys().join(", "));
    o = body;
    o["uper_arm"] = QJsonArray{0.3, 0.3};
    QTest::newRow("typo key") << json(o) << QString("$.uper_arm: not a body dimension (known: %1)").arg(body.keys().join(", "));
    o = body;
    o["upper_arm"] = QJsonArray{1e308, 0.3};
    QTest::newRow("upper_arm 1e308") << json(o) << QString("$.upper_arm[0]: 1e+308 m is outside the range 0.05 to 1.5 m");
    o["upper_arm"] = QJsonArray{0.3, 0.01};
    QTest::newRow("upper_arm 1 cm") << json(o) << QString("$.upper_arm[1]: 0.01 m is outside the range 0.05 to 1.5 m");
    o = body;
    o["chest_ps"] = QJsonArray{0.0, 1e308, 0.0};
    QTest::newRow("chest 1e308") << json(o) << QString("$.chest_ps[1]: 1e+308 m is outside the range -2 to 2 m");
    o = body;
    o["tool_length"] = 1e308;
    QTest::newRow("tool 1e308") << json(o) << QString("$.tool_length: 1e+308 m is outside the range above 0 to 3 m");
    o = body;
    o["calibration_swivel"] = QJsonArray{0.0, 0.0, 1e308, 0.0};
    QTest::newRow("swivel 1e308") << json(o)
                                  << QString("$.calibration_swivel[2]: 1e+308 deg is outside the range -360 to 360 deg");
    o = body;
    o["waist_tracker_to_waist"] = QJsonObject{{"position", QJsonArray{0.0, 0.0, 5.0}}, {"rotation", QJsonArray{1, 0, 0, 0}}};
    QTest::newRow("tracker offset 5 m") << json(o)
                                        << QString("$.waist_tracker_to_waist.position[2]: 5 m is outside the range -2 to 2 m");
    o["waist_tracker_to_waist"] = QJsonObject{{"position", QJsonArray{0.0, 0.0, 0.1}}, {"rotation", QJsonArray{1e300, 1e300, 0, 0}}};
    QTest::newRow("rotation 1e300") << json(o)
                                    << QString("$.waist_tracker_to_waist.rotation: not a rotation (a quaternion [w, x, y, "
                                               "z] of unit length, within 0.001; this one's length is inf)");
    // Issue 24: nothing invented. A rotation off unit length is not normalised into one,
    // an offset without a position is not put at zero, {} is no offset.
    o["waist_tracker_to_waist"] = QJsonObject{{"position", QJsonArray{0.0, 0.0, 0.1}}, {"rotation", QJsonArray{2, 0, 0, 0}}};
    QTest::newRow("rotation [2,0,0,0]") << json(o)
                                        << QString("$.waist_tracker_to_waist.rotation: not a rotation (a quaternion [w, x, y, "
                                                   "z] of unit length, within 0.001; this one's length is 2)");
    o["waist_tracker_to_waist"] = QJsonObject{{"rotation", QJsonArray{1, 0, 0, 0}}};
    QTest::newRow("offset without position")
        << json(o)
        << QString("$.waist_tracker_to_waist.position: missing (a Transform gives \"position\" [x, y, z] and \"rotation\" [w, x, y, z])");
    o["waist_tracker_to_waist"] = QJsonObject{};
    QTest::newRow("offset {}")
        << json(o)
        << QString("$.waist_tracker_to_waist.position: missing (a Transform gives \"position\" [x, y, z] and \"rotation\" [w, x, y, z])");
    QTest::newRow("key given twice") << QByteArray("{\n  \"thigh\": [0.4, 0.4],\n  \"shin\": [0.4, 0.4],\n  \"thigh\": [0.5, 0.5]\n}")
                                     << QString("duplicate key \"thigh\" in $: line 2 and line 4 (refused: the last would silently win)");
    QTest::newRow("syntax") << QByteArray("{\n  \"thigh\": [0.4,, 0.4]\n}")
                            << QString("not valid JSON: illegal value at line 2, column 18 (byte 19)");
}

void TestInputJson::bodyFiles()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString path = write(dir, "performer.body.json", text);
    body::BodyDimensions d;
    QString why;
    QVERIFY(!body::loadBodyFile(path, &d, &why));
    QCOMPARE(why, path + ": " + message);
}

void TestInputJson::shippedBodyFilesLoad()
{
    const QDir takes(QStringLiteral(KG_SOURCE_DIR "/examples/takes"));
    QVERIFY(!takes.entryList({"*.body.json"}).isEmpty());
    for (const QString& name : takes.entryList({"*.body.json"})) {
        body::BodyDimensions d;
        QString why;
        QVERIFY2(body::loadBodyFile(takes.filePath(name), &d, &why), qPrintable(why));
    }
    // What saveBodyFile writes reads back (the defaults are in bounds).
    QTemporaryDir dir;
    QString why;
    QVERIFY(body::saveBodyFile(dir.filePath("d.json"), body::BodyDimensions(), &why));
    body::BodyDimensions d;
    QVERIFY2(body::loadBodyFile(dir.filePath("d.json"), &d, &why), qPrintable(why));
}

void TestInputJson::tableMagnitudes()
{
    fitting::NumericColumns t;
    QString why;
    QVERIFY(!fitting::parseNumericColumns("x,y\n1,2\n2,1e308\n", "data.csv", {"y", "x"}, &t, &why));
    QCOMPARE(why, QString("data.csv:3:3: column 'y' (2): 1e308 is beyond +-1e+12, the largest magnitude a fit takes "
                          "(give the column in a larger unit)"));
    QVERIFY(!fitting::parseNumericColumns("x,y\n-2e12,2\n", "data.csv", {"y", "x"}, &t, &why));
    QCOMPARE(why, QString("data.csv:2:1: column 'x' (1): -2e12 is beyond +-1e+12, the largest magnitude a fit takes "
                          "(give the column in a larger unit)"));
    QVERIFY(!fitting::parseNumericColumns("x,y\n1,inf\n", "data.csv", {"y", "x"}, &t, &why));
    QCOMPARE(why, QString("data.csv:2:3: column 'y' (2): 'inf' is not a number"));
    QVERIFY2(fitting::parseNumericColumns("x,y\n1e12,-1e12\n", "data.csv", {"y", "x"}, &t, &why), qPrintable(why));
}

void TestInputJson::polynomialOverflowIsNotCollinear()
{
    Eigen::VectorXd x(6), y(6);
    x << 1e200, 2e200, 3e200, 4e200, 5e200, 6e200;
    y << 1, 2, 3, 5, 4, 6;
    fitting::LinearFit f = fitting::fitPolynomial(x, y, 2);
    QVERIFY(!f.ok);
    QCOMPARE(f.error, QString("x^2 overflows for x = 6e+200 (beyond 1.8e+308): give x in a larger unit or lower the degree"));

    // Powers that fit a double but are numerically proportional: collinear, with the reason.
    x << 1e9, 1e9 + 1, 1e9 + 2, 1e9 + 3, 1e9 + 4, 1e9 + 5;
    f = fitting::fitPolynomial(x, y, 4);
    QVERIFY(!f.ok);
    QVERIFY2(f.error.startsWith("the predictors are collinear") && f.error.contains("subtract a centre from x first"),
             qPrintable(f.error));

    // A fit with finite data has finite residual statistics.
    x << 0, 1, 2, 3, 4, 5;
    f = fitting::fitPolynomial(x, y, 1);
    QVERIFY(f.ok);
    QVERIFY(std::isfinite(f.residualSd) && std::isfinite(f.r2));
}

void TestInputJson::cliRefusals()
{
    QTemporaryDir dir;
    // run: a node of an unknown type is one line (it was a warning, then the compile's
    // error), its name escaped (it held an ESC and a NUL that reached the terminal).
    const QString unknown = write(dir, "u.kgraph", R"({"format": "kinegraph-graph", "version": 1, "nodes": [{"id": 1, )"
                                                   R"("type": "x\u001b[31mred\u0000", "name": "t"}], "links": []})");
    test::CliProcessResult u = test::runCliProcess({"run", unknown, "--frames", "10"});
    QCOMPARE(u.exitCode, 1);
    QCOMPARE(QString::fromUtf8(u.err),
             QStringLiteral("kinegraph-cli: %1: $.nodes[0].type: unknown node type 'x\\x1b[31mred\\x00' (is its plugin loaded?)\n")
                 .arg(unknown));
    // format keeps such a node (its plugin may be loaded elsewhere): a warning.
    u = test::runCliProcess({"format", "--check", unknown});
    QVERIFY2(QString::fromUtf8(u.err).contains("warning: ") && QString::fromUtf8(u.err).contains("unknown node type"),
             qPrintable(QString::fromUtf8(u.err)));
    // run: an enabled BVH writer into a folder that does not exist fails, one line.
    const QString missing = dir.filePath("nope/out.bvh");
    const QString graph = write(dir, "w.kgraph",
                                oneNodeGraph("body.bvh_writer", QStringLiteral("{\"file\": \"%1\"}").arg(missing).toUtf8()));
    test::CliProcessResult r = test::runCliProcess({"run", graph, "--frames", "10"});
    QCOMPARE(r.exitCode, 1);
    QCOMPARE(QString::fromUtf8(r.err),
             QStringLiteral("kinegraph-cli: %1: n: file: %2: cannot write the BVH: the folder %3 does not exist\n")
                 .arg(graph, missing, dir.filePath("nope")));

    // fit --base: a broken set is refused before anything is fitted or copied.
    QJsonObject set = shippedSet();
    QJsonArray cases = set["cases"].toArray();
    QJsonObject c = cases[0].toObject();
    QJsonObject f = c["left"].toObject();
    f["coefficients"] = QJsonArray{0.0, 1e300};
    c["left"] = f;
    cases[0] = c;
    set["cases"] = cases;
    set["origin"] = "calibration";
    set["sport"] = "sword";
    set["mirror"] = false;
    const QString base = write(dir, "base.json", json(set));
    r = test::runCliProcess({"fit", "--take", KG_SOURCE_DIR "/examples/takes/sword-02_07.csv", "--sport", "sword",
                             "--group", "lower", "--base", base, "--out", dir.filePath("out.json")});
    QCOMPARE(r.exitCode, 1);
    QCOMPARE(QString::fromUtf8(r.err),
             QStringLiteral("kinegraph-cli: fit: --base %1: $.cases[0].left.coefficients: UA reaches -3e+300 deg at "
                            "tool.ty = -3 (more than 1e+06 deg: the coefficients are broken)\n").arg(base));
    QVERIFY(!QFile::exists(dir.filePath("out.json")));

    // fit --csv: a y of 1e308 is refused at its place; an exact fit writes no null.
    const QString huge = write(dir, "huge.csv", "x,y\n1,1\n2,1e308\n3,3\n4,4\n");
    r = test::runCliProcess({"fit", "--csv", huge, "--y", "y", "--x", "x", "--poly", "1"});
    QCOMPARE(r.exitCode, 1);
    QCOMPARE(QString::fromUtf8(r.err),
             QStringLiteral("kinegraph-cli: fit: %1:3:3: column 'y' (2): 1e308 is beyond +-1e+12, the largest magnitude a "
                            "fit takes (give the column in a larger unit)\n").arg(huge));
    const QString exact = write(dir, "exact.csv", "x,y\n1,2\n2,4\n3,6\n4,8\n");
    const QString out = dir.filePath("exact.json");
    r = test::runCliProcess({"fit", "--csv", exact, "--y", "y", "--x", "x", "--poly", "1", "--json", out});
    QCOMPARE(r.exitCode, 0);
    QFile j(out);
    QVERIFY(j.open(QIODevice::ReadOnly));
    const QJsonObject o = QJsonDocument::fromJson(j.readAll()).object();
    for (auto it = o.begin(); it != o.end(); ++it)
        QVERIFY2(!it.value().isNull(), qPrintable(it.key()));
    QVERIFY(o.contains("durbin_watson") || o.value("exact_fit").toBool());
}

void TestInputJson::zeroBoneIsNamedWhereMeasured()
{
    // A BVH whose left hand sits on the elbow: the forearm of 0 m is named by the
    // body it makes, not found later (no two-handed frame, a non-finite joint).
    REQUIRE_MOCAP_DATA(mocapDir);
    QFile f(mocapDir + "/02_07_iclone.bvh");
    QVERIFY(f.open(QIODevice::ReadOnly));
    QList<QByteArray> lines = f.readAll().split('\n');
    const qsizetype hand = lines.indexOf(QByteArray("                            JOINT CC_Base_L_Hand"));
    QVERIFY(hand > 0);
    lines[hand + 2] = "                                OFFSET 0 0 0";
    QTemporaryDir dir;
    const QString bvh = write(dir, "zero.bvh", lines.join('\n'));
    const test::CliProcessResult r =
        test::runCliProcess({"fit", "--mocap", bvh, "--sport", "sword", "--out", dir.filePath("z.json")});
    QCOMPARE(r.exitCode, 1);
    // Shorter than 1 cm: the capture check names the two mocap joints that make it.
    QCOMPARE(QString::fromUtf8(r.err),
             QStringLiteral("kinegraph-cli: %1: the left forearm is 0 m in the take (median distance of mocap joints "
                            "'CC_Base_L_Forearm' and 'CC_Base_L_Hand'; rig iclone-cc-bvh): not a body (at least 0.01 m)\n")
                 .arg(bvh));
    // 3 cm: a limb, but not a human one: the body bounds name the dimension.
    lines[hand + 2] = "                                OFFSET 0 0 3";
    const QString short3 = write(dir, "short.bvh", lines.join('\n'));
    const test::CliProcessResult s =
        test::runCliProcess({"fit", "--mocap", short3, "--sport", "sword", "--out", dir.filePath("s.json")});
    QCOMPARE(s.exitCode, 1);
    QVERIFY2(s.err.startsWith(QStringLiteral("kinegraph-cli: %1: body dimensions measured from the skeleton: $.forearm[0]: ")
                                  .arg(short3).toUtf8()) && s.err.contains("is outside the range 0.05 to 1.5 m"),
             s.err.constData());
}

QTEST_GUILESS_MAIN(TestInputJson)
#include "tst_input_json.moc"
