// The box of one document node on the canvas: header in its category's colour,
// the name, the type, typed ports, and what the running graph says of it (problem
// badge and text, compile errors on the node or a port, bypass, cook time).
//
// A NodeItem shows; it never edits. Its position follows the document (GraphScene
// sets it from nodeMoved); a drag moves it visually and the scene turns the drag's
// end into one GraphDocument::moveNodes command. Pressing a port starts a wire drag
// in the scene instead of a move.
//
// Thread: GUI thread. Owned by its GraphScene.
#pragma once

#include "node_badge_item.h"
#include "node_geometry.h"

#include "graph/node.h"

#include <QColor>
#include <QGraphicsItem>
#include <QHash>
#include <QPointer>
#include <QSet>

namespace kg::ui {

class GraphScene;

enum class PortSide { Input, Output };

struct PortRef {
    NodeId node = kInvalidNode;
    PortSide side = PortSide::Output;
    QString port;
    bool valid() const { return node != kInvalidNode; }
};

class NodeItem : public QGraphicsItem {
public:
    enum { Type = UserType + 1 };
    NodeItem(NodeId id, NodeGeometry geometry, QString title, QString subtitle, QColor header);
    ~NodeItem() override;   // deletes its badge (node_badge_item.h)

    int type() const override { return Type; }
    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    NodeId id() const { return id_; }
    const NodeGeometry& geometry() const { return geometry_; }
    void setGeometry(NodeGeometry geometry, QString title);

    // Scene position of a port's circle; the node's centre when there is no such port.
    QPointF portScenePos(PortSide side, const QString& port) const;
    int portIndex(PortSide side, const QString& port) const;
    // The port under a scene position (within grabbing distance), or an invalid ref.
    PortRef portAt(const QPointF& scenePos) const;

    // What the running graph says. Each repaints only when it changes.
    void setBypassed(bool bypassed);
    void setUnknownType(const QString& warning);   // empty: the type is registered
    void setProblem(const QString& problem);        // run-time problem(); empty: none
    void setCompileError(const QString& message, const QSet<QString>& ports);
    void setCookNs(std::uint32_t ns, bool show);
    void setProbedOutputs(const QSet<QString>& ports);

    bool bypassed() const { return bypassed_; }
    QString problem() const { return problem_; }
    QString compileError() const { return compileError_; }
    QString unknownTypeWarning() const { return unknownType_; }
    // The text under the box: compile error, then problem, then the unknown-type warning.
    QString badgeText() const;
    // The item that draws it above every node and wire (null until there is text).
    const NodeBadgeItem* badge() const { return badge_.data(); }
    // Port hit areas reach this far outside the box (scene units): a port is a
    // comfortable target, its circle and its label row.
    static constexpr double kPortGrab = 12.0;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;
    void hoverMoveEvent(QGraphicsSceneHoverEvent* event) override;
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;

private:
    GraphScene* graphScene() const;
    void relayoutBadge();   // the badge's text and place
    QString portToolTip(const PortRow& row, PortSide side) const;

    NodeId id_;
    NodeGeometry geometry_;
    QString title_, subtitle_;
    QColor header_;
    bool bypassed_ = false;
    QString unknownType_, problem_, compileError_;
    QSet<QString> errorPorts_, probed_;
    std::uint32_t cookNs_ = 0;
    bool showCook_ = false;
    QPointer<NodeBadgeItem> badge_;   // a top-level scene item this node places (see badge())
    bool wireDrag_ = false;
    bool shiftPress_ = false;   // the press added this node to the selection (Shift)
};

} // namespace kg::ui
