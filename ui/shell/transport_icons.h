// The transport's icons, drawn in the palette's button text colour so they read as
// enabled on the dark theme (Fusion's standard media icons are dark grey on dark
// grey and looked disabled). Crisp at any device pixel ratio: painted as vectors
// into a 2x pixmap. Thread: GUI thread.
#pragma once

#include <QColor>
#include <QIcon>

namespace kg::ui {

enum class TransportGlyph { Play, Pause, Stop, Step, Loop };

QIcon transportIcon(TransportGlyph glyph, const QColor& colour);

} // namespace kg::ui
