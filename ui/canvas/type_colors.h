// Colours of value types and node categories on the canvas, and the legend the
// palette shows. One table so ports, wires and the legend never disagree.
//
// Thread: GUI thread (QColor is cheap to copy; the tables are built on first use).
#pragma once

#include <QColor>
#include <QList>
#include <QString>

namespace kg::ui {

// A port's and wire's colour for a value type name ("Scalar", "Transform", ...).
// Unknown (plugin) types get a stable colour derived from the name.
QColor typeColor(const QString& typeName);

// A node's header colour for its palette category ("Sources", "Body", ...).
QColor categoryColor(const QString& category);

struct LegendEntry {
    QString typeName;
    QColor color;
};
// The built-in value types in a fixed, readable order, for the palette's legend.
QList<LegendEntry> typeLegend();

} // namespace kg::ui
