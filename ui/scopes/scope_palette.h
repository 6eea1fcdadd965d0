// Colours of a scope: its background and axes (dark, like the canvas), one colour
// per trace (in legend order, repeating past the table), one per state value.
// Thread: GUI thread.
#pragma once

#include <QColor>

namespace kg::ui::scope_palette {

QColor background();
QColor plotArea();
QColor axis();
QColor grid();
QColor text();
QColor cursor();
QColor trace(int index);
QColor state(int value);   // a band's fill; distinct for 0..5, repeating after

} // namespace kg::ui::scope_palette
