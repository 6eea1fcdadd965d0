// GraphDocument's gestures: every edit between beginGesture and endGesture is one
// undo step, its macro opened at the first edit (graph_document.h).
#include "graph_document.h"

namespace kg {

void GraphDocument::beginGesture(const QString& text)
{
    if (gestureDepth_++ == 0)
        gestureText_ = text;
}

void GraphDocument::endGesture()
{
    Q_ASSERT(gestureDepth_ > 0);
    if (gestureDepth_ == 0 || --gestureDepth_ > 0)
        return;
    if (gestureMacroOpen_) {
        gestureMacroOpen_ = false;
        undo_.endMacro();
    }
}

void GraphDocument::pushCommand(QUndoCommand* command)
{
    if (gestureDepth_ > 0 && !gestureMacroOpen_) {
        undo_.beginMacro(gestureText_);
        gestureMacroOpen_ = true;
    }
    undo_.push(command);
}

} // namespace kg
