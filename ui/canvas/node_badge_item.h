// The text of a node's problem or error, drawn under its box above every wire and
// node (a first session found it tiny and hidden under neighbouring nodes): one line,
// elided to the node's width so it does not cover the node below (nodes stacked 20
// scene units apart, as the examples' trackers are), on a dark rounded background, in
// the label font one size up. The whole text is in the node's tooltip, the inspector
// and the Problems panel. It takes no mouse buttons and no hover, so clicks reach
// whatever is under it.
//
// Ownership: a top-level scene item (z above nodes and wires) owned by its NodeItem,
// which places it and deletes it; it is a QGraphicsObject so the node can hold it by
// QPointer (a scene torn down first deletes it). Thread: GUI thread.
#pragma once

#include <QColor>
#include <QGraphicsObject>

namespace kg::ui {

class NodeBadgeItem : public QGraphicsObject {
    Q_OBJECT
public:
    static constexpr double kZ = 40.0;   // nodes 1, wires 0, a dragged wire 50, messages 100

    NodeBadgeItem();
    // Elided to `width` (scene units); empty text hides the badge. text() is whole.
    void setText(const QString& text, QColor colour, double width);
    QString text() const { return text_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static QFont font();

private:
    QString text_;
    QString shown_;   // text_ elided to the width
    QColor colour_;
    QRectF rect_;   // of the text, item coordinates
};

} // namespace kg::ui
