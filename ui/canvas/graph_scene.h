// The canvas's scene: a view of one GraphDocument, as QtNodes' scene is a view of
// its graph model. It listens to the document's signals (nodes, links, renames,
// bypass, positions, comments, probes) and keeps one item per thing; every user
// action it offers is a GraphDocument command on the document's undo stack, so the
// scene holds no state the document does not (except where a node without a saved
// position is drawn, and what the running graph says of each node).
//
// It never touches a plan: the running graph reaches it only as a NodeStatusSnapshot
// (setStatus) and compile errors (setCompileErrors), both values.
//
// Thread: GUI thread. The document must outlive the scene.
#pragma once

#include "node_item.h"

#include "graph/compile_steps.h"
#include "graph/graph_document.h"
#include "graph/node_status.h"

#include <QGraphicsScene>
#include <QHash>
#include <QPointer>
#include <QTimer>

#include <map>
#include <memory>

namespace kg::ui {

class WireItem;
class CommentItem;
class SubnetItem;

class GraphScene : public QGraphicsScene {
    Q_OBJECT
public:
    explicit GraphScene(GraphDocument& doc, QObject* parent = nullptr);
    ~GraphScene() override;

    GraphDocument& document() { return doc_; }
    NodeItem* nodeItem(NodeId id) const;
    WireItem* wireItem(const Link& link) const;
    CommentItem* commentItem(int index) const;
    int wireCount() const { return int(wires_.size()); }

    // ---- selection ------------------------------------------------------------------
    QList<NodeId> selectedNodes() const;   // ascending
    QList<Link> selectedLinks() const;
    QList<int> selectedComments() const;   // ascending
    void selectNodes(const QList<NodeId>& ids);   // replaces the selection
    // Bounding box of the given nodes' boxes (scene); null for none.
    QRectF nodesRect(const QList<NodeId>& ids) const;

    // ---- edits: each is one undo step, false (and a message) when refused ---------------
    // Adds a node of `type` with its box's top-left at scenePos, selected.
    NodeId addNodeAt(const QString& type, const QPointF& scenePos, QString* error = nullptr);
    // Adds a node and wires `pending` to its first port of the matching type and side.
    NodeId addNodeConnected(const QString& type, const QPointF& scenePos, const PortRef& pending);
    bool deleteSelection();
    bool toggleBypassSelection();
    // Replaces the node's type (GraphDocument::replaceNode) in one step, with the new
    // type's shipped files (ParamSpec::shippedFile) set where the value kept is empty
    // (a learned swivel gets the shipped model); the node stays selected and the swap
    // is shown at the node and logged (messageShown). False with *error when refused.
    bool replaceNode(NodeId id, const QString& type, QString* error = nullptr);
    // The folder ParamSpec::shippedFile paths are under (the examples folder). Empty
    // (default): new nodes start with their declared defaults only.
    void setShippedDataDir(const QString& dir) { shippedDataDir_ = dir; }
    // Connects an output and an input given in either order; on refusal shows the
    // LinkError message at `where` and changes nothing.
    bool connect(const PortRef& a, const PortRef& b, const QPointF& where);
    // A comment box around the selected nodes (or at `scenePos` with no selection).
    int addCommentAroundSelection(const QString& text, const QPointF& scenePos);

    // ---- wire drags (from NodeItem) ---------------------------------------------------
    void beginWireDrag(const PortRef& from, const QPointF& scenePos);
    void updateWireDrag(const QPointF& scenePos);
    void endWireDrag(const QPointF& scenePos);
    bool wireDragActive() const { return dragWire_ != nullptr; }
    // The port a drop at scenePos would connect to: the port under it, or on a node's
    // body the first port of the opposite side whose type matches `from`.
    PortRef dropTarget(const PortRef& from, const QPointF& scenePos) const;

    // ---- from items ---------------------------------------------------------------------
    void nodeItemMoved(NodeItem* item);   // keeps its wires attached
    QHash<NodeId, QPointF> nodesInside(const QRectF& sceneRect) const;
    void moveNodeItems(const QHash<NodeId, QPointF>& start, const QPointF& delta);
    void commitCommentDrag(int index, const LayoutComment& comment, const QHash<NodeId, QPointF>& nodes);

    // ---- what the running graph says ------------------------------------------------------
    void setStatus(const std::shared_ptr<const NodeStatusSnapshot>& status);
    void setCompileErrors(const QList<CompileError>& errors);
    void setShowCookTimes(bool show);
    bool showCookTimes() const { return showCook_; }

    // A short message shown at a scene position for a few seconds (a refused wire,
    // a refused rename) where the user is looking.
    void showMessage(const QString& text, const QPointF& scenePos);
    QString lastMessage() const { return lastMessage_; }
    const QGraphicsItem* messageItem() const { return message_; }   // null when none shows

    // The port type name of a port ("" when unknown).
    QString portTypeName(const PortRef& port) const;

    // ---- subnetworks (graph_scene_subnets.cpp) -------------------------------------------
    // The level shown: 0 is the root (each subnetwork one SubnetItem, its members and
    // the wires among them hidden, crossing wires drawn to its ports); otherwise a
    // subnetwork's id (its members only; a wire crossing its boundary ends in a short
    // stub labelled with the node.port outside). Comments belong to the root.
    int currentSubnetwork() const { return current_; }
    bool enterSubnetwork(int id);   // false (nothing changes) for an unknown id
    void leaveSubnetwork();         // back to the root
    SubnetItem* subnetItem(int id) const;
    QList<int> selectedSubnetworks() const;   // ascending
    // One undo step: the selected nodes become a subnetwork whose collapsed node is
    // centred where they were. Refused (0, a message) inside a subnetwork, with no node
    // or with a subnetwork selected.
    int collapseSelection(const QString& name = {});
    bool explodeSelection();   // the selected subnetworks, one undo step
    // Nodes just made (added, pasted) join the subnetwork shown, if any: call inside
    // the undo macro that made them, so making and joining are one step.
    void joinCurrentSubnetwork(const QList<NodeId>& ids);
    void subnetItemMoved(SubnetItem* item);   // keeps its wires attached

signals:
    void currentSubnetworkChanged(int id);
    // A wire dragged from `from` was dropped on empty canvas at scenePos.
    void wireDroppedOnEmpty(const kg::ui::PortRef& from, const QPointF& scenePos);
    void commentEditRequested(int index);
    void messageShown(const QString& text);

protected:
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
    void drawBackground(QPainter* painter, const QRectF& rect) override;

private:
    void build();
    void addNodeItem(NodeId id);
    void removeNodeItem(NodeId id);
    void refreshNodeItem(NodeId id);          // geometry and title from the document
    void addWire(const Link& link);
    void removeWire(const Link& link);
    void updateWiresOf(NodeId id);
    void updateWire(WireItem* wire);
    void rebuildComments();
    void refreshProbes(NodeId id);
    void placeUnpositioned();
    void commitNodeMoves();
    void applyStatus(NodeItem* item);
    // Sets each empty file parameter of the node that has a shipped file (inside the
    // caller's gesture); returns "param = value" for each set.
    QStringList applyShippedFiles(NodeId id);
    // Subnetworks (graph_scene_subnets.cpp).
    void connectSubnetworks();
    void refreshSubnetworks();   // rebuilds the SubnetItems, then applyLevel()
    void applyLevel();           // what the current level shows
    void placeWire(WireItem* wire);   // ends, visibility and boundary stub for the level
    void commitSubnetMoves();

    GraphDocument& doc_;
    std::map<NodeId, NodeItem*> nodes_;
    std::map<std::tuple<NodeId, QString, NodeId, QString>, WireItem*> wires_;
    QList<CommentItem*> comments_;
    std::map<int, SubnetItem*> subnets_;
    int current_ = 0;

    WireItem* dragWire_ = nullptr;
    PortRef dragFrom_;
    bool dragPickedUp_ = false;   // dragging an existing wire off an input
    Link pickedUp_;

    std::shared_ptr<const NodeStatusSnapshot> status_;
    QHash<NodeId, QPair<QString, QSet<QString>>> compileErrors_;
    bool showCook_ = false;

    QString shippedDataDir_;
    QGraphicsItem* message_ = nullptr;
    QTimer messageTimer_;
    QString lastMessage_;
};

} // namespace kg::ui

Q_DECLARE_METATYPE(kg::ui::PortRef)
