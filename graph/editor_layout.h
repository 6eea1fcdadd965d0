// Editor-side layout of a graph: node positions, comments, and the probes the user
// keeps on output ports (the signals a graph is about: a training graph's targets
// and fit, say). Kept beside the GraphDocument, never inside it, so layout edits
// never recompile the plan; runners (the editor, kinegraph-cli run) tap the saved
// probes when they run the graph.
// Thread: control (GUI) thread.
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
};

// A probe saved with the graph: an output port of a node, by node id and port name.
struct LayoutProbe {
    NodeId node = kInvalidNode;
    QString port;
    bool operator==(const LayoutProbe&) const = default;
};

class EditorLayout {
public:
    void setPosition(NodeId id, QPointF pos) { positions_[id] = pos; }
    QPointF position(NodeId id) const { return positions_.value(id); }
    bool hasPosition(NodeId id) const { return positions_.contains(id); }
    void removeNode(NodeId id)
    {
        positions_.remove(id);
        probes_.removeIf([id](const LayoutProbe& p) { return p.node == id; });
    }
    const QHash<NodeId, QPointF>& positions() const { return positions_; }

    QList<LayoutComment>& comments() { return comments_; }
    const QList<LayoutComment>& comments() const { return comments_; }

    // In the order they were added; a port is kept once.
    const QList<LayoutProbe>& probes() const { return probes_; }
    void addProbe(const LayoutProbe& p)
    {
        if (!probes_.contains(p))
            probes_.append(p);
    }
    void removeProbe(const LayoutProbe& p) { probes_.removeAll(p); }

    void clear()
    {
        positions_.clear();
        comments_.clear();
        probes_.clear();
    }

private:
    QHash<NodeId, QPointF> positions_;
    QList<LayoutComment> comments_;
    QList<LayoutProbe> probes_;
};

} // namespace kg
