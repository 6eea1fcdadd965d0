// Plain value types for what a GraphDocument keeps besides nodes and links: the
// editor layout (node positions, comment boxes) and the probes saved with the graph.
// They carry no behaviour and no signals; the document owns the one instance of each
// and edits them through undoable commands (graph_document.h). Any thread may copy a
// value; the document's instances are control-thread only.
#pragma once

#include "node.h"

#include <QHash>
#include <QList>
#include <QPointF>
#include <QRectF>

namespace kg {

struct LayoutComment {
    QString text;
    QRectF rect;   // scene coordinates
    bool operator==(const LayoutComment&) const = default;
};

// A probe saved with the graph: an output port of a node, by node id and port name.
// The port is not checked against the type when the type is unknown (plugin missing).
struct ProbeRef {
    NodeId node = kInvalidNode;
    QString port;
    bool operator==(const ProbeRef&) const = default;
};

// Where the editor draws things. Positions only of nodes the document has (a node
// without one is placed by the editor); comments in drawing order.
struct EditorLayout {
    QHash<NodeId, QPointF> positions;   // scene coordinates of a node's top-left
    QList<LayoutComment> comments;
};

} // namespace kg
