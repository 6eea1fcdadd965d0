// The devices a live tracker's `source` may name, as the inspector's device picker
// offers them: what `kinegraph-cli devices` lists (serial ports as fastrak:PORT, the
// Polhemus devices on USB as liberty:usb / patriot:usb, with their firmware state)
// and the FASTRAK emulators running here (kinegraph-fastrak-emu's default link,
// /tmp/kinegraph-fastrak-PID, as fastrak:LINK). The URI schemes are
// devices/device_uri.h's; it has no "none" or emulator scheme of its own.
// Thread: any. listDeviceChoices enumerates afresh each call; libusb's start can
// take a while, so the picker calls it off the GUI thread.
#pragma once

#include "devices/device_list.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace kg::ui {

struct DeviceChoice {
    enum class Group { Emulator, Serial, Usb };
    Group group = Group::Serial;
    QString uri;      // the source to set; empty: the device cannot be used as it is
    QString title;    // "fastrak:/dev/ttyUSB0", "Patriot (no firmware)"
    QString detail;   // the adapter, its USB id, bus and address; may be empty
    QString note;     // why it cannot be used (uri empty only): "needs its firmware loaded first ..."
};

struct DeviceListing {
    std::vector<DeviceChoice> choices;   // emulators, then serial ports, then USB, each in the lister's order
    QString usbError;                    // libusb could not start: the USB devices are unknown
};

// The choices from what the listers returned. `emulatorLinks`: the emulators' link
// paths. Pure.
DeviceListing makeDeviceListing(const std::vector<devices::SerialPortEntry>& ports,
                                const std::vector<devices::UsbTrackerEntry>& usb, const QString& usbError,
                                const QStringList& emulatorLinks);

// The links of the running FASTRAK emulators: /tmp/kinegraph-fastrak-<digits> links
// whose pty still exists (a stale link of an emulator gone is skipped). Sorted.
QStringList listEmulatorLinks();

// devices::listSerialPorts, devices::listUsbTrackers and listEmulatorLinks, made
// into choices. Never throws; a libusb failure is usbError.
DeviceListing listDeviceChoices();

// The source to set when `chosen` is picked while `current` is set: `chosen` with
// the query options of `current` when both have one scheme (a FASTRAK moved to
// another port keeps its baud and stations), else `chosen` as it is.
QString applyDeviceChoice(const QString& current, const QString& chosen);

} // namespace kg::ui
