// A file that is valid on its own but does not fit the graph it is used in is said
// on its node at compile time (graph/graph_context.h, issue 24): a regression set for
// another sport, a set without a state the graph's classifier gives or without a
// wired limb group, travel-only formulas with the travel unwired, a swivel model
// without a limb an IK node reads. The editor shows it as the node's problem; eval
// refuses the graph; run prints it and exits 1 unless --keep-going. Each class has a
// legitimate neighbour that must stay quiet, and every example fits its own graph.
#include "graph/compiler.h"
#include "graph/graph_document.h"
#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "support/cli_process.h"
#include "support/example_copy.h"
#include "support/mocap_data.h"
#include "support/test_nodes.h"

#include <QDir>
#include <QJsonArray>
#include <QTest>

using namespace kg;

namespace {

const QString kRegressions = QStringLiteral(KG_SOURCE_DIR "/examples/regressions/");

// The plan's mismatches for the graph at `path` (empty list and *ok false when it
// does not load or compile).
QStringList mismatchesOf(const NodeRegistry& registry, const QString& path, bool* ok)
{
    GraphDocument doc(registry);
    const GraphLoadResult loaded = loadGraph(path, doc);
    Compiler compiler;
    const CompileResult r = loaded.ok ? compiler.compile(doc, nullptr, PrepareContext{120.0}) : CompileResult{};
    *ok = loaded.ok && r.ok();
    if (!*ok)
        qWarning("%s%s", qPrintable(loaded.errorText()), qPrintable(r.errorText()));
    return *ok ? r.plan->mismatches() : QStringList{};
}

// `example` copied into `dir` with the regression node's set replaced by `set` (an
// absolute path, or "paper" for the paper's preset), the graph's sport set to `sport` (empty: left out) and the links
// whose "from.port -> to.port" text is in `drop` removed.
QString variant(const QTemporaryDir& dir, const QString& example, const QString& set, const QString& sport,
                const QStringList& drop = {})
{
    const QString path = test::copyExampleGraph(
        dir, example, QStringLiteral("variant-%1").arg(example),
        [&](const QString& type, QJsonObject& params) {
            if (type == "body.regression_swivel" && set == "paper") {
                params["source"] = "paper";
                params.remove("file");
            } else if (type == "body.regression_swivel" && !set.isEmpty()) {
                params["source"] = "file";
                params["file"] = set;
            }
        },
        [&](QJsonArray& nodes, QJsonArray& links) {
            QHash<int, QString> names;
            for (const QJsonValue& n : nodes)
                names[n["id"].toInt()] = n["name"].toString();
            QJsonArray kept;
            for (const QJsonValue& l : links) {
                const QJsonObject o = l.toObject();
                const QJsonObject from = o["from"].toObject(), to = o["to"].toObject();
                const QString text = QStringLiteral("%1.%2 -> %3.%4")
                                         .arg(names[from["node"].toInt()], from["port"].toString(),
                                              names[to["node"].toInt()], to["port"].toString());
                if (!drop.contains(text))
                    kept.append(l);
            }
            links = kept;
        });
    QJsonObject root = QJsonDocument::fromJson(test::readFileBytes(path)).object();
    if (sport.isEmpty())
        root.remove("sport");
    else
        root["sport"] = sport;
    test::writeFileBytes(path, QJsonDocument(root).toJson());
    return path;
}

QString joined(const QStringList& lines) { return lines.join(QLatin1Char('\n')); }

} // namespace

class TestGraphContext : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }
    void everyExampleFitsItsGraph();
    void aSetForAnotherSportIsSaid();
    void aStateTheSetLacksIsNamed();
    void aWiredGroupTheSetLacksIsNamed();
    void travelOnlyFormulasNeedTheTravelWired();
    void aModelWithoutAWiredLimbIsSaid();
    void theSportIsSavedAndUndone();
    void theEditorShowsItOnTheNode();
    void evalRefusesAndRunExitsOne();
};

void TestGraphContext::everyExampleFitsItsGraph()
{
    const QDir folder(QStringLiteral(KG_SOURCE_DIR "/examples/graphs"));
    int declared = 0;
    for (const QString& name : folder.entryList({"*.kgraph"})) {
        bool ok = false;
        const QStringList found = mismatchesOf(registry_, folder.filePath(name), &ok);
        QVERIFY2(ok, qPrintable(name));
        QVERIFY2(found.isEmpty(), qPrintable(name + ": " + joined(found)));
        GraphDocument doc(registry_);
        QVERIFY(loadGraph(folder.filePath(name), doc).ok);
        declared += doc.sport().isEmpty() ? 0 : 1;
    }
    QVERIFY2(declared >= 10, "the sport examples declare their sport");
}

void TestGraphContext::aSetForAnotherSportIsSaid()
{
    QTemporaryDir dir;
    bool ok = false;
    // The golf set in a graph declared golf: quiet. In a graph declared sword: said.
    QVERIFY(mismatchesOf(registry_, variant(dir, "golf.kgraph", kRegressions + "golf.json", "golf"), &ok).isEmpty());
    QVERIFY(ok);
    const QStringList found = mismatchesOf(registry_, variant(dir, "sword-fitted.kgraph", kRegressions + "bat.json", "sword"), &ok);
    QVERIFY(ok);
    QCOMPARE(found.size(), 1);   // bat and sword share their states: only the sport differs
    QVERIFY2(found[0].startsWith("swivel: set bat.json is for bat and this graph is for sword"), qPrintable(found[0]));
    // A graph that declares no sport accepts any set whose states it has.
    QVERIFY(mismatchesOf(registry_, variant(dir, "sword-fitted.kgraph", kRegressions + "bat.json", ""), &ok).isEmpty());
}

void TestGraphContext::aStateTheSetLacksIsNamed()
{
    QTemporaryDir dir;
    bool ok = false;
    // The sword set on the golf graph (no sport declared): the swing phase's states
    // are missing for the arms and for the legs, each named with the node giving them.
    const QStringList found = mismatchesOf(registry_, variant(dir, "golf.kgraph", kRegressions + "sword.json", ""), &ok);
    QVERIFY(ok);
    QCOMPARE(found.size(), 2);
    QVERIFY2(found[0].contains("set sword.json has no formula for the arms in state backswing, downswing, which "
                               "swing_phase.state gives"),
             qPrintable(found[0]));
    QVERIFY2(found[1].contains("for the legs in state backswing, downswing"), qPrintable(found[1]));
    // Declared golf: the sport too, first.
    const QStringList declared = mismatchesOf(registry_, variant(dir, "golf.kgraph", kRegressions + "sword.json", "golf"), &ok);
    QCOMPARE(declared.size(), 3);
    QVERIFY2(declared[0].contains("is for sword and this graph is for golf"), qPrintable(declared[0]));
    // The paper's preset (kendo, so sword) on the golf graph: the same states missing,
    // and the set named as the preset.
    const QStringList paper = mismatchesOf(registry_, variant(dir, "golf.kgraph", "paper", ""), &ok);
    QVERIFY(ok);
    QCOMPARE(paper.size(), 2);
    QVERIFY2(paper[0].contains("the paper's set (Table 3) has no formula for the arms in state backswing, downswing"),
             qPrintable(paper[0]));
    QVERIFY(mismatchesOf(registry_, variant(dir, "sword-paper.kgraph", {}, "sword"), &ok).isEmpty());
    QVERIFY(ok);
}

void TestGraphContext::aWiredGroupTheSetLacksIsNamed()
{
    QTemporaryDir dir;
    bool ok = false;
    // sword-lower.json has legs only; with the arms wired to their IK nodes, said.
    const QStringList found = mismatchesOf(registry_, variant(dir, "sword-fitted.kgraph", kRegressions + "sword-lower.json", ""), &ok);
    QVERIFY(ok);
    QCOMPARE(found.size(), 1);
    QVERIFY2(found[0].contains("set sword-lower.json has no formula for the arms (left_arm is wired)"), qPrintable(found[0]));
    // The same set with the arms' outputs unwired (another estimator would drive them): quiet.
    const QStringList legsOnly = mismatchesOf(
        registry_,
        variant(dir, "sword-fitted.kgraph", kRegressions + "sword-lower.json", "",
                {"swivel.left_arm -> ik_left_arm.ua", "swivel.right_arm -> ik_right_arm.ua"}),
        &ok);
    QVERIFY(ok);
    QVERIFY2(legsOnly.isEmpty(), qPrintable(joined(legsOnly)));
}

void TestGraphContext::travelOnlyFormulasNeedTheTravelWired()
{
    QTemporaryDir dir;
    bool ok = false;
    // sword.json's arms in left and right have toward_side / toward_front formulas
    // only: with upper_travel unwired, travel is always "any" and they are never chosen.
    const QStringList found = mismatchesOf(
        registry_, variant(dir, "sword-fitted.kgraph", {}, "", {"upper_state.travel -> swivel.upper_travel"}), &ok);
    QVERIFY(ok);
    QCOMPARE(found.size(), 1);
    QVERIFY2(found[0].contains("for the arms in state left, right") && found[0].contains("upper_travel is not wired"),
             qPrintable(found[0]));
    // The legs' formulas are travel-any: unwiring lower_travel changes nothing.
    QVERIFY(mismatchesOf(registry_, variant(dir, "sword-fitted.kgraph", {}, "", {"lower_state.travel -> swivel.lower_travel"}), &ok)
                .isEmpty());
    QVERIFY(ok);
}

void TestGraphContext::aModelWithoutAWiredLimbIsSaid()
{
    QTemporaryDir dir;
    QJsonObject model = QJsonDocument::fromJson(test::readFileBytes(KG_SOURCE_DIR "/examples/models/three-trackers.json")).object();
    QJsonObject limbs = model["limbs"].toObject();
    limbs.remove("right_arm");
    model["limbs"] = limbs;
    const QString modelPath = dir.filePath("no-right-arm.json");
    QVERIFY(test::writeFileBytes(modelPath, QJsonDocument(model).toJson()));
    const auto withModel = [&](const QStringList& drop) {
        return test::copyExampleGraph(
            dir, "sword.kgraph", "sword.kgraph",
            [&](const QString& type, QJsonObject& params) {
                if (type == "body.learned_swivel")
                    params["model"] = modelPath;
            },
            [&](QJsonArray& nodes, QJsonArray& links) {
                if (drop.isEmpty())
                    return;
                int swivel = -1, ik = -1;
                for (const QJsonValue& n : nodes) {
                    swivel = n["name"] == QLatin1String("swivel") ? n["id"].toInt() : swivel;
                    ik = n["name"] == QLatin1String("ik_right_arm") ? n["id"].toInt() : ik;
                }
                QJsonArray kept;
                for (const QJsonValue& l : links)
                    if (!(l["from"]["node"].toInt() == swivel && l["to"]["node"].toInt() == ik))
                        kept.append(l);
                links = kept;
            });
    };
    bool ok = false;
    const QStringList found = mismatchesOf(registry_, withModel({}), &ok);
    QVERIFY(ok);
    QCOMPARE(found.size(), 1);
    QVERIFY2(found[0].contains("model no-right-arm.json has no right_arm, which feeds ik_right_arm.ua"), qPrintable(found[0]));
    // The right arm's IK fed by something else: quiet.
    QVERIFY(mismatchesOf(registry_, withModel({"drop"}), &ok).isEmpty());
    QVERIFY(ok);
    // "zero" given on purpose (the shipped model's arms) is a fitted choice, not a gap:
    // everyExampleFitsItsGraph runs sword.kgraph with it.
}

void TestGraphContext::theSportIsSavedAndUndone()
{
    QTemporaryDir dir;
    GraphDocument doc(registry_);
    QVERIFY(loadGraph(KG_SOURCE_DIR "/examples/graphs/golf.kgraph", doc).ok);
    QCOMPARE(doc.sport(), QStringLiteral("golf"));
    QString why;
    QVERIFY(!doc.setSport("Golf!", &why));
    QVERIFY2(why.contains("lower-case"), qPrintable(why));
    QVERIFY(doc.setSport("bat"));
    QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Graph sport bat"));
    const QString path = dir.filePath("g.kgraph");
    QVERIFY(saveGraph(path, doc, &why));
    GraphDocument again(registry_);
    QVERIFY(loadGraph(path, again).ok);
    QCOMPARE(again.sport(), QStringLiteral("bat"));
    doc.undoStack()->undo();
    QCOMPARE(doc.sport(), QStringLiteral("golf"));
    QVERIFY(doc.setSport({}));
    QVERIFY(saveGraph(path, doc, &why));
    QVERIFY(!QJsonDocument::fromJson(test::readFileBytes(path)).object().contains("sport"));

    // A sport that is not a name: refused at its path, nothing loaded.
    QJsonObject root = QJsonDocument::fromJson(test::readFileBytes(path)).object();
    root["sport"] = "sw\nord";
    QVERIFY(test::writeFileBytes(path, QJsonDocument(root).toJson()));
    GraphDocument bad(registry_);
    const GraphLoadResult r = loadGraph(path, bad);
    QVERIFY(!r.ok);
    QVERIFY2(r.errorText().contains("$.sport") && r.errorText().contains("sw\\nord") && !r.errorText().contains('\n'),
             qPrintable(r.errorText()));
}

void TestGraphContext::theEditorShowsItOnTheNode()
{
    // The runtime the editor runs: the graph still compiles and plays, and the
    // regression node's status carries the mismatch while it does.
    QTemporaryDir dir;
    GraphDocument doc(registry_);
    QVERIFY(loadGraph(variant(dir, "golf.kgraph", kRegressions + "sword.json", "golf"), doc).ok);
    GraphRuntime rt(doc, 120.0);
    QVERIFY(rt.sync());
    rt.scheduler().runOffline(3, 120.0);
    rt.refreshStatus();
    const NodeStatus* s = rt.status()->find(doc.findNode("swivel"));
    QVERIFY(s);
    // One line each: the run-time problem, then the three mismatches.
    const QStringList lines = s->problem.split('\n');
    QCOMPARE(lines.size(), 4);
    QVERIFY2(lines[1].startsWith("set sword.json is for sword and this graph is for golf"), qPrintable(s->problem));
    QVERIFY2(lines[2].contains("for the arms in state backswing") && lines[3].contains("for the legs"), qPrintable(s->problem));
    // Declaring no sport and the golf set: the problem goes with the next compile.
    QVERIFY(doc.setSport({}));
    QVERIFY(doc.setParam(doc.findNode("swivel"), "file", kRegressions + "golf.json"));
    QVERIFY(rt.sync());
    rt.scheduler().runOffline(3, 120.0);
    rt.refreshStatus();
    s = rt.status()->find(doc.findNode("swivel"));
    QVERIFY(s);
    QVERIFY2(s->problem.isEmpty(), qPrintable(s->problem));
}

void TestGraphContext::evalRefusesAndRunExitsOne()
{
    QTemporaryDir dir;
    const QString graph = variant(dir, "golf.kgraph", kRegressions + "sword.json", "golf");
    // run: said on stderr before the run, exit 1 after it; --keep-going: exit 0.
    test::CliProcessResult r = test::runCliProcess({"run", graph, "--frames", "30"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(QString::fromUtf8(r.err).contains("run: " + graph + ": swivel: set sword.json is for sword and this graph is for golf"), qPrintable(r.err));
    QVERIFY2(QString::fromUtf8(r.err).contains("a node's file does not fit the graph (3 problems above)") && QString::fromUtf8(r.err).contains("--keep-going"),
             qPrintable(r.err));
    r = test::runCliProcess({"run", graph, "--frames", "30", "--keep-going"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(QString::fromUtf8(r.err).contains("is for sword and this graph is for golf"), qPrintable(r.err));
    // The legitimate neighbour runs quietly.
    r = test::runCliProcess({"run", variant(dir, "sword-fitted.kgraph", {}, "sword"), "--frames", "30"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(!QString::fromUtf8(r.err).contains("did not fit"), qPrintable(r.err));
    // eval: refused in one line naming the graph and the node, no table.
    REQUIRE_MOCAP_DATA(mocap);
    const QString sword = variant(dir, "sword-fitted.kgraph", kRegressions + "bat.json", "sword");
    r = test::runCliProcess({"eval", sword, "--mocap", mocap + "/02_08_iclone.bvh", "--frames-to", "119"});
    QCOMPARE(r.exitCode, 1);
    const QString line = QString::fromUtf8(r.err).trimmed();
    QVERIFY2(!line.contains('\n') && line.contains(sword + ": swivel: set bat.json is for bat and this graph is for sword"),
             qPrintable(line));
    QVERIFY(r.out.isEmpty());
}

QTEST_GUILESS_MAIN(TestGraphContext)
#include "tst_graph_context.moc"
