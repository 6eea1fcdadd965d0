#include "device_picker.h"

#include <QMenu>
#include <QThread>

#include <exception>
#include <memory>
#include <utility>

namespace kg::ui {
namespace {

QString withoutOptions(const QString& uri)
{
    return uri.section(QLatin1Char('?'), 0, 0);
}

QString groupHeading(DeviceChoice::Group g)
{
    switch (g) {
    case DeviceChoice::Group::Emulator: return DevicePicker::tr("FASTRAK emulators");
    case DeviceChoice::Group::Serial: return DevicePicker::tr("Serial ports (FASTRAK)");
    case DeviceChoice::Group::Usb: return DevicePicker::tr("Polhemus USB");
    }
    return {};
}

QAction* addNote(QMenu* menu, const QString& objectName, const QString& text, bool bold = false)
{
    QAction* a = menu->addAction(text);
    a->setObjectName(objectName);
    a->setEnabled(false);
    if (bold) {
        QFont f = a->font();
        f.setBold(true);
        a->setFont(f);
    }
    return a;
}

} // namespace

DevicePicker::DevicePicker(QWidget* parent) : QToolButton(parent)
{
    setObjectName(QStringLiteral("devices"));
    setText(tr("Devices \u25be"));
    setToolTip(tr("Choose a device found on this machine: serial ports (FASTRAK), Polhemus trackers on USB, "
                  "running FASTRAK emulators"));
    menu_ = new QMenu(this);
    menu_->setObjectName(QStringLiteral("deviceMenu"));
    menu_->setToolTipsVisible(true);
    connect(menu_, &QMenu::aboutToShow, this, &DevicePicker::refresh);
    connect(menu_, &QMenu::triggered, this, &DevicePicker::onTriggered);
    // Not setMenu(): its popup runs a nested event loop inside the press.
    connect(this, &QToolButton::clicked, this, [this] { menu_->popup(mapToGlobal(rect().bottomLeft())); });
    rebuildMenu();
}

void DevicePicker::setProvider(Provider provider)
{
    provider_ = std::move(provider);
}

void DevicePicker::setCurrent(const QString& source)
{
    current_ = source;
    const QString device = withoutOptions(source);
    for (QAction* a : menu_->actions())
        if (a->isCheckable())
            a->setChecked(a->data().toString() == device);
}

void DevicePicker::refresh()
{
    const std::uint64_t generation = ++generation_;
    pending_ = true;
    rebuildMenu();
    auto result = std::make_shared<DeviceListing>();
    QThread* worker = QThread::create([provider = provider_, result] {
        try {
            *result = provider ? provider() : listDeviceChoices();
        } catch (const std::exception& e) {
            *result = {};
            result->usbError = QString::fromLocal8Bit(e.what());
        }
    });
    // finished is emitted on the worker; `this` lives on the GUI thread: queued.
    connect(worker, &QThread::finished, this, [this, generation, result] { deliver(generation, *result); });
    connect(worker, &QThread::finished, worker, &QObject::deleteLater);
    worker->start();
}

void DevicePicker::deliver(std::uint64_t generation, const DeviceListing& listing)
{
    if (generation != generation_)
        return;   // a newer listing is on its way
    pending_ = false;
    listing_ = listing;
    haveListing_ = true;
    rebuildMenu();
    emit listed();
}

void DevicePicker::rebuildMenu()
{
    // Only from refresh and deliver, never inside a triggered action's handler (the
    // Refresh item reopens the menu by a queued call).
    menu_->clear();
    if (pending_)
        addNote(menu_, QStringLiteral("listing"), tr("Listing devices\u2026"));
    if (haveListing_) {
        if (listing_.choices.empty())
            addNote(menu_, QStringLiteral("none"), tr("no serial ports or Polhemus USB devices found"));
        const QString device = withoutOptions(current_);
        for (const DeviceChoice::Group g :
             {DeviceChoice::Group::Emulator, DeviceChoice::Group::Serial, DeviceChoice::Group::Usb}) {
            bool headed = false;
            const bool usbUnknown = g == DeviceChoice::Group::Usb && !listing_.usbError.isEmpty();
            for (const DeviceChoice& c : listing_.choices) {
                if (c.group != g)
                    continue;
                if (!headed) {
                    menu_->addSeparator();
                    addNote(menu_, QStringLiteral("heading"), groupHeading(g), true);
                    headed = true;
                }
                // The second column (after the tab): what the device is, or why it
                // cannot be used (then what it is goes to the tooltip).
                const QString second = c.uri.isEmpty() ? c.note : c.detail;
                QAction* a = menu_->addAction(second.isEmpty() ? c.title : c.title + QLatin1Char('\t') + second);
                if (c.uri.isEmpty())
                    a->setToolTip(c.detail);
                a->setObjectName(c.uri.isEmpty() ? QStringLiteral("unusable") : QStringLiteral("device"));
                a->setData(c.uri);
                a->setEnabled(!c.uri.isEmpty());
                a->setCheckable(!c.uri.isEmpty());
                a->setChecked(!c.uri.isEmpty() && c.uri == device);
            }
            if (usbUnknown) {
                if (!headed) {
                    menu_->addSeparator();
                    addNote(menu_, QStringLiteral("heading"), groupHeading(g), true);
                }
                addNote(menu_, QStringLiteral("usbError"), tr("unknown: %1").arg(listing_.usbError));
            }
        }
    }
    menu_->addSeparator();
    QAction* refresh = menu_->addAction(tr("Refresh"));
    refresh->setObjectName(QStringLiteral("refresh"));
}

void DevicePicker::onTriggered(QAction* action)
{
    if (action->objectName() == QLatin1String("refresh")) {
        // Reopening lists again (aboutToShow). Queued: the menu is still delivering
        // this action, which the listing's rebuild deletes.
        QMetaObject::invokeMethod(this, [this] { menu_->popup(mapToGlobal(rect().bottomLeft())); }, Qt::QueuedConnection);
        return;
    }
    const QString uri = action->data().toString();
    if (!uri.isEmpty())
        emit chosen(applyDeviceChoice(current_, uri));
    setCurrent(current_);   // the trigger toggled the entry's check; the source set decides it
}

} // namespace kg::ui
