// Edits cost what they change: the compile steps alone, the typed snapshot that is
// the change signature, instance reuse (a parameter edit configures one node, a wire
// edit none, state carried by the very instance), the resource cache, and the
// runtime's worker compile with stale results dropped and the node-status snapshot.
#include "graph/compile_steps.h"
#include "graph/compiler.h"
#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "graph/resource_cache.h"
#include "graph/scheduler.h"
#include "support/test_nodes.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace kg;

namespace {

bool writeFile(const QString& path, const QByteArray& text)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text) == text.size();
}

bool readFile(const QString& path, QByteArray* out, QString* error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot open").arg(path);
        return false;
    }
    *out = f.readAll();
    return true;
}

} // namespace

class TestIncrementalCompile : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

    GraphSnapshot snapshotOf(const GraphDocument& doc, const ProbeSet* probes = nullptr, double rate = 60.0)
    {
        return GraphSnapshot::of(doc, probes, PrepareContext{rate});
    }

private slots:
    void initTestCase() { test::registerTestNodes(registry_); }

    // ---- the steps, one at a time ------------------------------------------------
    void resolveTypesNamesTheNode()
    {
        GraphDocument doc(registry_);
        doc.applyInsertNode({7, "no.such", "ghost", {}});
        compile::Errors errors;
        compile::resolveTypes(snapshotOf(doc), errors);
        QCOMPARE(errors.size(), 1);
        QCOMPARE(errors.first().node, 7);
        QVERIFY(errors.first().message.contains("ghost: unknown node type 'no.such'"));
    }

    void checkLinksResolvesDriversByIndex()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.b"}));
        compile::Errors errors;
        const GraphSnapshot s = snapshotOf(doc);
        const compile::LinkTable t = compile::checkLinks(s, errors);
        QVERIFY(errors.isEmpty());
        const int m = int(s.node(doc.findNode("m")) - s.nodes.data());
        const int c = int(s.node(doc.findNode("c")) - s.nodes.data());
        QCOMPARE(t.drivers[size_t(m)][1], std::make_pair(c, registry_.find("time.clock")->outputIndex("time")));
        QCOMPARE(t.drivers[size_t(m)][0], std::make_pair(-1, -1));
        QCOMPARE(t.downstream[size_t(c)], std::vector<int>{m});

        // A hand-edited file can still hold a link to a port that is not there.
        doc.applyInsertLink({doc.findNode("c"), "nope", doc.findNode("m"), "a"});
        errors.clear();
        compile::checkLinks(snapshotOf(doc), errors);
        QCOMPARE(errors.size(), 1);
        QVERIFY(errors.first().message.contains("c.nope: no such output"));
    }

    void orderNodesNamesACycle()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "a=math.muladd b=math.muladd", {"a.out->b.a"}));
        doc.applyInsertLink({doc.findNode("b"), "out", doc.findNode("a"), "a"});   // the document would refuse it
        compile::Errors errors;
        const GraphSnapshot s = snapshotOf(doc);
        const std::vector<int> order = compile::orderNodes(s, compile::checkLinks(s, errors), errors);
        QVERIFY(order.empty());
        QCOMPARE(errors.size(), 1);
        QCOMPARE(errors.first().message, QString("cycle through a, b"));
    }

    void resolveParamsFillsDefaultsAndResolvesFiles()
    {
        GraphDocument doc(registry_);
        const NodeId t = doc.addNode("source.take", "t");
        doc.setBaseDirectory("/graphs");
        QVERIFY(doc.setParam(t, "file", "takes/a.csv"));
        GraphSnapshot s = snapshotOf(doc);
        ParamValues p = compile::resolveParams(s, *s.node(t));
        QCOMPARE(p.string("file"), QString("/graphs/takes/a.csv"));
        QCOMPARE(p.boolean("loop"), false);   // the declared default, filled in
        QVERIFY(p.contains("start"));
        QVERIFY(doc.setParam(t, "file", "memory:eval-take"));   // never a path
        s = snapshotOf(doc);
        QCOMPARE(compile::resolveParams(s, *s.node(t)).string("file"), QString("memory:eval-take"));
    }

    // ---- the snapshot is the change signature ------------------------------------
    void snapshotComparesFieldByField()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.a"}));
        const GraphSnapshot a = snapshotOf(doc);
        QVERIFY(a.samePlanAs(snapshotOf(doc)));
        QVERIFY(doc.renameNode(doc.findNode("m"), "renamed"));
        QVERIFY(a.samePlanAs(snapshotOf(doc)));                    // names do not shape the plan
        QVERIFY(!a.samePlanAs(snapshotOf(doc, nullptr, 120.0)));   // the rate does
        QVERIFY(doc.setParam(doc.findNode("renamed"), "b", 2.0));
        QVERIFY(!a.samePlanAs(snapshotOf(doc)));
        doc.undoStack()->undo();
        QVERIFY(a.samePlanAs(snapshotOf(doc)));
        QVERIFY(doc.disconnectPorts({doc.findNode("c"), "time", doc.findNode("renamed"), "a"}));
        QVERIFY(!a.samePlanAs(snapshotOf(doc)));
        doc.undoStack()->undo();
        ProbeSet probes;
        probes.add(doc.findNode("c"), "time", typeId<Scalar>());
        QVERIFY(!a.samePlanAs(snapshotOf(doc, &probes)));
        doc.setBaseDirectory("/elsewhere");
        QVERIFY(!a.samePlanAs(snapshotOf(doc)));
    }

    // ---- instance reuse ----------------------------------------------------------
    void parameterEditConfiguresOneNode()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd k=math.muladd", {"c.time->m.a", "m.out->k.a"}));
        Compiler compiler;
        CompileResult first = compiler.compile(doc, nullptr, {});
        QVERIFY(first.ok());
        QCOMPARE(first.configured, 3u);
        QCOMPARE(first.reused, 0u);
        QVERIFY(doc.setParam(doc.findNode("m"), "b", 4.0));
        CompileResult second = compiler.compile(doc, nullptr, {});
        QVERIFY(second.ok());
        QCOMPARE(second.configured, 1u);
        QCOMPARE(second.reused, 2u);
        QCOMPARE(second.plan->reusedNodeCount(), 2u);
        auto instance = [](const Plan& p, NodeId id) { return p.sharedNode(std::size_t(p.opIndexOf(id))); };
        for (const char* name : {"c", "k"})
            QCOMPARE(instance(*second.plan, doc.findNode(name)), instance(*first.plan, doc.findNode(name)));
        QVERIFY(instance(*second.plan, doc.findNode("m")) != instance(*first.plan, doc.findNode("m")));
    }

    void wireEditConfiguresNone()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.a"}));
        Compiler compiler;
        CompileResult first = compiler.compile(doc, nullptr, {});
        QVERIFY(doc.connectPorts({doc.findNode("c"), "frame", doc.findNode("m"), "b"}).ok());
        CompileResult second = compiler.compile(doc, nullptr, {});
        QVERIFY(second.ok());
        QCOMPARE(second.configured, 0u);
        QCOMPARE(second.reused, 2u);
        QVERIFY(second.plan->dump() != first.plan->dump());   // the wiring did change
    }

    // A connected output the node cannot serve fails the compile, naming the node,
    // the port and why: a source.take port whose tracker the take lacks. Checked on
    // every compile, so a wire edit (which configures nothing) is caught too;
    // unconnected, the port is fine.
    void connectedOutputTheTakeLacksFailsTheCompile()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("renamed.csv");
        QVERIFY(writeFile(file, "# kinegraph-take 1\n# rate 60\n"
                                "time,shoulder.px,shoulder.py,shoulder.pz,shoulder.qw,shoulder.qx,shoulder.qy,shoulder.qz,"
                                "shoulder.valid,club.px,club.py,club.pz,club.qw,club.qx,club.qy,club.qz,club.valid\n"
                                "0,0,1.4,0,1,0,0,0,1,0,1,0.3,1,0,0,0,1\n"));
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "take=source.take a=tracker.split b=tracker.split", {"take.shoulder->a.sample"}));
        QVERIFY(doc.setParam(doc.findNode("take"), "file", file));
        Compiler compiler;
        CompileResult first = compiler.compile(doc, nullptr, {});
        QVERIFY2(first.ok(), qPrintable(first.errorText()));   // 'tool' is not connected: fine
        QVERIFY(doc.connectPorts({doc.findNode("take"), "tool", doc.findNode("b"), "sample"}).ok());
        const CompileResult second = compiler.compile(doc, nullptr, {});
        QCOMPARE(second.errors.size(), 1);
        QCOMPARE(second.errors.first().node, doc.findNode("take"));
        QCOMPARE(second.errors.first().port, QString("tool"));
        QCOMPARE(second.errors.first().message,
                 QStringLiteral("take.tool: the take %1 has no tracker 'tool' (it has shoulder, club)").arg(file));
        QVERIFY(!second.plan);
        // A joint tracker (evaluation, fitting, the ghost) is optional: a take from
        // three real trackers has none.
        QVERIFY(doc.disconnectPorts({doc.findNode("take"), "tool", doc.findNode("b"), "sample"}));
        QVERIFY(doc.connectPorts({doc.findNode("take"), "left_elbow", doc.findNode("b"), "sample"}).ok());
        const CompileResult third = compiler.compile(doc, nullptr, {});
        QVERIFY2(third.ok(), qPrintable(third.errorText()));
    }

    void reuseNeedsALivePlanAndTheSameRate()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.a"}));
        Compiler compiler;
        QCOMPARE(compiler.compile(doc, nullptr, {}).configured, 2u);   // freed at once: nothing owns them
        QCOMPARE(compiler.compile(doc, nullptr, {}).configured, 2u);
        CompileResult held = compiler.compile(doc, nullptr, {});
        QCOMPARE(compiler.compile(doc, nullptr, {}).reused, 2u);
        QCOMPARE(compiler.compile(doc, nullptr, PrepareContext{120.0}).configured, 2u);   // prepare(rate) again
        CompileResult at120 = compiler.compile(doc, nullptr, PrepareContext{120.0});
        compiler.invalidate();
        QCOMPARE(compiler.compile(doc, nullptr, PrepareContext{120.0}).configured, 2u);
    }

    // The reused instance is the running one: its state simply goes on, across the
    // swap, and the edited neighbour's state is carried by adoptState as before.
    void stateGoesOnThroughAnEditOfAnotherNode()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter k=test.counter", {}));
        ProbeSet probes;
        auto n = probes.add(doc.findNode("n"), "count", typeId<Scalar>(), 64);
        auto k = probes.add(doc.findNode("k"), "count", typeId<Scalar>(), 64);
        Compiler compiler;
        Scheduler s;
        s.submit(compiler.compile(doc, &probes, {}).plan);
        std::size_t reused = 0;
        s.runOffline(20, 60.0, [&](std::int64_t f) {
            if (f != 9)
                return;
            QVERIFY(doc.setParam(doc.findNode("k"), "step", 2.0));
            CompileResult r = compiler.compile(doc, &probes, {});
            reused = r.reused;
            s.submit(std::move(r.plan));
        });
        QCOMPARE(reused, 1u);
        std::vector<double> counts, kCounts;
        n->drain([&](std::int64_t, double, const void* v) { counts.push_back(*static_cast<const double*>(v)); });
        k->drain([&](std::int64_t, double, const void* v) { kCounts.push_back(*static_cast<const double*>(v)); });
        QCOMPARE(counts.size(), 20u);
        for (std::size_t i = 0; i < counts.size(); ++i)
            QCOMPARE(counts[i], double(i + 1));
        QCOMPARE(kCounts[9], 10.0);
        QCOMPARE(kCounts[10], 12.0);   // carried over by adoptState, then the new step
    }

    // ---- resources ---------------------------------------------------------------
    void resourcesAreSharedUntilTheFileChanges()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("r.txt");
        QVERIFY(writeFile(path, "one"));
        ResourceCache cache;
        QString why;
        auto a = cache.load<QByteArray>(path, readFile, &why);
        auto b = cache.load<QByteArray>(dir.path() + "/./r.txt", readFile, &why);   // the same canonical file
        QVERIFY(a && b);
        QCOMPARE(a.get(), b.get());
        QCOMPARE(cache.misses(), 1u);
        QCOMPARE(cache.hits(), 1u);
        QVERIFY(writeFile(path, "three"));   // another size: read again
        auto c = cache.load<QByteArray>(path, readFile, &why);
        QCOMPARE(*c, QByteArray("three"));
        QCOMPARE(*a, QByteArray("one"));     // what a holder has never changes
        QCOMPARE(cache.misses(), 2u);
        QVERIFY(!cache.load<QByteArray>(dir.filePath("missing.txt"), readFile, &why));
        QVERIFY(why.contains("missing.txt"));
    }

    void memoryResourcesAndCapacity()
    {
        ResourceCache cache;
        QString why;
        QVERIFY(!cache.put<QByteArray>("not-memory", std::make_shared<QByteArray>("x")));
        QVERIFY(cache.put<QByteArray>("memory:take", std::make_shared<QByteArray>("in memory")));
        auto m = cache.load<QByteArray>("memory:take", readFile, &why);
        QVERIFY(m);
        QCOMPARE(*m, QByteArray("in memory"));
        QVERIFY(!cache.load<QByteArray>("memory:other", readFile, &why));
        QCOMPARE(why, QString("memory:other: no such in-memory resource"));

        QTemporaryDir dir;
        cache.setCapacity(2);
        for (const char* name : {"a", "b", "c"}) {
            QVERIFY(writeFile(dir.filePath(name), name));
            QVERIFY(cache.load<QByteArray>(dir.filePath(name), readFile, &why));
        }
        const std::uint64_t misses = cache.misses();
        QVERIFY(cache.load<QByteArray>(dir.filePath("c"), readFile, &why));   // kept
        QCOMPARE(cache.misses(), misses);
        QVERIFY(cache.load<QByteArray>(dir.filePath("a"), readFile, &why));   // evicted: read again
        QCOMPARE(cache.misses(), misses + 1);
        QVERIFY(cache.load<QByteArray>("memory:take", readFile, &why));      // never evicted
        cache.remove("memory:take");
        QVERIFY(!cache.load<QByteArray>("memory:take", readFile, &why));
    }

    // ---- the runtime: worker compiles, stale results dropped, status -------------
    void workerCompilesAndStaleResultsAreDropped()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "c=time.clock m=math.muladd", {"c.time->m.a"}));
        GraphRuntime rt(doc, 100.0);
        QSignalSpy compiled(&rt, &GraphRuntime::compiled);
        rt.requestCompile();
        rt.requestCompile();              // the same graph, already on its way: nothing more
        QTRY_COMPARE(rt.compiles(), 1);
        rt.requestCompile();              // the same graph as what runs: nothing to do
        QTest::qWait(20);
        QCOMPARE(rt.compiles(), 1);
        QCOMPARE(rt.droppedResults(), 0u);
        QCOMPARE(rt.lastConfigured(), 2u);

        // An edit whose worker compile is overtaken by a newer one is never submitted.
        QVERIFY(doc.setParam(doc.findNode("m"), "b", 2.0));
        rt.requestCompile();
        const std::uint64_t older = rt.generation();
        QVERIFY(doc.setParam(doc.findNode("m"), "b", 3.0));
        QVERIFY(rt.sync());
        QVERIFY(rt.generation() > older);
        QCOMPARE(rt.compiles(), 2);
        QCOMPARE(rt.lastConfigured(), 1u);
        QTRY_COMPARE(rt.droppedResults(), 1u);
        QCOMPARE(rt.compiles(), 2);
        QCOMPARE(compiled.count(), 2);

        // A request equal to what runs (a rename; an undo back) compiles nothing.
        QVERIFY(doc.renameNode(doc.findNode("m"), "mm"));
        rt.requestCompile();
        QTest::qWait(50);
        QCOMPARE(rt.compiles(), 2);
        rt.scheduler().runOffline(2, 100.0);
        const Plan* plan = rt.scheduler().currentPlan();
        QVERIFY(plan);
        QCOMPARE(plan->opCount(), 2u);
    }

    // One probe model: the document lists the probes, the runtime taps exactly those,
    // and undo brings a removed probe (and its tapping) back.
    void runtimeTapsTheDocumentsProbes()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter", {}));
        const NodeId n = doc.findNode("n");
        QVERIFY(doc.addProbe(n, "count"));
        GraphRuntime rt(doc, 100.0);
        QVERIFY(rt.ring(n, "count"));
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(10, 100.0);
        rt.drainProbes();
        const ProbeHistory* h = rt.history(n, "count");
        QVERIFY(h);
        QCOMPARE(h->size(), 10u);
        QCOMPARE(h->values(9)[0], 10.0);
        QCOMPARE(h->frame(9), std::int64_t(9));
        rt.refreshStatus();
        const NodeStatus* s = rt.status()->find(n);
        QVERIFY(s);
        QCOMPARE(s->probes.size(), 1u);
        QCOMPARE(s->probes[0].port, QString("count"));
        QCOMPARE(s->probes[0].components, std::vector<double>{10.0});

        QVERIFY(doc.removeProbe(n, "count"));
        QVERIFY(!rt.ring(n, "count"));
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(1, 100.0);
        QCOMPARE(rt.scheduler().currentPlan()->tapCount(), 0u);
        doc.undoStack()->undo();
        QVERIFY(rt.ring(n, "count"));
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(1, 100.0);
        QCOMPARE(rt.scheduler().currentPlan()->tapCount(), 1u);

        // Removing the node takes its probe with it (one undo step restores both).
        QVERIFY(doc.removeNode(n));
        QVERIFY(!rt.ring(n, "count"));
        doc.undoStack()->undo();
        QVERIFY(rt.ring(n, "count"));
    }

    // A bypassed node runs nothing: each output passes on the first connected input
    // of its type (else the type's default); one undo step; saved with the graph;
    // shown in the node status.
    void bypassPassesTheFirstInputThrough()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter m=math.muladd k=math.muladd", {"n.count->m.b", "m.out->k.a"}));
        const NodeId m = doc.findNode("m"), k = doc.findNode("k");
        QVERIFY(doc.setParam(m, "a", 10.0));
        QVERIFY(doc.addProbe(m, "out"));
        QVERIFY(doc.addProbe(k, "out"));
        GraphRuntime rt(doc, 100.0);
        auto runOne = [&] {
            QVERIFY(rt.sync());
            rt.scheduler().runOffline(3, 100.0);
            rt.drainProbes();
        };
        auto last = [&](NodeId id) {
            const ProbeHistory* h = rt.history(id, "out");
            return h && h->size() ? h->values(h->size() - 1)[0] : -1.0;
        };
        runOne();
        QCOMPARE(last(m), 10.0 * 3.0);   // a * b + c with b = count
        QSignalSpy bypass(&doc, &GraphDocument::bypassChanged);
        QVERIFY(doc.setBypassed(m, true));
        QVERIFY(!doc.setBypassed(m, true));   // already so: nothing pushed
        QCOMPARE(bypass.count(), 1);
        runOne();
        QCOMPARE(last(m), 3.0);          // b's count passed through (the first connected Scalar input)
        QCOMPARE(last(k), 3.0);
        QCOMPARE(rt.scheduler().currentPlan()->opCount(), 2u);
        rt.refreshStatus();
        QVERIFY(rt.status()->find(m) && rt.status()->find(m)->bypassed && !rt.status()->find(m)->inPlan);
        QVERIFY(!rt.status()->find(k)->bypassed);

        // Saved with the graph, loaded back.
        GraphDocument copy(registry_);
        QVERIFY(loadGraphFromJson(graphToJson(doc), "copy.kgraph", copy).ok);
        QVERIFY(copy.node(m)->bypassed);
        QVERIFY(!copy.node(k)->bypassed);

        doc.undoStack()->undo();
        QVERIFY(!doc.node(m)->bypassed);
        runOne();
        QCOMPARE(last(m), 30.0);

        // Nothing of the type connected: the type's default.
        QVERIFY(doc.disconnectPorts({doc.findNode("n"), "count", m, "b"}));
        QVERIFY(doc.setBypassed(m, true));
        runOne();
        QCOMPARE(last(m), 0.0);
    }

    void statusSnapshotOutlivesThePlan()
    {
        GraphDocument doc(registry_);
        QVERIFY(test::buildGraph(doc, "n=test.counter m=math.muladd", {"n.count->m.a"}));
        GraphRuntime rt(doc, 100.0);
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(128, 100.0);
        rt.refreshStatus();
        const std::shared_ptr<const NodeStatusSnapshot> before = rt.status();
        QCOMPARE(before->nodes.size(), 2u);
        const NodeStatus* m = before->find(doc.findNode("m"));
        QVERIFY(m && m->inPlan);
        QVERIFY(m->cookSamples >= 2);   // every 64th frame
        QVERIFY(m->problem.isEmpty());
        QCOMPARE(before->framesCooked, 128);

        // Remove a node: a new plan, the old one freed; the old snapshot stays readable.
        QVERIFY(doc.removeNode(doc.findNode("m")));
        QVERIFY(rt.sync());
        rt.scheduler().runOffline(3, 100.0);
        rt.scheduler().collectRetired();
        rt.refreshStatus();
        QCOMPARE(rt.status()->nodes.size(), 1u);
        QCOMPARE(before->nodes.size(), 2u);
        QVERIFY(before->find(m->id)->cookSamples >= 2);
        QVERIFY(!rt.status()->find(m->id));
    }
};

QTEST_GUILESS_MAIN(TestIncrementalCompile)
#include "tst_incremental_compile.moc"
