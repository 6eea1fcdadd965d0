// A comment box (backdrop) on the canvas: a translucent rectangle with a text, behind
// the nodes. Dragging its title bar moves it and every node inside it; dragging its
// bottom-right corner resizes it. The end of a drag is one undoable document step
// (GraphScene::commitCommentDrag: the box and the nodes it carried in one macro).
//
// Thread: GUI thread. Owned by its GraphScene; `index` is its place in
// GraphDocument::comments(), kept in step by the scene.
#pragma once

#include "graph/editor_layout.h"
#include "graph/node.h"

#include <QGraphicsItem>
#include <QHash>

namespace kg::ui {

class GraphScene;

class CommentItem : public QGraphicsItem {
public:
    enum { Type = UserType + 3 };
    CommentItem(int index, const LayoutComment& comment);

    int type() const override { return Type; }
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    int index() const { return index_; }
    void setIndex(int index) { index_ = index; }
    void setComment(const LayoutComment& comment);
    // The box as drawn now, scene coordinates (differs from the document mid-drag).
    QRectF sceneRectNow() const;
    QString text() const { return comment_.text; }

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;

private:
    GraphScene* graphScene() const;

    int index_;
    LayoutComment comment_;
    QSizeF size_;
    enum class Drag { None, Move, Resize } drag_ = Drag::None;
    QPointF pressScene_;
    QRectF pressRect_;
    QHash<NodeId, QPointF> carried_;   // scene position at press of each node inside
};

} // namespace kg::ui
