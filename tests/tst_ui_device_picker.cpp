// The device picker beside a live source's URI (ui/inspector/device_picker.h), in the
// inspector: its menu lists what the listers found (serial ports as fastrak:PORT,
// Liberty ready, the Patriot disabled with why), a choice by mouse or keyboard is one
// undo step through the same path as the typed text, listing runs off the GUI thread,
// Refresh lists again, and nothing found is said. Split from tst_ui_inspector.
#include "graph/graph_file.h"
#include "support/inspector_parts.h"
#include "support/test_nodes.h"
#include "ui/inspector/device_picker.h"
#include "ui/inspector/inspector.h"
#include "ui/inspector/param_editors.h"

#include <QApplication>
#include <QLineEdit>
#include <QMenu>
#include <QPainter>
#include <QScopeGuard>
#include <QSemaphore>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>

#include <atomic>
#include <memory>

using namespace kg;
using namespace kg::ui;
using kg::test::part;

namespace {

// Devices as the listers give them: two serial ports, a Liberty ready, a Patriot
// without its firmware; `ports` of the serial ones only.
DeviceListing fakeDevices(int ports = 2)
{
    std::vector<devices::SerialPortEntry> serial{{"/dev/ttyUSB0", "FT232R USB UART", "0403:6001"}, {"/dev/ttyS0", {}, {}}};
    serial.resize(std::size_t(ports));
    std::vector<devices::UsbTrackerEntry> usb{{0x0f44, 0xff20, "Liberty HS", false, 1, 4, "liberty:usb"},
                                              {0x0f44, 0xef21, "Patriot (no firmware)", true, 1, 5, {}}};
    return makeDeviceListing(serial, usb, {}, {});
}

DevicePicker* devicePicker(const Inspector& in)
{
    ParamEditor* e = in.editor("source");
    return e ? e->findChild<DevicePicker*>("devices") : nullptr;
}

// The menu's entries named `objectName` ("device", "unusable", "none", ...).
QList<QAction*> menuEntries(QMenu* menu, const QString& objectName)
{
    QList<QAction*> out;
    for (QAction* a : menu->actions())
        if (a->objectName() == objectName)
            out << a;
    return out;
}

QAction* deviceEntry(QMenu* menu, const QString& uri)
{
    for (QAction* a : menuEntries(menu, "device"))
        if (a->data().toString() == uri)
            return a;
    return nullptr;
}

void clickEntry(QMenu* menu, QAction* a)
{
    const QPoint at = menu->actionGeometry(a).center();
    QTest::mouseMove(menu, at);
    QTest::mouseClick(menu, Qt::LeftButton, {}, at);
}

// The inspector's window with the open menu painted where it is on screen.
QImage withOpenMenu(QWidget* window, QMenu* menu)
{
    const QPoint menuAt = menu->mapToGlobal(QPoint()) - window->mapToGlobal(QPoint());
    const QRect all = window->rect().united(QRect(menuAt, menu->size()));
    QImage img(all.size(), QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.drawPixmap(-all.topLeft(), window->grab());
    p.drawPixmap(menuAt - all.topLeft(), menu->grab());
    return img;
}

} // namespace

class TestUiDevicePicker : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase()
    {
        QLocale::setDefault(QLocale::c());
        test::registerTestNodes(registry_);
    }

    // source.tracker's URI has a device picker beside its text: its menu lists what
    // the provider found (serial ports as fastrak:PORT, Liberty ready, the Patriot
    // disabled with why), and a choice, by mouse or keyboard, is one undo step
    // through the same path as the typed text, which stays editable.
    void devicePickerChoiceIsOneUndoStep()
    {
        GraphDocument doc(registry_);
        const NodeId n = doc.addNode("source.tracker", "tracker");
        Inspector in(doc);
        in.setNode(n);
        in.resize(600, 640);
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));
        DevicePicker* picker = devicePicker(in);
        QVERIFY(picker);
        QVERIFY(!part<QToolButton>(in, "stations", "devices"));   // only the URI has one
        // The provider runs on a worker thread: what it touches is shared, not on this stack.
        auto calls = std::make_shared<std::atomic<int>>(0);
        picker->setProvider([calls] {
            ++*calls;
            return fakeDevices();
        });
        auto* text = part<QLineEdit>(in, "source");
        QCOMPARE(text->text(), QString("fastrak:/dev/ttyUSB0"));
        const int base = doc.undoStack()->count();

        QSignalSpy listed(picker, &DevicePicker::listed);
        QTest::mouseClick(picker, Qt::LeftButton, {}, picker->rect().center());
        QMenu* menu = picker->menu();
        QVERIFY(QTest::qWaitForWindowExposed(menu));
        QVERIFY(listed.count() == 1 || listed.wait());
        QCOMPARE(calls->load(), 1);   // the menu's opening listed
        QStringList uris;
        for (QAction* a : menuEntries(menu, "device"))
            uris << a->data().toString();
        QCOMPARE(uris, QStringList({"fastrak:/dev/ttyUSB0", "fastrak:/dev/ttyS0", "liberty:usb"}));
        QVERIFY(deviceEntry(menu, "fastrak:/dev/ttyUSB0")->isChecked());   // the source set now
        QVERIFY(!deviceEntry(menu, "fastrak:/dev/ttyS0")->isChecked());
        QCOMPARE(deviceEntry(menu, "fastrak:/dev/ttyUSB0")->text(), QString("fastrak:/dev/ttyUSB0\tFT232R USB UART, usb 0403:6001"));
        QCOMPARE(deviceEntry(menu, "liberty:usb")->text(), QString("liberty:usb\tLiberty HS, bus 1 address 4"));
        const QList<QAction*> unusable = menuEntries(menu, "unusable");
        QCOMPARE(unusable.size(), 1);
        QVERIFY(!unusable[0]->isEnabled());
        QCOMPARE(unusable[0]->text(), QString("Patriot (no firmware)\tneeds its firmware loaded first (fxload, docs/devices.md)"));
        QCOMPARE(unusable[0]->toolTip(), QString("0f44:ef21, bus 1 address 5"));
        QVERIFY(menuEntries(menu, "none").isEmpty());
        if (const QString shot = qEnvironmentVariable("KG_DEVPICKER_SHOT"); !shot.isEmpty())
            QVERIFY(withOpenMenu(&in, menu).save(shot));

        clickEntry(menu, deviceEntry(menu, "fastrak:/dev/ttyS0"));
        QCOMPARE(doc.paramValue(n, "source").toString(), QString("fastrak:/dev/ttyS0"));
        QCOMPARE(doc.undoStack()->count(), base + 1);
        QCOMPARE(text->text(), QString("fastrak:/dev/ttyS0"));
        QVERIFY(!menu->isVisible());
        doc.undoStack()->undo();
        QCOMPARE(doc.paramValue(n, "source").toString(), QString("fastrak:/dev/ttyUSB0"));
        QCOMPARE(text->text(), QString("fastrak:/dev/ttyUSB0"));

        // The text stays editable; a choice then keeps the typed options of its scheme.
        text->setFocus();
        text->selectAll();
        QTest::keyClicks(text, "fastrak:/dev/ttyUSB0?baud=9600");
        QTest::keyClick(text, Qt::Key_Return);
        QCOMPARE(doc.paramValue(n, "source").toString(), QString("fastrak:/dev/ttyUSB0?baud=9600"));
        const int typed = doc.undoStack()->count();

        // The keyboard: Space opens, Down skips the headings, Return chooses.
        picker->setFocus();
        listed.clear();
        QTest::keyClick(picker, Qt::Key_Space);
        QVERIFY(QTest::qWaitForWindowExposed(menu));
        QVERIFY(listed.count() == 1 || listed.wait());
        QCOMPARE(calls->load(), 2);
        QVERIFY(deviceEntry(menu, "fastrak:/dev/ttyUSB0")->isChecked());   // options aside
        QTest::keyClick(menu, Qt::Key_Down);
        QCOMPARE(menu->activeAction(), deviceEntry(menu, "fastrak:/dev/ttyUSB0"));
        QTest::keyClick(menu, Qt::Key_Down);
        QCOMPARE(menu->activeAction(), deviceEntry(menu, "fastrak:/dev/ttyS0"));
        QTest::keyClick(menu, Qt::Key_Return);
        QCOMPARE(doc.paramValue(n, "source").toString(), QString("fastrak:/dev/ttyS0?baud=9600"));
        QCOMPARE(doc.undoStack()->count(), typed + 1);

        // Another scheme starts without them; choosing the source set pushes nothing.
        QTest::mouseClick(picker, Qt::LeftButton, {}, picker->rect().center());
        QVERIFY(QTest::qWaitForWindowExposed(menu));
        QVERIFY(listed.count() == 2 || listed.wait());
        clickEntry(menu, deviceEntry(menu, "liberty:usb"));
        QCOMPARE(doc.paramValue(n, "source").toString(), QString("liberty:usb"));
        QCOMPARE(doc.undoStack()->count(), typed + 2);
        QTest::mouseClick(picker, Qt::LeftButton, {}, picker->rect().center());
        QVERIFY(QTest::qWaitForWindowExposed(menu));
        QVERIFY(listed.count() == 3 || listed.wait());
        clickEntry(menu, deviceEntry(menu, "liberty:usb"));
        QCOMPARE(doc.undoStack()->count(), typed + 2);
        QVERIFY(deviceEntry(menu, "liberty:usb")->isChecked());   // still the source set
        doc.undoStack()->undo();
        QCOMPARE(doc.paramValue(n, "source").toString(), QString("fastrak:/dev/ttyS0?baud=9600"));
    }

    // Listing runs off the GUI thread: while the provider is still at work the menu is
    // open and says so; Refresh lists again and shows the new list.
    void devicePickerRefreshListsAgain()
    {
        GraphDocument doc(registry_);
        const NodeId n = doc.addNode("source.tracker");
        Inspector in(doc);
        in.setNode(n);
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));
        DevicePicker* picker = devicePicker(in);
        QVERIFY(picker);
        struct Gate {
            QSemaphore go;
            std::atomic<int> calls{0};
        };
        auto gate = std::make_shared<Gate>();
        // However this test ends, a provider still waiting goes on.
        const auto open = qScopeGuard([gate] { gate->go.release(100); });
        picker->setProvider([gate] {
            gate->go.acquire();   // held until the test lets it go
            return fakeDevices(++gate->calls == 1 ? 1 : 2);
        });
        const int base = doc.undoStack()->count();
        QSignalSpy listed(picker, &DevicePicker::listed);

        QTest::mouseClick(picker, Qt::LeftButton, {}, picker->rect().center());
        QMenu* menu = picker->menu();
        QVERIFY(QTest::qWaitForWindowExposed(menu));   // shown while the provider waits
        QVERIFY(picker->listing());
        QCOMPARE(menuEntries(menu, "listing").size(), 1);
        QVERIFY(menuEntries(menu, "device").isEmpty());
        QVERIFY(menuEntries(menu, "none").isEmpty());   // not "nothing found" before it is known
        gate->go.release();
        QVERIFY(listed.wait());
        QVERIFY(!picker->listing());
        QVERIFY(menuEntries(menu, "listing").isEmpty());
        QCOMPARE(menuEntries(menu, "device").size(), 2);   // ttyUSB0 and liberty:usb
        QVERIFY(menu->isVisible());

        const QList<QAction*> refresh = menuEntries(menu, "refresh");
        QCOMPARE(refresh.size(), 1);
        gate->go.release();
        clickEntry(menu, refresh[0]);
        QVERIFY(listed.wait());
        QCOMPARE(gate->calls.load(), 2);
        QVERIFY(menu->isVisible());   // open again, with the new list
        QVERIFY(deviceEntry(menu, "fastrak:/dev/ttyS0"));
        QCOMPARE(menuEntries(menu, "device").size(), 3);
        QCOMPARE(doc.undoStack()->count(), base);   // listing edits nothing
        menu->close();
    }

    // An empty listing says so, and a libusb that cannot start is shown as unknown.
    void devicePickerSaysWhenNothingFound()
    {
        GraphDocument doc(registry_);
        Inspector in(doc);
        in.setNode(doc.addNode("source.tracker"));
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));
        DevicePicker* picker = devicePicker(in);
        QVERIFY(picker);
        // Written here between listings only (a listing's thread starts after the write).
        auto usbError = std::make_shared<QString>();
        picker->setProvider([usbError] { return makeDeviceListing({}, {}, *usbError, {}); });
        QSignalSpy listed(picker, &DevicePicker::listed);
        QTest::mouseClick(picker, Qt::LeftButton, {}, picker->rect().center());
        QMenu* menu = picker->menu();
        QVERIFY(QTest::qWaitForWindowExposed(menu));
        QVERIFY(listed.count() == 1 || listed.wait());
        const QList<QAction*> none = menuEntries(menu, "none");
        QCOMPARE(none.size(), 1);
        QCOMPARE(none[0]->text(), QString("no serial ports or Polhemus USB devices found"));
        QVERIFY(!none[0]->isEnabled());
        QVERIFY(menuEntries(menu, "device").isEmpty());
        QVERIFY(menuEntries(menu, "usbError").isEmpty());
        QCOMPARE(menuEntries(menu, "refresh").size(), 1);

        *usbError = "libusb_init: LIBUSB_ERROR_OTHER";   // read by the next listing only
        clickEntry(menu, menuEntries(menu, "refresh")[0]);
        QVERIFY(listed.wait());
        QCOMPARE(menuEntries(menu, "none").size(), 1);
        const QList<QAction*> unknown = menuEntries(menu, "usbError");
        QCOMPARE(unknown.size(), 1);
        QCOMPARE(unknown[0]->text(), QString("unknown: libusb_init: LIBUSB_ERROR_OTHER"));
        menu->close();
    }

    // The listing's pure parts: a running emulator's link, and options kept by scheme.
    void deviceChoicesFromListers()
    {
        const DeviceListing l = makeDeviceListing({{"/dev/ttyUSB0", {}, {}}}, {}, {}, {"/tmp/kinegraph-fastrak-42"});
        QCOMPARE(int(l.choices.size()), 2);
        QCOMPARE(l.choices[0].group, DeviceChoice::Group::Emulator);   // the emulators first
        QCOMPARE(l.choices[0].uri, QString("fastrak:/tmp/kinegraph-fastrak-42"));
        QCOMPARE(l.choices[1].uri, QString("fastrak:/dev/ttyUSB0"));
        QVERIFY(l.choices[1].detail.isEmpty());

        QCOMPARE(applyDeviceChoice("fastrak:/dev/ttyUSB0?baud=9600&stations=1,2", "fastrak:/dev/ttyS1"),
                 QString("fastrak:/dev/ttyS1?baud=9600&stations=1,2"));
        QCOMPARE(applyDeviceChoice("fastrak:/dev/ttyUSB0?baud=9600", "liberty:usb"), QString("liberty:usb"));
        QCOMPARE(applyDeviceChoice("fastrak:/dev/ttyUSB0", "fastrak:/dev/ttyS1"), QString("fastrak:/dev/ttyS1"));
        QCOMPARE(applyDeviceChoice("take:a.csv", "patriot:usb"), QString("patriot:usb"));
    }
};

QTEST_MAIN(TestUiDevicePicker)
#include "tst_ui_device_picker.moc"
