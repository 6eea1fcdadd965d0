// The device picker beside a live tracker's `source` text field (a String parameter
// with editorHint kDeviceUriHint): a "Devices" button whose menu lists the devices
// found (device_choices.h) under a heading per kind, re-listed each time the menu
// opens and by its Refresh item. Choosing one emits chosen() once with the URI to
// set (applyDeviceChoice: a FASTRAK moved to another port keeps its options); the
// editor reports it as one edit, which the inspector commits as one undo step, as it
// does the text field's. A device that cannot be used as it is (a Polhemus without
// its firmware) is shown disabled with the reason; an empty listing says so; the
// source set now is checked. The text field beside stays editable.
//
// Thread: the picker is GUI-thread only. Each listing runs the provider on a worker
// thread of its own (QThread::create), so a slow libusb start does not stall the
// GUI, and comes back to the GUI thread by that thread's finished signal (a queued
// connection) tagged with a generation number: a listing older than the newest one
// asked for is dropped. The provider must therefore be callable from any thread (the
// default, listDeviceChoices, is); one that throws yields an empty listing with the
// reason. Ownership: the menu is the picker's child. A worker shares nothing with the
// picker but the provider's copy and its own result, and deletes itself when done:
// a picker destroyed mid-listing loses the result, the worker still finishes.
#pragma once

#include "device_choices.h"

#include <QToolButton>

#include <cstdint>
#include <functional>

class QMenu;

namespace kg::ui {

class DevicePicker : public QToolButton {
    Q_OBJECT
public:
    using Provider = std::function<DeviceListing()>;

    explicit DevicePicker(QWidget* parent = nullptr);

    // What the menu lists; unset or empty: listDeviceChoices. Takes effect at the
    // next listing. Tests set a fake list.
    void setProvider(Provider provider);
    // The source set now: its entry is checked, its options kept by a choice.
    void setCurrent(const QString& source);

    // Starts a listing (the menu says "Listing devices..." until it comes back).
    void refresh();
    // A listing asked for has not come back yet.
    bool listing() const { return pending_; }
    QMenu* menu() const { return menu_; }

signals:
    // The user chose a device: the source to set.
    void chosen(const QString& source);
    // The newest listing came back and the menu shows it.
    void listed();

private:
    void deliver(std::uint64_t generation, const DeviceListing& listing);
    void rebuildMenu();
    void onTriggered(QAction* action);

    QMenu* menu_ = nullptr;
    Provider provider_;
    QString current_;
    DeviceListing listing_;
    bool haveListing_ = false;
    bool pending_ = false;
    std::uint64_t generation_ = 0;
};

} // namespace kg::ui
