// Ctrl+Z / Ctrl+Shift+Z (and Ctrl+Y) go to the document's undo stack wherever the
// focus is in the window: a text or number field that holds a committed value (its
// QLineEdit not modified since the last commit) gives the key up, so the shortcut
// (Edit > Undo) runs; a field being edited keeps its own undo of the typing. Editors
// mark their fields unmodified when they commit (ParamEditor::edited, the name field).
//
// Installed as an application event filter by the window it serves; it acts only on
// keys whose focus widget is inside that window. Thread: GUI thread.
#pragma once

#include <QObject>
#include <QPointer>

class QWidget;

namespace kg::ui {

class UndoRouting : public QObject {
    Q_OBJECT
public:
    explicit UndoRouting(QWidget* window);   // child of the window; installs itself on qApp
    ~UndoRouting() override;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QPointer<QWidget> window_;
};

} // namespace kg::ui
