#include "device_choices.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

namespace kg::ui {

DeviceListing makeDeviceListing(const std::vector<devices::SerialPortEntry>& ports,
                                const std::vector<devices::UsbTrackerEntry>& usb, const QString& usbError,
                                const QStringList& emulatorLinks)
{
    DeviceListing out;
    out.usbError = usbError;
    for (const QString& link : emulatorLinks)
        out.choices.push_back({DeviceChoice::Group::Emulator, QStringLiteral("fastrak:") + link,
                               QStringLiteral("fastrak:") + link, QStringLiteral("kinegraph-fastrak-emu"), {}});
    for (const devices::SerialPortEntry& p : ports) {
        QStringList detail;
        if (!p.description.isEmpty())
            detail << p.description;
        if (!p.usbId.isEmpty())
            detail << QStringLiteral("usb %1").arg(p.usbId);
        out.choices.push_back({DeviceChoice::Group::Serial, QStringLiteral("fastrak:") + p.path,
                               QStringLiteral("fastrak:") + p.path, detail.join(QStringLiteral(", ")), {}});
    }
    for (const devices::UsbTrackerEntry& e : usb) {
        DeviceChoice c;
        c.group = DeviceChoice::Group::Usb;
        const QString place = QStringLiteral("bus %1 address %2").arg(e.bus).arg(e.address);
        if (!e.needsFirmware && !e.uri.isEmpty()) {
            c.uri = e.uri;
            c.title = e.uri;
            c.detail = QStringLiteral("%1, %2").arg(e.name, place);
        } else {
            c.title = e.name;
            c.detail = QStringLiteral("%1:%2, %3")
                           .arg(uint(e.vendorId), 4, 16, QLatin1Char('0'))
                           .arg(uint(e.productId), 4, 16, QLatin1Char('0'))
                           .arg(place);
            c.note = e.needsFirmware ? QStringLiteral("needs its firmware loaded first (fxload, docs/devices.md)")
                                     : QStringLiteral("not supported");
        }
        out.choices.push_back(c);
    }
    return out;
}

QStringList listEmulatorLinks()
{
    static const QRegularExpression name(QStringLiteral("^kinegraph-fastrak-[0-9]+$"));
    QStringList out;
    const QDir tmp(QStringLiteral("/tmp"));   // kinegraph-fastrak-emu's default, not QDir::tempPath()
    for (const QFileInfo& f : tmp.entryInfoList({QStringLiteral("kinegraph-fastrak-*")}, QDir::System | QDir::Files))
        if (name.match(f.fileName()).hasMatch() && f.isSymLink() && QFileInfo::exists(f.symLinkTarget()))
            out << f.absoluteFilePath();
    out.sort();
    return out;
}

DeviceListing listDeviceChoices()
{
    QString usbError;
    const std::vector<devices::UsbTrackerEntry> usb = devices::listUsbTrackers(&usbError);
    return makeDeviceListing(devices::listSerialPorts(), usb, usbError, listEmulatorLinks());
}

QString applyDeviceChoice(const QString& current, const QString& chosen)
{
    const qsizetype query = current.indexOf(QLatin1Char('?'));
    if (query < 0 || chosen.contains(QLatin1Char('?')))
        return chosen;
    const QString scheme = current.section(QLatin1Char(':'), 0, 0);
    if (scheme.isEmpty() || chosen.section(QLatin1Char(':'), 0, 0) != scheme)
        return chosen;
    return chosen + current.mid(query);
}

} // namespace kg::ui
