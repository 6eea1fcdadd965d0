#include "node_item.h"

#include "graph_scene.h"
#include "type_colors.h"

#include <QFontMetricsF>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

namespace kg::ui {
namespace {

constexpr double kBadgeGap = 4.0;
constexpr double kCookHeight = 14.0;
const QColor kBody(0x30, 0x32, 0x37);
const QColor kOutline(0x18, 0x19, 0x1b);
const QColor kSelected(0xff, 0xa5, 0x2e);
const QColor kError(0xe5, 0x48, 0x48);
const QColor kWarning(0xe8, 0xb3, 0x39);

} // namespace

NodeItem::NodeItem(NodeId id, NodeGeometry geometry, QString title, QString subtitle, QColor header)
    : id_(id), geometry_(std::move(geometry)), title_(std::move(title)), subtitle_(std::move(subtitle)), header_(header)
{
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    setAcceptHoverEvents(true);
    setZValue(1.0);
    // Most repaints of a big graph redraw unchanged boxes: keep their pixels.
    setCacheMode(DeviceCoordinateCache);
}

NodeItem::~NodeItem() { delete badge_.data(); }

void NodeItem::setGeometry(NodeGeometry geometry, QString title)
{
    prepareGeometryChange();
    geometry_ = std::move(geometry);
    title_ = std::move(title);
    relayoutBadge();
    update();
}

QRectF NodeItem::boundingRect() const
{
    return geometry_.rect().adjusted(-kPortGrab, -kCookHeight, kPortGrab, 0.0);
}

QPainterPath NodeItem::shape() const
{
    QPainterPath p;
    p.addRect(geometry_.rect().adjusted(-kPortGrab, 0, kPortGrab, 0));
    return p;
}

QString NodeItem::badgeText() const
{
    QStringList parts;
    if (!compileError_.isEmpty())
        parts << compileError_;
    if (!problem_.isEmpty())
        parts << problem_;
    if (!unknownType_.isEmpty())
        parts << unknownType_;
    return parts.join(QLatin1Char('\n'));
}

void NodeItem::relayoutBadge()
{
    const QString text = badgeText();
    if (text.isEmpty() && !badge_)
        return;
    if (!badge_ && scene()) {
        badge_ = new NodeBadgeItem;
        scene()->addItem(badge_);
    }
    if (!badge_)
        return;   // not in a scene yet: placed when it is (ItemSceneHasChanged)
    const bool error = !compileError_.isEmpty() || !problem_.isEmpty();
    badge_->setText(text, error ? kError : kWarning, std::max(geometry_.size.width(), 160.0));
    badge_->setPos(mapToScene(QPointF(0, geometry_.size.height() + kBadgeGap)));
}

void NodeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget)
{
    (void)option;
    (void)widget;
    const QRectF box = geometry_.rect();
    const double radius = NodeGeometry::kCornerRadius;
    painter->setRenderHint(QPainter::Antialiasing, true);
    if (bypassed_)
        painter->setOpacity(0.45);

    // Body and header.
    QPainterPath body;
    body.addRoundedRect(box, radius, radius);
    painter->fillPath(body, kBody);
    painter->save();
    painter->setClipPath(body);
    painter->fillRect(geometry_.headerRect(), bypassed_ ? QColor(0x55, 0x55, 0x55) : header_);
    painter->restore();
    const bool hasError = !compileError_.isEmpty() || !problem_.isEmpty();
    QPen outline(isSelected() ? kSelected : hasError ? kError : kOutline, isSelected() ? 2.0 : 1.2);
    painter->setPen(outline);
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(body);

    // Far out, text is unreadable: boxes, headers and port dots only (as Houdini
    // and Blender simplify a zoomed-out network).
    const double lod = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    if (lod < 0.35) {
        painter->setPen(Qt::NoPen);
        for (const QList<PortRow>* rows : {&geometry_.inputs, &geometry_.outputs})
            for (const PortRow& row : *rows) {
                painter->setBrush(row.typeName.isEmpty() ? QColor(0x80, 0x80, 0x80) : typeColor(row.typeName));
                painter->drawEllipse(row.centre, NodeGeometry::kPortRadius, NodeGeometry::kPortRadius);
            }
        if (hasError || !unknownType_.isEmpty()) {
            painter->setBrush(hasError ? kError : kWarning);
            painter->drawEllipse(QPointF(box.right() - 12, NodeGeometry::kHeaderHeight / 2.0), 9, 9);
        }
        return;
    }

    // Title and type.
    const QFont titleFont = NodeGeometry::titleFont();
    const QFont labelFont = NodeGeometry::labelFont();
    painter->setFont(titleFont);
    painter->setPen(Qt::white);
    const QRectF titleRect = geometry_.headerRect().adjusted(8, 0, hasError || !unknownType_.isEmpty() ? -24 : -8, 0);
    painter->drawText(titleRect, Qt::AlignVCenter | Qt::AlignLeft,
                      QFontMetricsF(titleFont).elidedText(title_, Qt::ElideRight, titleRect.width()));
    painter->setFont(labelFont);
    painter->setPen(QColor(0xa8, 0xab, 0xb3));
    painter->drawText(geometry_.subtitleRect().adjusted(8, 0, -8, 0), Qt::AlignVCenter | Qt::AlignLeft,
                      bypassed_ ? subtitle_ + QStringLiteral("  (bypassed)") : subtitle_);

    // Ports.
    const double pr = NodeGeometry::kPortRadius;
    auto drawPorts = [&](const QList<PortRow>& rows, PortSide side) {
        for (const PortRow& row : rows) {
            const QColor c = row.typeName.isEmpty() ? QColor(0x80, 0x80, 0x80) : typeColor(row.typeName);
            const bool bad = errorPorts_.contains(row.name) && side == PortSide::Input;
            painter->setPen(QPen(bad ? kError : kOutline, bad ? 2.0 : 1.0));
            painter->setBrush(c);
            painter->drawEllipse(row.centre, pr, pr);
            if (side == PortSide::Output && probed_.contains(row.name)) {
                painter->setPen(QPen(QColor(0x5f, 0xd7, 0xff), 1.5));
                painter->setBrush(Qt::NoBrush);
                painter->drawEllipse(row.centre, pr + 3, pr + 3);
            }
            painter->setPen(bad ? kError : QColor(0xdd, 0xdf, 0xe4));
            const double w = box.width() / 2.0 + 20.0;
            const QRectF text = side == PortSide::Input ? QRectF(row.centre.x() + pr + 4, row.centre.y() - 8, w, 16)
                                                        : QRectF(row.centre.x() - pr - 4 - w, row.centre.y() - 8, w, 16);
            painter->drawText(text, Qt::AlignVCenter | (side == PortSide::Input ? Qt::AlignLeft : Qt::AlignRight), row.name);
        }
    };
    painter->setFont(labelFont);
    drawPorts(geometry_.inputs, PortSide::Input);
    drawPorts(geometry_.outputs, PortSide::Output);

    // Problem / warning badge at the header's right end.
    if (hasError || !unknownType_.isEmpty()) {
        const QPointF c(box.right() - 12, NodeGeometry::kHeaderHeight / 2.0);
        painter->setPen(Qt::NoPen);
        painter->setBrush(hasError ? kError : kWarning);
        painter->drawEllipse(c, 7, 7);
        painter->setPen(Qt::white);
        painter->setFont(titleFont);
        painter->drawText(QRectF(c.x() - 7, c.y() - 7, 14, 14), Qt::AlignCenter, QStringLiteral("!"));
    }
    painter->setOpacity(1.0);
    if (showCook_ && cookNs_ > 0) {
        painter->setFont(labelFont);
        painter->setPen(QColor(0x9c, 0xd6, 0x8f));
        const QString text = cookNs_ >= 10000 ? QStringLiteral("%1 µs").arg(cookNs_ / 1000.0, 0, 'f', 1)
                                              : QStringLiteral("%1 ns").arg(cookNs_);
        painter->drawText(QRectF(0, -kCookHeight, box.width(), kCookHeight), Qt::AlignRight | Qt::AlignVCenter, text);
    }
}

QPointF NodeItem::portScenePos(PortSide side, const QString& port) const
{
    const int i = portIndex(side, port);
    if (i < 0)
        return mapToScene(geometry_.rect().center());
    return mapToScene(side == PortSide::Input ? geometry_.inputs[i].centre : geometry_.outputs[i].centre);
}

int NodeItem::portIndex(PortSide side, const QString& port) const
{
    const QList<PortRow>& rows = side == PortSide::Input ? geometry_.inputs : geometry_.outputs;
    for (int i = 0; i < rows.size(); ++i)
        if (rows[i].name == port)
            return i;
    return -1;
}

PortRef NodeItem::portAt(const QPointF& scenePos) const
{
    const QPointF p = mapFromScene(scenePos);
    if (const int i = geometry_.inputAt(p); i >= 0)
        return {id_, PortSide::Input, geometry_.inputs[i].name};
    if (const int o = geometry_.outputAt(p); o >= 0)
        return {id_, PortSide::Output, geometry_.outputs[o].name};
    return {};
}

void NodeItem::setBypassed(bool bypassed)
{
    if (bypassed_ != bypassed) {
        bypassed_ = bypassed;
        update();
    }
}

void NodeItem::setUnknownType(const QString& warning)
{
    if (unknownType_ != warning) {
        unknownType_ = warning;
        relayoutBadge();
        update();
    }
}

void NodeItem::setProblem(const QString& problem)
{
    if (problem_ != problem) {
        problem_ = problem;
        relayoutBadge();
        update();
    }
}

void NodeItem::setCompileError(const QString& message, const QSet<QString>& ports)
{
    if (compileError_ != message || errorPorts_ != ports) {
        compileError_ = message;
        errorPorts_ = ports;
        relayoutBadge();
        update();
    }
}

void NodeItem::setCookNs(std::uint32_t ns, bool show)
{
    if (cookNs_ != ns || showCook_ != show) {
        cookNs_ = ns;
        showCook_ = show;
        update();
    }
}

void NodeItem::setProbedOutputs(const QSet<QString>& ports)
{
    if (probed_ != ports) {
        probed_ = ports;
        update();
    }
}

QString NodeItem::portToolTip(const PortRow& row, PortSide side) const
{
    const QString kind = side == PortSide::Input ? QStringLiteral("input") : QStringLiteral("output");
    QString tip = QStringLiteral("<b>%1</b> (%2, %3)").arg(row.name.toHtmlEscaped(),
                                                          row.typeName.isEmpty() ? QStringLiteral("unknown type") : row.typeName, kind);
    if (!row.description.isEmpty())
        tip += QStringLiteral("<br>") + row.description.toHtmlEscaped();
    return tip;
}

QVariant NodeItem::itemChange(GraphicsItemChange change, const QVariant& value)
{
    if (change == ItemPositionHasChanged) {
        if (GraphScene* s = graphScene())
            s->nodeItemMoved(this);
        if (badge_)
            badge_->setPos(mapToScene(QPointF(0, geometry_.size.height() + kBadgeGap)));
    } else if (change == ItemVisibleHasChanged) {
        if (badge_)
            badge_->setVisible(isVisible() && !badge_->text().isEmpty());
    } else if (change == ItemSceneHasChanged) {
        if (badge_ && badge_->scene() != scene()) {
            delete badge_.data();
        }
        if (scene())
            relayoutBadge();
    } else if (change == ItemSelectedHasChanged) {
        update();
    }
    return QGraphicsItem::itemChange(change, value);
}

void NodeItem::hoverMoveEvent(QGraphicsSceneHoverEvent* event)
{
    const QPointF p = event->pos();
    if (const int i = geometry_.inputAt(p); i >= 0)
        setToolTip(portToolTip(geometry_.inputs[i], PortSide::Input));
    else if (const int o = geometry_.outputAt(p); o >= 0)
        setToolTip(portToolTip(geometry_.outputs[o], PortSide::Output));
    else if (!badgeText().isEmpty())
        setToolTip(badgeText().toHtmlEscaped());
    else
        setToolTip(subtitle_);
    QGraphicsItem::hoverMoveEvent(event);
}

GraphScene* NodeItem::graphScene() const { return qobject_cast<GraphScene*>(scene()); }

void NodeItem::mousePressEvent(QGraphicsSceneMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        if (const PortRef port = portAt(event->scenePos()); port.valid()) {
            if (GraphScene* s = graphScene()) {
                wireDrag_ = true;
                s->beginWireDrag(port, event->scenePos());
                event->accept();
                return;
            }
        }
        if (event->modifiers() & Qt::ShiftModifier) {
            // Shift adds to the selection (Ctrl toggles: Qt's own); the press still
            // starts a drag of everything selected.
            setSelected(true);
            shiftPress_ = true;
            event->setModifiers(event->modifiers() & ~Qt::ShiftModifier);
            QGraphicsItem::mousePressEvent(event);
            return;
        }
    }
    QGraphicsItem::mousePressEvent(event);
}

void NodeItem::mouseMoveEvent(QGraphicsSceneMouseEvent* event)
{
    if (wireDrag_) {
        if (GraphScene* s = graphScene())
            s->updateWireDrag(event->scenePos());
        return;
    }
    QGraphicsItem::mouseMoveEvent(event);
}

void NodeItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* event)
{
    if (wireDrag_) {
        wireDrag_ = false;
        if (GraphScene* s = graphScene())
            s->endWireDrag(event->scenePos());
        return;
    }
    if (shiftPress_) {
        shiftPress_ = false;
        // A shift-click keeps the rest of the selection (Qt's release would select
        // this item alone); a shift-drag moved them all, nothing more to do.
        if (event->scenePos() == event->buttonDownScenePos(Qt::LeftButton)) {
            event->accept();
            return;
        }
    }
    QGraphicsItem::mouseReleaseEvent(event);
}

} // namespace kg::ui
