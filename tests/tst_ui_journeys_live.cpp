// The editor's live journey, through the whole window with real input events: the
// FASTRAK emulator streams CMU 02_07 on a pseudo-terminal and is unplugged now and
// then; the user opens the live example, picks the emulator from the Devices menu
// beside the tracker's `source`, and plays. The body moves on the device's clock;
// unplugged, the tracker node says so while the stream keeps running (idle frames,
// the pose held) and nothing of the user's graph changes; plugged back, the problem
// clears and the body moves again, without the user doing anything. Screenshots of
// both moments go to KG_BINARY_DIR/journeys.
#include "graph/graph_document.h"
#include "graph/node_registry.h"
#include "nodes/builtin_library.h"
#include "ui/inspector/device_picker.h"
#include "ui/inspector/inspector.h"
#include "ui/inspector/param_editors.h"
#include "ui/shell/main_window.h"
#include "ui/shell/transport.h"
#include "support/fastrak_emulator.h"
#include "support/journey_editor.h"

#include <QSignalSpy>

using namespace kg;
using namespace kg::test;

namespace {

const QString kTake = QStringLiteral(KG_SOURCE_DIR "/examples/takes/sword-02_07.csv");

double largestMove(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    double moved = 0;
    for (size_t j = 0; j < a.size() && j < b.size(); ++j)
        moved = std::max(moved, (a[j] - b[j]).norm());
    return a.size() == b.size() ? moved : -1.0;
}

} // namespace

class TestUiJourneysLive : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

    QString trackerProblem(Editor& e, NodeId tracker)
    {
        const auto status = e.w().runtime()->status();
        const NodeStatus* s = status ? status->find(tracker) : nullptr;
        return s ? s->problem : QStringLiteral("(no status)");
    }

private slots:
    void initTestCase() { nodes::registerBuiltinNodes(registry_); }

    void pickTheEmulatorPlayAndLiveThroughAnUnplug()
    {
        Emulator emu;
        QVERIFY(emu.start({"--take", kTake, "--loop", "--duration", "120", "--faults", "disconnect", "--fault-every", "4",
                           "--seed", "3", "--disconnect-seconds", "1.5"}));
        Editor e(registry_);
        QVERIFY(e.w().openFile(example("live-fastrak.kgraph")));
        GraphDocument& doc = e.w().document();
        const NodeId tracker = doc.findNode("tracker");
        QVERIFY(tracker != kInvalidNode);

        // Select the tracker (a click on its title) and pick the emulator in Devices.
        GraphView* view = e.w().view();
        NodeItem* item = e.w().scene()->nodeItem(tracker);
        view->centerOn(item);
        QApplication::processEvents();
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(item->pos() + QPointF(30, 10)));
        QTRY_COMPARE(e.w().inspector()->node(), tracker);
        ParamEditor* source = e.w().inspector()->editor("source");
        QVERIFY(source);
        auto* picker = source->findChild<DevicePicker*>(QStringLiteral("devices"));
        QVERIFY(picker);
        QSignalSpy listed(picker, &DevicePicker::listed);
        QTest::mouseClick(picker, Qt::LeftButton, {}, picker->rect().center());
        QMenu* menu = picker->menu();
        QVERIFY(QTest::qWaitForWindowExposed(menu));
        QVERIFY(listed.count() > 0 || listed.wait(10000));
        const QString uri = QStringLiteral("fastrak:") + emu.link;
        QAction* entry = nullptr;
        for (QAction* a : menu->actions())
            if (a->data().toString() == uri)
                entry = a;
        QVERIFY2(entry, qPrintable(uri + " is not in the Devices menu"));
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(entry).center());
        QTRY_VERIFY(!menu->isVisible());
        const QString set = doc.paramValue(tracker, "source").toString();
        QVERIFY2(set.startsWith(uri), qPrintable(set));
        const int steps = doc.undoStack()->count();
        e.w().activateWindow();   // offscreen, the closed menu does not hand activation back
        QVERIFY(QTest::qWaitForWindowActive(&e.w()));

        // Play: the run goes on the device's clock, and the body moves.
        auto* bar = e.w().findChild<TransportBar*>();
        QVERIFY(bar);
        QTest::mouseClick(bar->playButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(e.w().transport()->live(), 15000);
        QTRY_VERIFY_WITH_TIMEOUT(trackerProblem(e, tracker).isEmpty(), 15000);
        std::vector<Vec3> a = mainPose();
        QTRY_VERIFY_WITH_TIMEOUT(!a.empty() && largestMove(a, mainPose()) > 0.005, 5000);

        // Unplugged: the node says so, the stream keeps running (idle frames), the
        // pose holds, the graph is as the user left it.
        QTRY_VERIFY_WITH_TIMEOUT(trackerProblem(e, tracker).contains(QLatin1String("not connected"))
                                     || trackerProblem(e, tracker).contains(QLatin1String("not streaming")),
                                 30000);
        const QString unplugged = trackerProblem(e, tracker);
        const std::int64_t cooked = e.w().runtime()->scheduler().framesCooked();
        QTRY_VERIFY_WITH_TIMEOUT(e.w().runtime()->scheduler().framesCooked() > cooked, 2000);
        QVERIFY(e.w().transport()->running());
        QCOMPARE(doc.undoStack()->count(), steps);
        QCOMPARE(doc.paramValue(tracker, "source").toString(), set);
        e.screenshot("live-unplugged");
        qInfo("unplugged: %s", qPrintable(unplugged));

        // Plugged back: the problem clears by itself and the body moves again.
        QTRY_VERIFY_WITH_TIMEOUT(trackerProblem(e, tracker).isEmpty(), 30000);
        a = mainPose();
        QTRY_VERIFY_WITH_TIMEOUT(largestMove(a, mainPose()) > 0.005, 5000);
        QVERIFY(e.w().transport()->live());
        QVERIFY(e.errors.isEmpty());
        e.screenshot("live-replugged");
        QTest::mouseClick(bar->findChild<QToolButton*>(QStringLiteral("stopButton")), Qt::LeftButton);
        QVERIFY(!e.w().transport()->running());
    }
};

QTEST_MAIN(TestUiJourneysLive)
#include "tst_ui_journeys_live.moc"
