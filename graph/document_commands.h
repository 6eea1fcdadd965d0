// Undoable commands on a GraphDocument. Thread: control thread.
// Each command captures what it needs to undo itself exactly (ids, links, values,
// list positions), so undo/redo restores the same ids, wires, order of probes and
// comments. A command refers to its document: the document clears its stack before
// it goes. No command merges with another: a step of several edits is a gesture
// (GraphDocument::beginGesture), made by construction.
#pragma once

#include "graph_document.h"

#include <QUndoCommand>

#include <optional>

namespace kg {

class AddNodeCommand : public QUndoCommand {
public:
    AddNodeCommand(GraphDocument& doc, NodeRecord record);
    void redo() override;
    void undo() override;

private:
    GraphDocument& doc_;
    NodeRecord record_;
};

// Removes a node with its links, its position and its probes, in one step; undo
// puts all of them back (probes at their places in the list). A member of a
// subnetwork leaves it in the same step; its last member takes the subnetwork along.
class RemoveNodeCommand : public QUndoCommand {
public:
    RemoveNodeCommand(GraphDocument& doc, NodeId id);
    void redo() override;
    void undo() override;

private:
    GraphDocument& doc_;
    NodeRecord record_;
    QList<std::pair<int, Link>> links_;        // (index in the list, link), ascending
    std::optional<QPointF> position_;
    QList<std::pair<int, ProbeRef>> probes_;   // (index in the list, probe), ascending
    std::optional<std::pair<int, LayoutSubnetwork>> subnet_;   // (index in the list, as it was)
};

// Swaps a node's record for one of another type (same id), keeping its links and
// the probes the new type can carry, in one step: to the document it reads as the
// node removed (links, probes, node) and added again (node, position, links, kept
// probes), each link and probe back at its place in the list. Undo is the same swap
// back, with every old probe. The caller checked that the new type takes every link.
class ReplaceNodeCommand : public QUndoCommand {
public:
    ReplaceNodeCommand(GraphDocument& doc, NodeRecord replacement);
    void redo() override { install(new_, newProbes_); }
    void undo() override { install(old_, oldProbes_); }

private:
    // Takes the node (its links and probes) out, puts `record` in its place, then
    // the position, the links and `probes`, each at its index.
    void install(const NodeRecord& record, const QList<std::pair<int, ProbeRef>>& probes);

    GraphDocument& doc_;
    NodeRecord old_;
    NodeRecord new_;
    QList<std::pair<int, Link>> links_;                  // (index in links(), link), ascending
    std::optional<QPointF> position_;
    QList<std::pair<int, ProbeRef>> oldProbes_;          // (index in probes(), probe), ascending
    QList<std::pair<int, ProbeRef>> newProbes_;          // the kept ones, at their indices after redo
};

// Adds nodes (ids free in the document), their positions and links among them in
// one step ("Paste N nodes"); undo removes all of them. The caller checked the links.
class PasteNodesCommand : public QUndoCommand {
public:
    PasteNodesCommand(GraphDocument& doc, QList<NodeRecord> nodes, QList<Link> links, QHash<NodeId, QPointF> positions);
    void redo() override;
    void undo() override;

private:
    GraphDocument& doc_;
    QList<NodeRecord> nodes_;
    QList<Link> links_;
    QHash<NodeId, QPointF> positions_;
};

class ConnectCommand : public QUndoCommand {
public:
    ConnectCommand(GraphDocument& doc, Link link);
    void redo() override { doc_.applyInsertLink(link_); }
    void undo() override { doc_.applyRemoveLink(link_); }

private:
    GraphDocument& doc_;
    Link link_;
};

class DisconnectCommand : public QUndoCommand {
public:
    DisconnectCommand(GraphDocument& doc, Link link);
    void redo() override { doc_.applyRemoveLink(link_); }
    void undo() override { doc_.applyInsertLink(link_, index_); }   // back where it was

private:
    GraphDocument& doc_;
    Link link_;
    int index_ = -1;
};

// Successive edits of the same parameter merge into one undo step (a slider drag).
class SetParamCommand : public QUndoCommand {
public:
    SetParamCommand(GraphDocument& doc, NodeId id, QString param, QVariant newValue);
    void redo() override { doc_.applySetParam(id_, param_, new_); }
    void undo() override { doc_.applySetParam(id_, param_, old_); }

private:
    GraphDocument& doc_;
    NodeId id_;
    QString param_;
    QVariant old_;   // invalid QVariant = was at its default
    QVariant new_;
};

class RenameNodeCommand : public QUndoCommand {
public:
    RenameNodeCommand(GraphDocument& doc, NodeId id, QString name);
    void redo() override { doc_.applyRename(id_, new_); }
    void undo() override { doc_.applyRename(id_, old_); }

private:
    GraphDocument& doc_;
    NodeId id_;
    QString old_;
    QString new_;
};

class SetBypassCommand : public QUndoCommand {
public:
    SetBypassCommand(GraphDocument& doc, NodeId id, bool bypassed);
    void redo() override { doc_.applySetBypassed(id_, bypassed_); }
    void undo() override { doc_.applySetBypassed(id_, !bypassed_); }

private:
    GraphDocument& doc_;
    NodeId id_;
    bool bypassed_;
};

class SetRateCommand : public QUndoCommand {
public:
    SetRateCommand(GraphDocument& doc, double hz);
    void redo() override { doc_.applySetRate(new_); }
    void undo() override { doc_.applySetRate(old_); }

private:
    GraphDocument& doc_;
    double old_, new_;   // 0: none given
};

class SetSportCommand : public QUndoCommand {
public:
    SetSportCommand(GraphDocument& doc, QString sport);
    void redo() override { doc_.applySetSport(new_); }
    void undo() override { doc_.applySetSport(old_); }

private:
    GraphDocument& doc_;
    QString old_, new_;   // empty: none declared
};

// New positions for a set of nodes (one drag, committed on release).
class MoveNodesCommand : public QUndoCommand {
public:
    MoveNodesCommand(GraphDocument& doc, QHash<NodeId, QPointF> positions);   // nodes must exist
    void redo() override;
    void undo() override;

private:
    GraphDocument& doc_;
    QHash<NodeId, std::optional<QPointF>> old_;   // nullopt: had no position
    QHash<NodeId, QPointF> new_;
};

class AddCommentCommand : public QUndoCommand {
public:
    AddCommentCommand(GraphDocument& doc, LayoutComment comment);   // appended last
    void redo() override { doc_.applyInsertComment(index_, comment_); }
    void undo() override { doc_.applyRemoveComment(index_); }

private:
    GraphDocument& doc_;
    int index_;
    LayoutComment comment_;
};

// Successive edits of the same comment merge into one undo step (a resize drag).
class SetCommentCommand : public QUndoCommand {
public:
    SetCommentCommand(GraphDocument& doc, int index, LayoutComment comment);   // index must be valid
    void redo() override { doc_.applySetComment(index_, new_); }
    void undo() override { doc_.applySetComment(index_, old_); }

private:
    GraphDocument& doc_;
    int index_;
    LayoutComment old_;
    LayoutComment new_;
};

class RemoveCommentCommand : public QUndoCommand {
public:
    RemoveCommentCommand(GraphDocument& doc, int index);   // index must be valid
    void redo() override { doc_.applyRemoveComment(index_); }
    void undo() override { doc_.applyInsertComment(index_, comment_); }

private:
    GraphDocument& doc_;
    int index_;
    LayoutComment comment_;
};

class AddProbeCommand : public QUndoCommand {
public:
    AddProbeCommand(GraphDocument& doc, ProbeRef probe);   // not probed yet; appended last
    void redo() override { doc_.applyInsertProbe(probe_); }
    void undo() override { doc_.applyRemoveProbe(probe_); }

private:
    GraphDocument& doc_;
    ProbeRef probe_;
};

class RemoveProbeCommand : public QUndoCommand {
public:
    RemoveProbeCommand(GraphDocument& doc, ProbeRef probe);   // must be probed
    void redo() override { doc_.applyRemoveProbe(probe_); }
    void undo() override { doc_.applyInsertProbe(probe_, index_); }

private:
    GraphDocument& doc_;
    ProbeRef probe_;
    int index_;
};

} // namespace kg
