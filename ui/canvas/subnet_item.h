// A collapsed subnetwork on the canvas (GraphDocument::subnetworks()): one node box
// standing for its members at the root of the graph. Its ports are the subnetwork's
// crossing sources (graph/subnetwork_ports.h), each labelled "node.port"; the scene
// draws the crossing wires to them. Drawn as a node box with a second box behind it
// (a stack: "there are nodes in here") and the member count under the name.
//
// It shows; it never edits. A drag moves it visually and the scene turns the end of
// the drag into one moveSubnetwork command; double-click or I enters it (GraphView).
// Its ports take no wire drags: wiring is done inside, on the members.
//
// Thread: GUI thread. Owned by its GraphScene.
#pragma once

#include "node_geometry.h"

#include "graph/subnetwork_ports.h"

#include <QGraphicsItem>

namespace kg::ui {

class SubnetItem : public QGraphicsItem {
public:
    enum { Type = UserType + 5 };
    // geometry: from layout(), its rows in the order of ports.inputs / ports.outputs.
    SubnetItem(int id, QString name, int memberCount, SubnetworkPorts ports, NodeGeometry geometry);

    int type() const override { return Type; }
    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    int id() const { return id_; }
    QString name() const { return name_; }
    const NodeGeometry& geometry() const { return geometry_; }
    const SubnetworkPorts& ports() const { return ports_; }
    // Scene position of the input fed by `source` (an outside output), or of the
    // output that carries `source` (a member's output); the centre when it has none.
    QPointF inputScenePos(const ProbeRef& source) const;
    QPointF outputScenePos(const ProbeRef& source) const;

    // Builds the box: title `name`, subtitle "subnetwork · N nodes", a row per port.
    static NodeGeometry layout(const QString& name, int memberCount, const QList<PortDecl>& inputs,
                               const QList<PortDecl>& outputs);

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    int id_;
    QString name_;
    int members_;
    SubnetworkPorts ports_;
    NodeGeometry geometry_;
};

} // namespace kg::ui
