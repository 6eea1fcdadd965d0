// A link on the canvas: a horizontal-tangent cubic from an output port to an input
// port, in the colour of the value type it carries. Also used, with no link, for the
// wire that follows the mouse while the user drags a connection. A probed wire (its
// source port is in the document's probe list) carries a dashed halo along its
// first stretch and a probe dot at its source end.
//
// Thread: GUI thread. Owned by its GraphScene.
#pragma once

#include "graph/graph_document.h"

#include <QGraphicsPathItem>

namespace kg::ui {

class WireItem : public QGraphicsPathItem {
public:
    enum { Type = UserType + 2 };
    explicit WireItem(const Link& link, const QColor& color);

    int type() const override { return Type; }
    const Link& link() const { return link_; }
    bool isProbed() const { return probed_; }
    void setProbed(bool on);
    void setEnds(const QPointF& from, const QPointF& to);
    QPainterPath shape() const override;   // a band around the curve, easy to click
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static QPainterPath curve(const QPointF& from, const QPointF& to);

private:
    Link link_;
    QColor color_;
    bool probed_ = false;
};

} // namespace kg::ui
