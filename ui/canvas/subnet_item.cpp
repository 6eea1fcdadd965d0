#include "subnet_item.h"

#include "graph_scene.h"
#include "type_colors.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

namespace kg::ui {
namespace {

constexpr double kStack = 5.0;   // offset of the box drawn behind
const QColor kHeader(0x3d, 0x5a, 0x80);
const QColor kBody(0x30, 0x32, 0x37);
const QColor kBehind(0x29, 0x2b, 0x30);
const QColor kOutline(0x18, 0x19, 0x1b);
const QColor kSelected(0xff, 0xa5, 0x2e);

QString subtitleFor(int memberCount)
{
    return memberCount == 1 ? QStringLiteral("subnetwork · 1 node") : QStringLiteral("subnetwork · %1 nodes").arg(memberCount);
}

} // namespace

SubnetItem::SubnetItem(int id, QString name, int memberCount, SubnetworkPorts ports, NodeGeometry geometry)
    : id_(id), name_(std::move(name)), members_(memberCount), ports_(std::move(ports)), geometry_(std::move(geometry))
{
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    setZValue(1.0);
    setToolTip(QStringLiteral("%1 (%2): double-click or I to enter, U to leave").arg(name_, subtitleFor(members_)));
}

NodeGeometry SubnetItem::layout(const QString& name, int memberCount, const QList<PortDecl>& inputs,
                                const QList<PortDecl>& outputs)
{
    return layoutNode(name, subtitleFor(memberCount), inputs, outputs);
}

QRectF SubnetItem::boundingRect() const
{
    const double r = NodeGeometry::kPortRadius + 2.0;
    return geometry_.rect().adjusted(-r, -kStack - 1, r + kStack, 1);
}

QPainterPath SubnetItem::shape() const
{
    QPainterPath p;
    p.addRect(geometry_.rect().adjusted(-NodeGeometry::kPortRadius, 0, NodeGeometry::kPortRadius, 0));
    return p;
}

void SubnetItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    const QRectF box = geometry_.rect();
    const double radius = NodeGeometry::kCornerRadius;
    painter->setRenderHint(QPainter::Antialiasing, true);
    QPainterPath behind;
    behind.addRoundedRect(box.translated(kStack, -kStack), radius, radius);
    painter->fillPath(behind, kBehind);
    painter->setPen(QPen(kOutline, 1.2));
    painter->drawPath(behind);

    QPainterPath body;
    body.addRoundedRect(box, radius, radius);
    painter->fillPath(body, kBody);
    painter->save();
    painter->setClipPath(body);
    painter->fillRect(geometry_.headerRect(), kHeader);
    painter->restore();
    painter->setPen(QPen(isSelected() ? kSelected : kOutline, isSelected() ? 2.0 : 1.2));
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(body);

    const double lod = QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    const double pr = NodeGeometry::kPortRadius;
    auto dots = [&](const QList<PortRow>& rows) {
        for (const PortRow& row : rows) {
            painter->setPen(QPen(kOutline, 1.0));
            painter->setBrush(row.typeName.isEmpty() ? QColor(0x80, 0x80, 0x80) : typeColor(row.typeName));
            painter->drawEllipse(row.centre, pr, pr);
        }
    };
    dots(geometry_.inputs);
    dots(geometry_.outputs);
    if (lod < 0.35)
        return;

    const QFont titleFont = NodeGeometry::titleFont();
    const QFont labelFont = NodeGeometry::labelFont();
    painter->setFont(titleFont);
    painter->setPen(Qt::white);
    const QRectF titleRect = geometry_.headerRect().adjusted(8, 0, -8, 0);
    painter->drawText(titleRect, Qt::AlignVCenter | Qt::AlignLeft,
                      QFontMetricsF(titleFont).elidedText(name_, Qt::ElideRight, titleRect.width()));
    painter->setFont(labelFont);
    painter->setPen(QColor(0xa8, 0xab, 0xb3));
    painter->drawText(geometry_.subtitleRect().adjusted(8, 0, -8, 0), Qt::AlignVCenter | Qt::AlignLeft, subtitleFor(members_));
    painter->setPen(QColor(0xdd, 0xdf, 0xe4));
    const double w = box.width() / 2.0 + 20.0;
    for (const PortRow& row : geometry_.inputs)
        painter->drawText(QRectF(row.centre.x() + pr + 4, row.centre.y() - 8, w, 16), Qt::AlignVCenter | Qt::AlignLeft, row.name);
    for (const PortRow& row : geometry_.outputs)
        painter->drawText(QRectF(row.centre.x() - pr - 4 - w, row.centre.y() - 8, w, 16), Qt::AlignVCenter | Qt::AlignRight,
                          row.name);
}

QPointF SubnetItem::inputScenePos(const ProbeRef& source) const
{
    const qsizetype i = ports_.inputs.indexOf(source);
    return mapToScene(i < 0 || i >= geometry_.inputs.size() ? geometry_.rect().center() : geometry_.inputs[i].centre);
}

QPointF SubnetItem::outputScenePos(const ProbeRef& source) const
{
    const qsizetype i = ports_.outputs.indexOf(source);
    return mapToScene(i < 0 || i >= geometry_.outputs.size() ? geometry_.rect().center() : geometry_.outputs[i].centre);
}

QVariant SubnetItem::itemChange(GraphicsItemChange change, const QVariant& value)
{
    if (change == ItemPositionHasChanged) {
        if (auto* s = qobject_cast<GraphScene*>(scene()))
            s->subnetItemMoved(this);
    } else if (change == ItemSelectedHasChanged) {
        update();
    }
    return QGraphicsItem::itemChange(change, value);
}

} // namespace kg::ui
