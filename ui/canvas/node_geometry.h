// Where things are on a node box: its size, the header, and each port's centre, in
// the node item's coordinates (top-left of the box at 0,0). Computed from the node's
// type (or, for a node whose type is not registered, from the port names its links
// use) and its name; painters and hit-tests read it, items never compute it
// themselves (painters and geometry apart from items, as in QtNodes).
//
// Thread: GUI thread (uses QFontMetrics of the application font).
#pragma once

#include "graph/value_types.h"

#include <QFont>
#include <QList>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QStringList>

namespace kg::ui {

struct PortRow {
    QString name;
    QString typeName;      // "Scalar", ...; empty for a node of unknown type
    QString description;   // PortSpec::description: what it carries, frame, unit
    QPointF centre;        // of the port's circle, node coordinates
};

struct NodeGeometry {
    static constexpr double kHeaderHeight = 24.0;
    static constexpr double kSubtitleHeight = 16.0;
    static constexpr double kRowHeight = 17.0;
    static constexpr double kPortRadius = 5.0;
    static constexpr double kMinWidth = 150.0;
    static constexpr double kCornerRadius = 5.0;

    QSizeF size;
    QList<PortRow> inputs;
    QList<PortRow> outputs;

    QRectF rect() const { return {QPointF(0, 0), size}; }
    QRectF headerRect() const { return {0, 0, size.width(), kHeaderHeight}; }
    QRectF subtitleRect() const { return {0, kHeaderHeight, size.width(), kSubtitleHeight}; }
    // The input (or output) row under `pos` (node coordinates), or -1.
    int inputAt(const QPointF& pos) const;
    int outputAt(const QPointF& pos) const;

    static QFont titleFont();
    static QFont labelFont();
};

// The name of a value type ("Scalar", "Transform", ...); empty for an unknown id.
QString valueTypeName(TypeId id);

struct PortDecl {
    QString name, typeName, description;
};

// Lays out a box with the given title and ports: inputs down the left edge, outputs
// down the right, one row each below the header and the subtitle (the type's name).
NodeGeometry layoutNode(const QString& title, const QString& subtitle, const QList<PortDecl>& inputs,
                        const QList<PortDecl>& outputs);

} // namespace kg::ui
