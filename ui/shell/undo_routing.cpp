#include "undo_routing.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QWidget>

namespace kg::ui {
namespace {

bool isUndoOrRedo(const QKeyEvent* e)
{
    return e->matches(QKeySequence::Undo) || e->matches(QKeySequence::Redo)
           || (e->key() == Qt::Key_Z && e->modifiers() == (Qt::ControlModifier | Qt::ShiftModifier))
           || (e->key() == Qt::Key_Y && e->modifiers() == Qt::ControlModifier);
}

// The line edit a focused widget types into, if any.
QLineEdit* typingField(QWidget* w)
{
    if (auto* line = qobject_cast<QLineEdit*>(w))
        return line;
    if (auto* combo = qobject_cast<QComboBox*>(w))
        return combo->isEditable() ? combo->lineEdit() : nullptr;
    if (qobject_cast<QAbstractSpinBox*>(w))
        return w->findChild<QLineEdit*>();
    return nullptr;
}

} // namespace

UndoRouting::UndoRouting(QWidget* window) : QObject(window), window_(window) { qApp->installEventFilter(this); }

UndoRouting::~UndoRouting() { qApp->removeEventFilter(this); }

bool UndoRouting::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::ShortcutOverride || !window_)
        return false;
    auto* key = static_cast<QKeyEvent*>(event);
    if (!isUndoOrRedo(key))
        return false;
    auto* w = qobject_cast<QWidget*>(watched);
    if (!w || w->window() != window_->window())
        return false;
    const QLineEdit* field = typingField(w);
    if (!field || field->isModified())
        return false;   // not a field, or typing in progress: as usual
    event->ignore();    // not claimed: the window's Undo / Redo shortcut runs
    return true;
}

} // namespace kg::ui
