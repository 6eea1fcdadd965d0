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

// A subnetwork (a Houdini subnet, a Blender node group): nodes the editor draws as one
// collapsed node at the root of the canvas, and shows alone when the user enters it.
// Layout only: the document's nodes and links stay flat and the compiler never sees
// a subnetwork, so grouping costs nothing at run time. Invariants the document keeps
// (subnetwork_commands.h): members non-empty, ascending, each a node the document has
// and each in no other subnetwork; ids positive and unique.
struct LayoutSubnetwork {
    int id = 0;
    QString name;              // display name ("Truth ghost"); any text
    QList<NodeId> members;     // ascending
    QPointF position;          // scene top-left of the collapsed node at the root
    bool operator==(const LayoutSubnetwork&) const = default;
};

// Where the editor draws things. Positions only of nodes the document has (a node
// without one is placed by the editor); comments in drawing order; subnetworks in the
// order they were made.
struct EditorLayout {
    QHash<NodeId, QPointF> positions;   // scene coordinates of a node's top-left
    QList<LayoutComment> comments;
    QList<LayoutSubnetwork> subnetworks;
};

} // namespace kg
