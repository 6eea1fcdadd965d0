#include "graph_view.h"

#include "comment_item.h"
#include "node_geometry.h"
#include "subnet_item.h"
#include "wire_item.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QFontInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMimeData>
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace kg::ui {
namespace {

constexpr double kMinZoom = 0.08;
constexpr double kMaxZoom = 3.0;
constexpr double kReadableLabelPx = 9.0;   // port labels on screen at readableZoom()

} // namespace

GraphView::GraphView(GraphScene* scene, QWidget* parent)
    : QGraphicsView(scene, parent), scene_(scene), palette_(new NodePalette(scene->document().registry(), this))
{
    setRenderHint(QPainter::Antialiasing, true);
    setRenderHint(QPainter::TextAntialiasing, true);
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setDragMode(QGraphicsView::RubberBandDrag);
    setRubberBandSelectionMode(Qt::IntersectsItemShape);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setFocusPolicy(Qt::StrongFocus);
    setAcceptDrops(true);
    setObjectName(QStringLiteral("graphView"));

    delete_ = makeAction(tr("Delete"), QKeySequence::Delete, &GraphView::actDelete);
    bypass_ = makeAction(tr("Bypass"), QKeySequence(Qt::Key_B), &GraphView::actBypass);
    rename_ = makeAction(tr("Rename…"), QKeySequence(Qt::Key_F2), &GraphView::actRename);
    copy_ = makeAction(tr("Copy"), QKeySequence::Copy, &GraphView::actCopy);
    cut_ = makeAction(tr("Cut"), QKeySequence::Cut, &GraphView::actCut);
    paste_ = makeAction(tr("Paste"), QKeySequence::Paste, &GraphView::actPaste);
    duplicate_ = makeAction(tr("Duplicate"), QKeySequence(Qt::CTRL | Qt::Key_D), &GraphView::actDuplicate);
    frameAll_ = makeAction(tr("Frame All"), QKeySequence(Qt::Key_Home), &GraphView::frameAll);
    frameSelected_ = makeAction(tr("Frame Selected"), QKeySequence(Qt::Key_F), &GraphView::frameSelected);
    comment_ = makeAction(tr("Add Comment Box"), QKeySequence(Qt::SHIFT | Qt::Key_C), &GraphView::actComment);
    setupSubnetworks();

    QObject::connect(palette_, &NodePalette::typeChosen, this, [this](const QString& type) {
        if (pendingPort_.valid())
            scene_->addNodeConnected(type, pendingScenePos_, pendingPort_);
        else
            scene_->addNodeAt(type, pendingScenePos_);
        pendingPort_ = {};
        setFocus();
    });
    QObject::connect(palette_, &NodePalette::dismissed, this, [this] { pendingPort_ = {}; });
    QObject::connect(scene_, &GraphScene::wireDroppedOnEmpty, this, [this](const PortRef& from, const QPointF& pos) {
        openPalette(mapFromScene(pos), from);
    });
    QObject::connect(scene_, &GraphScene::commentEditRequested, this, [this](int index) {
        CommentItem* c = scene_->commentItem(index);
        if (!c)
            return;
        bool ok = false;
        const QString text = QInputDialog::getMultiLineText(this, tr("Comment"), tr("Text:"), c->text(), &ok);
        if (ok) {
            LayoutComment lc = scene_->document().comments().value(index);
            lc.text = text;
            scene_->document().setComment(index, lc);
        }
    });
}

QAction* GraphView::makeAction(const QString& text, const QKeySequence& key, void (GraphView::*slot)())
{
    auto* a = new QAction(text, this);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    QObject::connect(a, &QAction::triggered, this, slot);
    addAction(a);
    return a;
}

QPoint GraphView::cursorViewportPos() const
{
    const QPoint p = viewport()->mapFromGlobal(QCursor::pos());
    return viewport()->rect().contains(p) ? p : viewport()->rect().center();
}

void GraphView::openPalette(const QPoint& viewportPos, const PortRef& pending)
{
    pendingPort_ = pending;
    pendingScenePos_ = mapToScene(viewportPos);
    PortFilter filter;
    if (pending.valid()) {
        filter.typeName = scene_->portTypeName(pending);
        filter.wantInput = pending.side == PortSide::Output;
    }
    palette_->popup(viewport()->mapToGlobal(viewportPos), filter);
}

double GraphView::zoom() const { return transform().m11(); }

double GraphView::readableZoom()
{
    const int px = QFontInfo(NodeGeometry::labelFont()).pixelSize();
    return std::clamp(kReadableLabelPx / double(px > 0 ? px : 11), kMinZoom, 1.25);
}

void GraphView::zoomBy(double factor, const QPoint& viewportAnchor)
{
    const double target = std::clamp(zoom() * factor, kMinZoom, kMaxZoom);
    factor = target / zoom();
    const QPointF before = mapToScene(viewportAnchor);
    scale(factor, factor);
    const QPointF after = mapToScene(viewportAnchor);
    const QPointF d = after - before;
    translate(d.x(), d.y());
    // Scroll bars hold the view position: keep the scene point under the cursor.
    const QPointF delta = mapFromScene(before) - QPointF(viewportAnchor);
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + int(std::lround(delta.x())));
    verticalScrollBar()->setValue(verticalScrollBar()->value() + int(std::lround(delta.y())));
}

void GraphView::fitRect(const QRectF& rect)
{
    if (rect.isNull())
        return;
    const QRectF r = rect.adjusted(-40, -40, 40, 40);
    fitInView(r, Qt::KeepAspectRatio);
    const double readable = readableZoom();
    if (zoom() > 1.25) {
        const double f = 1.25 / zoom();
        scale(f, f);
    } else if (zoom() < readable) {
        // Too big to fit at a readable size: readable, from its top left (a pipeline
        // reads from its sources on the left); the rest is a scroll away.
        const double f = readable / zoom();
        scale(f, f);
        const QSizeF visible(viewport()->width() / zoom(), viewport()->height() / zoom());
        centerOn(QPointF(r.left() + std::min(r.width(), visible.width()) / 2.0,
                         r.top() + std::min(r.height(), visible.height()) / 2.0));
        return;
    }
    centerOn(r.center());
}

void GraphView::frameAll()
{
    QRectF r;
    for (QGraphicsItem* it : scene_->items())
        if (it->isVisible() && (it->type() == NodeItem::Type || it->type() == CommentItem::Type || it->type() == SubnetItem::Type))
            r = r.united(it->sceneBoundingRect());
    fitRect(r);
}

void GraphView::frameSelected()
{
    const QRectF r = scene_->nodesRect(scene_->selectedNodes());
    if (r.isNull())
        frameAll();
    else
        fitRect(r);
}

// ---- actions ---------------------------------------------------------------------------

void GraphView::actDelete() { scene_->deleteSelection(); }
void GraphView::actBypass() { scene_->toggleBypassSelection(); }
void GraphView::actCopy() { copySelection(); }
void GraphView::actCut() { cutSelection(); }
void GraphView::actPaste() { paste(); }
void GraphView::actDuplicate() { duplicateSelection(); }

void GraphView::actRename()
{
    const QList<NodeId> sel = scene_->selectedNodes();
    if (sel.size() == 1)
        beginRename(sel.first());
}

void GraphView::actComment()
{
    scene_->addCommentAroundSelection(tr("Comment"), mapToScene(cursorViewportPos()));
}

void GraphView::beginRename(NodeId id)
{
    NodeItem* item = scene_->nodeItem(id);
    const NodeRecord* r = scene_->document().node(id);
    if (!item || !r)
        return;
    if (!renameEditor_) {
        renameEditor_ = new QLineEdit(viewport());
        renameEditor_->setObjectName(QStringLiteral("renameEditor"));
        QObject::connect(renameEditor_, &QLineEdit::returnPressed, this, &GraphView::commitRename);
        renameEditor_->installEventFilter(this);
    }
    renaming_ = id;
    const QRect header = mapFromScene(item->mapToScene(item->geometry().headerRect())).boundingRect();
    renameEditor_->setGeometry(header.adjusted(2, 2, -2, -2));
    renameEditor_->setText(r->name);
    renameEditor_->selectAll();
    renameEditor_->show();
    renameEditor_->setFocus();
}

void GraphView::commitRename()
{
    if (!renameEditor_ || renaming_ == kInvalidNode)
        return;
    const NodeId id = renaming_;
    renaming_ = kInvalidNode;
    const QString name = renameEditor_->text().trimmed();
    renameEditor_->hide();
    setFocus();
    const NodeRecord* r = scene_->document().node(id);
    if (!r || name == r->name)
        return;
    QString why;
    if (!scene_->document().renameNode(id, name, &why))
        if (NodeItem* item = scene_->nodeItem(id))
            scene_->showMessage(why, item->scenePos());
}

// ---- events ------------------------------------------------------------------------------

bool GraphView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == renameEditor_ && event->type() == QEvent::KeyPress
        && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        renaming_ = kInvalidNode;
        renameEditor_->hide();
        setFocus();
        return true;
    }
    if (watched == renameEditor_ && event->type() == QEvent::FocusOut && renaming_ != kInvalidNode)
        commitRename();
    return QGraphicsView::eventFilter(watched, event);
}

bool GraphView::event(QEvent* event)
{
    if (event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_Tab && key->modifiers() == Qt::NoModifier) {
            openPalette(cursorViewportPos());
            return true;
        }
    }
    return QGraphicsView::event(event);
}

void GraphView::keyPressEvent(QKeyEvent* event)
{
    // The same keys as the actions' shortcuts, for when the key reaches the view
    // without passing through the shortcut map (events sent straight to the widget).
    const QKeyCombination k = event->keyCombination();
    if (k == QKeyCombination(Qt::Key_Space) && !event->isAutoRepeat()) {
        spaceHeld_ = true;
        return;
    }
    if (event->isAutoRepeat() && k == QKeyCombination(Qt::Key_Space))
        return;
    for (QAction* a : {delete_, bypass_, rename_, copy_, cut_, paste_, duplicate_, frameAll_, frameSelected_, comment_,
                       collapse_, explode_, enter_, leave_})
        if (a->shortcut() == QKeySequence(k) || (a == delete_ && k == QKeyCombination(Qt::Key_Backspace))) {
            a->trigger();
            return;
        }
    QGraphicsView::keyPressEvent(event);
}

void GraphView::keyReleaseEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        spaceHeld_ = false;
        return;
    }
    QGraphicsView::keyReleaseEvent(event);
}

void GraphView::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0)
        zoomBy(std::pow(1.15, steps), event->position().toPoint());
    event->accept();
}

void GraphView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && spaceHeld_)) {
        panning_ = true;
        panLast_ = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    if (renameEditor_ && renameEditor_->isVisible())
        commitRename();
    QGraphicsView::mousePressEvent(event);
}

void GraphView::mouseMoveEvent(QMouseEvent* event)
{
    if (panning_) {
        const QPoint p = event->position().toPoint();
        const QPoint d = p - panLast_;
        panLast_ = p;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void GraphView::mouseReleaseEvent(QMouseEvent* event)
{
    if (panning_ && (event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton)) {
        panning_ = false;
        viewport()->unsetCursor();
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void GraphView::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (QGraphicsItem* it = itemAt(event->position().toPoint()); it && it->type() == SubnetItem::Type) {
        enterSubnetwork(static_cast<SubnetItem*>(it)->id());
        return;
    }
    if (QGraphicsItem* it = itemAt(event->position().toPoint()); it && it->type() == NodeItem::Type) {
        auto* node = static_cast<NodeItem*>(it);
        const QPointF local = node->mapFromScene(mapToScene(event->position().toPoint()));
        if (node->geometry().headerRect().contains(local)) {
            beginRename(node->id());
            return;
        }
        emit nodeDoubleClicked(node->id());
        return;
    }
    QGraphicsView::mouseDoubleClickEvent(event);
}

void GraphView::contextMenuEvent(QContextMenuEvent* event)
{
    GraphDocument& doc = scene_->document();
    QGraphicsItem* it = itemAt(event->pos());
    QMenu menu(this);
    if (it && it->type() == SubnetItem::Type) {
        addSubnetMenu(menu, static_cast<SubnetItem*>(it)->id());
    } else if (it && it->type() == NodeItem::Type) {
        auto* node = static_cast<NodeItem*>(it);
        if (!node->isSelected())
            scene_->selectNodes({node->id()});
        const NodeId id = node->id();
        menu.addAction(rename_);
        menu.addAction(bypass_);
        QMenu* probes = menu.addMenu(tr("Probe Output"));
        for (const PortRow& row : node->geometry().outputs) {
            QAction* a = probes->addAction(row.name);
            a->setCheckable(true);
            a->setChecked(doc.hasProbe(id, row.name));
            QObject::connect(a, &QAction::toggled, this, [&doc, id, port = row.name](bool on) {
                if (on)
                    doc.addProbe(id, port);
                else
                    doc.removeProbe(id, port);
            });
        }
        probes->setEnabled(!node->geometry().outputs.isEmpty());
        QMenu* scopes = menu.addMenu(tr("Show in Scope"));
        for (const PortRow& row : node->geometry().outputs)
            QObject::connect(scopes->addAction(row.name), &QAction::triggered, this,
                             [this, id, port = row.name] { emit showInScopeRequested(id, port); });
        scopes->setEnabled(!node->geometry().outputs.isEmpty());
        addReplaceMenu(menu, id);
        const QString type = doc.node(id)->type;
        if (type == QLatin1String("source.take") || type == QLatin1String("source.tracker") || type == QLatin1String("body.performer"))
            QObject::connect(menu.addAction(tr("Calibrate Performer…")), &QAction::triggered, this,
                             [this, id] { emit calibrateRequested(id); });
        menu.addSeparator();
        menu.addAction(collapse_);
        menu.addAction(copy_);
        menu.addAction(duplicate_);
        menu.addAction(delete_);
    } else if (it && it->type() == WireItem::Type) {
        const Link link = static_cast<WireItem*>(it)->link();
        QAction* probe = menu.addAction(tr("Probe %1").arg(doc.describePort(link.fromNode, link.fromPort)));
        probe->setCheckable(true);
        probe->setChecked(doc.hasProbe(link.fromNode, link.fromPort));
        QObject::connect(probe, &QAction::toggled, this, [&doc, link](bool on) {
            if (on)
                doc.addProbe(link.fromNode, link.fromPort);
            else
                doc.removeProbe(link.fromNode, link.fromPort);
        });
        QObject::connect(menu.addAction(tr("Show in Scope")), &QAction::triggered, this,
                         [this, link] { emit showInScopeRequested(link.fromNode, link.fromPort); });
        QAction* del = menu.addAction(tr("Delete Wire"));
        QObject::connect(del, &QAction::triggered, this, [&doc, link] { doc.disconnectPorts(link); });
    } else {
        QAction* add = menu.addAction(tr("Add Node…  (Tab)"));
        const QPoint pos = event->pos();
        QObject::connect(add, &QAction::triggered, this, [this, pos] { openPalette(pos); });
        menu.addAction(paste_);
        menu.addAction(comment_);
        menu.addAction(collapse_);
        if (scene_->currentSubnetwork() != 0)
            menu.addAction(leave_);
        menu.addSeparator();
        menu.addAction(frameAll_);
    }
    menu.exec(event->globalPos());
}

void GraphView::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasFormat(QLatin1String(kNodeTypeMimeType)))
        event->acceptProposedAction();
    else
        QGraphicsView::dragEnterEvent(event);
}

void GraphView::dragMoveEvent(QDragMoveEvent* event)
{
    if (event->mimeData()->hasFormat(QLatin1String(kNodeTypeMimeType)))
        event->acceptProposedAction();
    else
        QGraphicsView::dragMoveEvent(event);
}

void GraphView::dropEvent(QDropEvent* event)
{
    if (event->mimeData()->hasFormat(QLatin1String(kNodeTypeMimeType))) {
        const QString type = QString::fromUtf8(event->mimeData()->data(QLatin1String(kNodeTypeMimeType)));
        scene_->addNodeAt(type, mapToScene(event->position().toPoint()));
        event->acceptProposedAction();
        setFocus();
        return;
    }
    QGraphicsView::dropEvent(event);
}

} // namespace kg::ui
