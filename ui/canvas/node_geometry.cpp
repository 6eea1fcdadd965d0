#include "node_geometry.h"

#include <QFontMetricsF>

#include <algorithm>
#include <cmath>

namespace kg::ui {
namespace {

int rowAt(const QList<PortRow>& rows, const QPointF& pos)
{
    const double grab = NodeGeometry::kRowHeight / 2.0;
    for (int i = 0; i < rows.size(); ++i)
        if (std::abs(pos.y() - rows[i].centre.y()) <= grab && std::abs(pos.x() - rows[i].centre.x()) <= 3 * grab)
            return i;
    return -1;
}

} // namespace

QString valueTypeName(TypeId id)
{
    const TypeInfo* t = TypeTable::instance().find(id);
    return t ? t->name : QString();
}

int NodeGeometry::inputAt(const QPointF& pos) const { return rowAt(inputs, pos); }
int NodeGeometry::outputAt(const QPointF& pos) const { return rowAt(outputs, pos); }

QFont NodeGeometry::titleFont()
{
    QFont f;
    f.setPointSizeF(9.5);
    f.setBold(true);
    return f;
}

QFont NodeGeometry::labelFont()
{
    QFont f;
    f.setPointSizeF(8.0);
    return f;
}

NodeGeometry layoutNode(const QString& title, const QString& subtitle, const QList<PortDecl>& inputs,
                        const QList<PortDecl>& outputs)
{
    const QFontMetricsF titleMetrics(NodeGeometry::titleFont());
    const QFontMetricsF labelMetrics(NodeGeometry::labelFont());
    double inWidth = 0, outWidth = 0;
    for (const PortDecl& p : inputs)
        inWidth = std::max(inWidth, labelMetrics.horizontalAdvance(p.name));
    for (const PortDecl& p : outputs)
        outWidth = std::max(outWidth, labelMetrics.horizontalAdvance(p.name));
    const double portsWidth = inWidth + outWidth + 4 * NodeGeometry::kPortRadius + 36.0;
    const double titleWidth = std::max(titleMetrics.horizontalAdvance(title), labelMetrics.horizontalAdvance(subtitle)) + 40.0;
    const double width = std::ceil(std::max({NodeGeometry::kMinWidth, portsWidth, titleWidth}) / 10.0) * 10.0;
    const qsizetype rows = std::max(inputs.size(), outputs.size());

    NodeGeometry g;
    g.size = QSizeF(width, NodeGeometry::kHeaderHeight + NodeGeometry::kSubtitleHeight
                               + double(std::max<qsizetype>(rows, 1)) * NodeGeometry::kRowHeight + 6.0);
    const double top = NodeGeometry::kHeaderHeight + NodeGeometry::kSubtitleHeight + NodeGeometry::kRowHeight / 2.0;
    for (qsizetype i = 0; i < inputs.size(); ++i)
        g.inputs.append({inputs[i].name, inputs[i].typeName, inputs[i].description,
                         QPointF(0.0, top + double(i) * NodeGeometry::kRowHeight)});
    for (qsizetype i = 0; i < outputs.size(); ++i)
        g.outputs.append({outputs[i].name, outputs[i].typeName, outputs[i].description,
                          QPointF(width, top + double(i) * NodeGeometry::kRowHeight)});
    return g;
}

} // namespace kg::ui
