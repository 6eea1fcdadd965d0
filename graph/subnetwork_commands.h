// Undoable edits of a document's subnetworks (editor_layout.h: LayoutSubnetwork).
// Each is one step on the document's undo stack; nothing is pushed when the edit is
// refused or changes nothing. Subnetworks are layout: no edit here fires changed(),
// so the plan is never recompiled for them. Removing a node (RemoveNodeCommand)
// takes it out of its subnetwork in the same step, and a subnetwork left empty goes
// with it. Thread: control thread, as the document.
#pragma once

#include "graph_document.h"

#include <QUndoCommand>

namespace kg {

// "Collapse into Subnetwork": makes a subnetwork of `nodes` (any order, duplicates
// ignored) with its collapsed node's top-left at `position`. Returns its id, or 0
// with *error when `nodes` is empty, names a node the document does not have, or
// one already in a subnetwork (nesting is not supported).
int collapseIntoSubnetwork(GraphDocument& doc, const QList<NodeId>& nodes, const QString& name,
                           const QPointF& position, QString* error = nullptr);
// "Explode": the subnetwork goes, its members stay where they are. False for an unknown id.
bool explodeSubnetwork(GraphDocument& doc, int id);
// False for an unknown id, an empty name, or the name it has.
bool renameSubnetwork(GraphDocument& doc, int id, const QString& name);
// Moves the collapsed node. Consecutive moves of the same subnetwork merge (a drag).
bool moveSubnetwork(GraphDocument& doc, int id, const QPointF& position);
// Adds nodes in no subnetwork to subnetwork `id` (a node made while the user is
// inside it). False (nothing pushed) for an unknown id, an unknown node or one
// already in a subnetwork, or nothing to add.
bool addToSubnetwork(GraphDocument& doc, int id, const QList<NodeId>& nodes);

// The commands the functions above push; undo restores the list exactly (same ids,
// same places in subnetworks()).
class InsertSubnetworkCommand : public QUndoCommand {
public:
    InsertSubnetworkCommand(GraphDocument& doc, LayoutSubnetwork subnet);   // appended last
    void redo() override { doc_.applyInsertSubnetwork(subnet_); }
    void undo() override { doc_.applyRemoveSubnetwork(subnet_.id); }

private:
    GraphDocument& doc_;
    LayoutSubnetwork subnet_;
};

class RemoveSubnetworkCommand : public QUndoCommand {
public:
    RemoveSubnetworkCommand(GraphDocument& doc, int id);   // id must exist
    void redo() override { doc_.applyRemoveSubnetwork(subnet_.id); }
    void undo() override { doc_.applyInsertSubnetwork(subnet_, index_); }

private:
    GraphDocument& doc_;
    LayoutSubnetwork subnet_;
    int index_ = -1;
};

// A new name, position or member list (a drag of it is committed once, on release;
// nothing merges: GraphDocument gestures make the steps).
class SetSubnetworkCommand : public QUndoCommand {
public:
    SetSubnetworkCommand(GraphDocument& doc, LayoutSubnetwork subnet, bool isMove);   // its id must exist
    void redo() override { doc_.applySetSubnetwork(new_); }
    void undo() override { doc_.applySetSubnetwork(old_); }

private:
    GraphDocument& doc_;
    LayoutSubnetwork old_;
    LayoutSubnetwork new_;
    bool move_;
};

} // namespace kg
