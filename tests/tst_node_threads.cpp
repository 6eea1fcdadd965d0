// The thread contract of graph/node.h, as the editor's runtime keeps it: configure()
// and prepare() run on the compile worker, never on the GUI (control) thread, unless
// the caller compiles itself (GraphRuntime::sync); process() runs on the scheduler
// thread; no instance is destroyed on the scheduler thread, including the instances
// of a compile that was dropped because a newer edit came. Issue 23: node.h used to
// say configure ran on the control thread, and a plugin author who trusted it could
// have touched GUI objects from the worker.
#include "graph/graph_document.h"
#include "graph/graph_runtime.h"
#include "graph/node_registry.h"
#include "graph/playback.h"

#include <QCoreApplication>
#include <QTest>
#include <QThread>

#include <mutex>
#include <set>
#include <vector>

using namespace kg;

namespace {

struct Seen {
    std::mutex mutex;
    std::vector<QThread*> configured, prepared, destroyed;
    std::set<QThread*> processed;
    void clear()
    {
        std::lock_guard lock(mutex);
        configured.clear();
        prepared.clear();
        destroyed.clear();
        processed.clear();
    }
};
Seen seen;
std::atomic<QThread*> schedulerThread{nullptr};

// Records the thread of each entry point. process() only stores an atomic the first
// time and inserts nothing (no allocation on the scheduler thread).
class ThreadProbeNode final : public Node {
public:
    ~ThreadProbeNode() override
    {
        std::lock_guard lock(seen.mutex);
        seen.destroyed.push_back(QThread::currentThread());
    }
    bool configure(const ParamValues&, QString*) override
    {
        std::lock_guard lock(seen.mutex);
        seen.configured.push_back(QThread::currentThread());
        return true;
    }
    void prepare(const PrepareContext&) override
    {
        std::lock_guard lock(seen.mutex);
        seen.prepared.push_back(QThread::currentThread());
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        QThread* expected = nullptr;
        schedulerThread.compare_exchange_strong(expected, QThread::currentThread());
        io.output<Scalar>(0) = 1.0;
    }
};

} // namespace

class TestNodeThreads : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase()
    {
        NodeTypeInfo t;
        t.typeName = QStringLiteral("test.thread_probe");
        t.category = QStringLiteral("Test");
        t.outputs = {PortSpec{QStringLiteral("x"), typeId<Scalar>(), {}}};
        t.create = [] { return std::make_unique<ThreadProbeNode>(); };
        QString why;
        QVERIFY2(registry_.add(t, &why), qPrintable(why));
    }

    void configureRunsOffTheGuiThreadInTheEditor()
    {
        QThread* gui = QCoreApplication::instance()->thread();
        QCOMPARE(QThread::currentThread(), gui);
        seen.clear();
        schedulerThread = nullptr;
        {
            GraphDocument doc(registry_);
            GraphRuntime runtime(doc);
            QVERIFY(doc.addNode(QStringLiteral("test.thread_probe"), QStringLiteral("a")) != kInvalidNode);
            QTRY_VERIFY(runtime.compiles() >= 1);   // the queued compile, on the worker
            {
                std::lock_guard lock(seen.mutex);
                QVERIFY(!seen.configured.empty());
                for (QThread* t : seen.configured)
                    QVERIFY2(t != gui, "configure() ran on the GUI thread");
                for (QThread* t : seen.prepared)
                    QVERIFY2(t != gui, "prepare() ran on the GUI thread");
            }
            runtime.playback().play();
            QTRY_VERIFY(schedulerThread.load() != nullptr);
            QVERIFY(schedulerThread.load() != gui);

            // A burst of edits: the runtime drops results older than the newest, and
            // each new instance is configured on the worker too.
            for (int i = 0; i < 5; ++i)
                QVERIFY(doc.addNode(QStringLiteral("test.thread_probe"), QStringLiteral("b%1").arg(i)) != kInvalidNode);
            QTRY_VERIFY(runtime.scheduler().currentPlan() && runtime.scheduler().currentPlan()->opCount() == 6);
            {
                std::lock_guard lock(seen.mutex);
                for (QThread* t : seen.configured)
                    QVERIFY2(t != gui, "configure() ran on the GUI thread");
            }
            runtime.playback().stop();
        }
        // Every instance is gone, and none went on the scheduler thread.
        std::lock_guard lock(seen.mutex);
        QCOMPARE(seen.destroyed.size(), seen.configured.size());
        for (QThread* t : seen.destroyed)
            QVERIFY2(t != schedulerThread.load(), "an instance was destroyed on the scheduler thread");
    }

    void syncCompilesOnTheCallersThread()
    {
        seen.clear();
        GraphDocument doc(registry_);
        GraphRuntime runtime(doc);
        QVERIFY(doc.addNode(QStringLiteral("test.thread_probe"), QStringLiteral("a")) != kInvalidNode);
        QVERIFY(runtime.sync());
        std::lock_guard lock(seen.mutex);
        QVERIFY(!seen.configured.empty());
        QCOMPARE(seen.configured.back(), QThread::currentThread());   // as node.h says: the caller's
    }
};

QTEST_GUILESS_MAIN(TestNodeThreads)
#include "tst_node_threads.moc"
